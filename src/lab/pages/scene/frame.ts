import type { Camera, Scene, WebGLRenderer } from 'three';
import type { SplitView } from '../../core/splitView';
import type { MaterialSwitch, Side } from './materials';
import type { Problems } from './problems';
import { programsOf, type ProgramCounts } from './programs';

export type ViewMode = 'split' | 'three.js' | 'PhongModelMaterial';

export interface FrameParts {
  renderer: WebGLRenderer;
  scene: Scene;
  camera: Camera;
  split: SplitView;
  materials: MaterialSwitch;
  problems: Problems;
}

/**
 * Draws one side: every mesh switched to that side's material, then the scene. A throw is
 * reported (once per message) and the frame goes on, so the other side still draws.
 */
function drawSide(p: FrameParts, side: Side): void {
  try {
    p.materials.use(side);
    p.renderer.render(p.scene, p.camera);
  } catch (e) {
    const who = side === 'ours' ? 'PhongModelMaterial' : "three's material";
    p.problems.add('render', `Drawing with ${who} failed: ${(e as Error).message}`);
  }
}

/**
 * One frame of the page: the shadow maps once (both halves share them: the depth pass
 * is the same whichever material a mesh wears), then the split or the chosen side.
 */
export function drawFrame(p: FrameParts, mode: ViewMode): ProgramCounts {
  p.renderer.shadowMap.autoUpdate = false;
  p.renderer.shadowMap.needsUpdate = true;
  if (mode === 'split') {
    p.split.render(p.renderer, () => drawSide(p, 'three'), () => drawSide(p, 'ours'));
  } else {
    p.split.render(p.renderer, () => drawSide(p, mode === 'three.js' ? 'three' : 'ours'), () => {});
  }
  p.materials.use('three');
  return {
    three: programsOf(p.renderer, p.materials.materials('three')),
    ours: programsOf(p.renderer, p.materials.materials('ours')),
    all: p.renderer.info.programs?.length ?? 0,
  };
}
