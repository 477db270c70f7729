import type { BufferGeometry, PerspectiveCamera, Material, Mesh, Scene, WebGLRenderer } from 'three';
import type { ParamValue } from '../../../index';
import type { SplitView } from '../../core/splitView';
import type { FixedStandIn } from './fixedLight';
import type { LabLights } from './lights';
import type { MaterialSet } from './materialSet';

/** What one frame of the page draws with. */
export interface ComparisonParts {
  renderer: WebGLRenderer;
  scene: Scene;
  camera: PerspectiveCamera;
  mesh: Mesh<BufferGeometry, Material>;
  materials: MaterialSet;
  lights: LabLights;
  standIn: FixedStandIn;
  split: SplitView;
  page: Record<string, ParamValue>;
  /** three's lights × π (ours on brdf 'classic' with piCompensate). */
  compensated: boolean;
}

/** Draws the scene with `material` on the probe, `light` changes made for this draw only. */
function drawWith(p: ComparisonParts, material: Material, change?: () => () => void): void {
  const undo = change?.();
  p.mesh.material = material;
  p.renderer.render(p.scene, p.camera);
  p.mesh.material = p.materials.ours;
  undo?.();
}

/** three's side: its material, the fixed light's stand-in, and its lights × π when compensating (three divides by π). */
function threeSide(p: ComparisonParts): () => void {
  const scale = p.compensated ? Math.PI : 1;
  const all = p.lights.all();
  for (const l of all) l.intensity *= scale;
  p.standIn.show(p.page.fixedLight as string, scale * (p.page.fixedIntensity as number), p.camera);
  return () => {
    p.standIn.hide();
    for (const l of all) l.intensity /= scale;
  };
}

/** 'directional vs point': one side with the directional light alone, the other with the point light alone. */
const onlyLight = (p: ComparisonParts, which: 'directional' | 'point') => () => {
  const { directional, point } = p.lights;
  const was = [directional.visible, point.visible];
  directional.visible = which === 'directional';
  point.visible = which === 'point';
  return () => ([directional.visible, point.visible] = was);
};

/** The left side's draw and the right side's, for the page's compare setting. */
export function sides(p: ComparisonParts): [() => void, () => void] {
  const { ours, alt, theirs } = p.materials;
  switch (p.page.compare) {
    case 'MeshPhongMaterial':
      return [() => drawWith(p, ours), () => drawWith(p, theirs, () => threeSide(p))];
    case 'directional vs point':
      return [() => drawWith(p, ours, onlyLight(p, 'directional')), () => drawWith(p, ours, onlyLight(p, 'point'))];
    default:
      return [() => drawWith(p, ours), () => drawWith(p, alt)];
  }
}

/** One frame: the two sides of the comparison (or ours alone when compare is 'off'). */
export function drawComparison(p: ComparisonParts): void {
  const [left, right] = sides(p);
  p.split.render(p.renderer, left, right);
}
