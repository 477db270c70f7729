// A textured plane at a grazing angle (the pattern tests' grazing view) drawn by WebGLRenderer with
// TextureMaterial and by WebGPURenderer with TextureNodeMaterial, to the canvas (8-bit sRGB).
import { Fog, Mesh, PerspectiveCamera, PlaneGeometry, RepeatWrapping, Scene, type Material } from 'three';
import { hillsTexture } from '../../../../src/textures/heightMap';
import { TextureMaterial, type TextureMaterialOptions } from '../../../../src/materials/TextureMaterial';
import { TextureNodeMaterial } from '../../../../src/webgpu/TextureNodeMaterial';
import { checkerboardTexture } from '../../../../src/textures/checkerboard';
import { renderer, renderPixels, type EncodedPixels } from '../../../../tools/page/gl';
import { patternBuildPlane, type PlaneView } from '../../../../tools/page/patternPlane';
import { rendererFor, type Backend } from '../renderers';
import { renderCanvas } from '../../webgpu/readCanvas';

export interface TexturePictureArgs {
  width: number;
  height: number;
  view: PlaneView;
  /** The map's repeats over the plane. */
  repeat: number;
  material: Omit<TextureMaterialOptions, 'map'>;
  /** three's linear fog [colour, near, far], or none. */
  fog?: [number, number, number];
}

function scene(args: TexturePictureArgs, make: (options: TextureMaterialOptions) => Material) {
  const map = checkerboardTexture({ size: 64, checks: 8 });
  map.wrapS = map.wrapT = RepeatWrapping;
  map.repeat.set(args.repeat, args.repeat);
  const s = patternBuildPlane(args);
  if (args.fog) s.scene.fog = new Fog(...args.fog);
  const material = make({ ...args.material, map });
  s.mesh.material = material;
  const done = () => {
    material.dispose();
    map.dispose();
    s.mesh.geometry.dispose();
  };
  return { s, done };
}

/** WebGLRenderer, TextureMaterial. */
export function texturePictureGL(args: TexturePictureArgs): EncodedPixels {
  const { s, done } = scene(args, (o) => new TextureMaterial(o));
  const pixels = renderPixels(renderer(args.width, args.height), s.scene, s.camera);
  done();
  return pixels;
}

/** WebGPURenderer on a backend, TextureNodeMaterial with the same options. */
export async function texturePictureNode(args: TexturePictureArgs & { backend: Backend }): Promise<EncodedPixels> {
  const r = await rendererFor(args.backend);
  r.setSize(args.width, args.height, false);
  const { s, done } = scene(args, (o) => new TextureNodeMaterial(o));
  const pixels = renderCanvas(r, s.scene, s.camera);
  done();
  return pixels;
}

// A plane displaced by a height map (TextureMaterial's heightmap tool), seen from above at a slant.
function hills(make: (options: TextureMaterialOptions) => Material, width: number, height: number) {
  const map = checkerboardTexture({ size: 64, checks: 8 });
  const heights = hillsTexture(64, 3);
  const material = make({ map, displacementMap: heights, displacementScale: 0.35, displacementLevel: 1 });
  const mesh = new Mesh(new PlaneGeometry(2, 2, 96, 96), material);
  mesh.rotation.x = -Math.PI / 2;
  const scene = new Scene().add(mesh);
  const camera = new PerspectiveCamera(45, width / height, 0.1, 20);
  camera.position.set(0.4, 1.6, 2.2);
  camera.lookAt(0, 0, 0);
  scene.updateMatrixWorld(true);
  const done = () => {
    material.dispose();
    map.dispose();
    heights.dispose();
    mesh.geometry.dispose();
  };
  return { scene, camera, done };
}

export function heightPictureGL(args: { width: number; height: number }): EncodedPixels {
  const { scene, camera, done } = hills((o) => new TextureMaterial(o), args.width, args.height);
  const pixels = renderPixels(renderer(args.width, args.height), scene, camera);
  done();
  return pixels;
}

export async function heightPictureNode(args: { width: number; height: number; backend: Backend }): Promise<EncodedPixels> {
  const r = await rendererFor(args.backend);
  r.setSize(args.width, args.height, false);
  const { scene, camera, done } = hills((o) => new TextureNodeMaterial(o), args.width, args.height);
  const pixels = renderCanvas(r, scene, camera);
  done();
  return pixels;
}
