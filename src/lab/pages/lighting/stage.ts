import { Color, Mesh, Scene, type BufferGeometry, type Camera, type Material } from 'three';
import { FixedStandIn } from './fixedLight';
import { LabLights } from './lights';
import { MaterialSet } from './materialSet';
import { probeGeometry, probeTexture } from './probe';

export const BACKGROUND = 0x07080b;

/** What the page draws: the probe mesh wearing one of the compared materials, the page's lights and the camera. */
export function createStage(camera: Camera) {
  const scene = new Scene();
  const background = new Color(BACKGROUND);
  scene.background = background;
  const lights = new LabLights();
  const standIn = new FixedStandIn();
  scene.add(lights, standIn, camera);
  const texture = probeTexture();
  const materials = new MaterialSet();
  const mesh = new Mesh<BufferGeometry, Material>(probeGeometry('sphere', 64), materials.ours);
  scene.add(mesh);
  let geometryKey = 'sphere/64';
  return {
    scene,
    background,
    lights,
    standIn,
    texture,
    materials,
    mesh,
    /** A new probe mesh only when the probe or its tessellation changed. */
    setProbe(probe: string, segments: number) {
      const key = `${probe}/${segments}`;
      if (key === geometryKey) return;
      mesh.geometry.dispose();
      mesh.geometry = probeGeometry(probe, segments);
      geometryKey = key;
    },
    dispose() {
      materials.dispose();
      texture.dispose();
      mesh.geometry.dispose();
    },
  };
}
