import type { PerspectiveCamera, Scene, WebGLRenderer } from 'three';
import type { ErrorHeatmap } from './heatmap';
import type { PageMaterials } from './materials';
import type { createPartsView } from './partsView';
import type { Probe } from './probe';

interface Stage {
  scene: Scene;
  camera: PerspectiveCamera;
  probe: Probe;
  materials: PageMaterials;
  heatmap: ErrorHeatmap;
  parts: ReturnType<typeof createPartsView>;
}

/** One frame: every part of the view with its material, through the error heat map when the overlay is on. */
export function drawParts(r: WebGLRenderer, s: Stage, overlay: boolean): void {
  const shown = s.materials.parts();
  const truth = s.materials.truth(s.probe.name);
  const draw = (i: number) => {
    const material = shown[i]?.material ?? s.materials.left;
    if (overlay) s.heatmap.render(r, s.scene, s.camera, s.probe.mesh, material, truth, i);
    else {
      s.probe.mesh.material = material;
      r.render(s.scene, s.camera);
    }
  };
  s.parts.render(r, shown.length, draw, s.camera);
  s.probe.mesh.material = s.materials.left;
}
