import type { Material, Scene } from 'three';
import type { PageState } from '../../core/pageState';
import type { SplitView } from '../../core/splitView';
import type { ViewMode } from './frame';
import { createFrameTime } from './frameTime';
import { createLightCountLegend } from './lightCountLegend';
import type { MaterialSwitch } from './materials';
import { MovingLights } from './movingLights';
import { THREE_MOVING_LIMIT } from './state';

export interface ManyLightsParts {
  host: HTMLElement;
  scene: Scene;
  materials: MaterialSwitch;
  state: PageState;
  split: SplitView;
}

type Debuggable = Material & { debugView?: string };

/**
 * The Scene page's "many lights" part: the moving lights, the frame-time readout, the
 * light-count view (debugView on every material of ours) with its legend, and, past
 * THREE_MOVING_LIMIT lights, ours alone with a line saying why three is not drawn.
 */
export function createManyLights({ host, scene, materials, state, split }: ManyLightsParts) {
  const lights = new MovingLights();
  scene.add(lights);
  const box = document.createElement('div');
  box.className = 'lab-overlay-note scene-many';
  host.append(box);
  const frameTime = createFrameTime(box);
  const legend = createLightCountLegend(box);
  const note = document.createElement('p');
  note.className = 'scene-many-note';
  box.append(note);
  let seconds = 0;
  let lastMs: number | null = null;
  let key = '';
  const threeHidden = () => (state.values['lights.count'] as number) > THREE_MOVING_LIMIT;

  return {
    /** Pushes the page's state in: the light count, the debug view, what is shown. */
    apply(): void {
      const v = state.values;
      const n = v['lights.count'] as number;
      lights.set(n);
      for (const m of materials.materials('ours')) if ('debugView' in m) (m as Debuggable).debugView = v.debugView as string;
      legend.hidden = v.debugView !== 'lightCount';
      box.hidden = n === 0 && v.debugView !== 'lightCount';
      note.textContent = threeHidden()
        ? `${n} moving lights: ours alone. three's MeshPhongMaterial shades every light at every pixel; past ${THREE_MOVING_LIMIT} lights it takes seconds a frame here, so it is not drawn.`
        : '';
      if (threeHidden()) split.setEnabled(false);
      const now = `${n}/${v.debugView}/${v.view}`;
      if (now !== key) frameTime.reset();
      key = now;
      if (!v['lights.move']) {
        seconds = 0;
        lights.place(0);
      }
    },
    /** The view to draw: the page's own, or ours alone past the limit. */
    mode(view: ViewMode): ViewMode {
      return threeHidden() ? 'PhongModelMaterial' : view;
    },
    /** Once a frame, before drawing: moves the lights, counts the frame. */
    frame(timeMs: number): void {
      frameTime.tick(timeMs);
      if (state.values['lights.move'] && lastMs !== null) seconds += Math.min(0.1, (timeMs - lastMs) / 1000);
      lastMs = timeMs;
      lights.place(seconds);
    },
    dispose(): void {
      scene.remove(lights);
      lights.dispose();
      box.remove();
    },
  };
}
