import type GUI from 'lil-gui';
import { addSchemaControls, createPanel } from '../../core/controls';
import type { PageState } from '../../core/pageState';
import { SHADOW_BUDGET } from '../../../index';
import { MAX_ADDED, SCENE_PAGE_SCHEMA, type AddedKind } from './state';

const KINDS: { kind: AddedKind; label: string; note: string }[] = [
  { kind: 'point', label: 'Point light', note: 'no shadow' },
  { kind: 'spot', label: 'Spot light', note: 'casts shadows' },
  { kind: 'dir', label: 'Directional', note: 'casts shadows' },
];

function button(text: string, label: string, onClick: () => void): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.className = 'scene-light-button';
  b.textContent = text;
  b.setAttribute('aria-label', label);
  b.title = label;
  b.addEventListener('click', onClick);
  return b;
}

/** One row per kind of added light: its name, how many, and − / + buttons. */
function lightRows(folder: GUI, state: PageState, apply: () => void): () => void {
  const rows = KINDS.map(({ kind, label, note }) => {
    const key = `add.${kind}`;
    const row = document.createElement('div');
    row.className = 'scene-light-row';
    row.dataset.kind = kind;
    const name = Object.assign(document.createElement('span'), { className: 'scene-light-name' });
    name.append(label, Object.assign(document.createElement('small'), { textContent: note }));
    const count = Object.assign(document.createElement('output'), { className: 'scene-light-count' });
    const change = (d: number) => () => {
      if (state.set(key, (state.values[key] as number) + d)) (apply(), state.save());
    };
    const minus = button('−', `Remove ${label.toLowerCase()}`, change(-1));
    const plus = button('+', `Add ${label.toLowerCase()}`, change(+1));
    row.append(name, minus, count, plus);
    folder.$children.append(row);
    return { key, count, minus, plus };
  });
  return () => {
    for (const r of rows) {
      const v = state.values[r.key] as number;
      r.count.textContent = String(v);
      r.minus.disabled = v <= 0;
      r.plus.disabled = v >= MAX_ADDED;
    }
  };
}

/** The page's panel: what each half shows, the scene switches, and the light buttons. */
export function createScenePanel(host: HTMLElement, state: PageState, apply: () => void): { gui: GUI; refresh: () => void } {
  const gui = createPanel(host, 'Scene');
  const skip = KINDS.map((k) => `add.${k.kind}`);
  addSchemaControls(gui, SCENE_PAGE_SCHEMA, state.values, state.control(apply), { skip });
  const lights = gui.addFolder('Lights');
  const help = Object.assign(document.createElement('p'), {
    className: 'scene-help',
    textContent: `Always on: ambient, hemisphere, a point light, a directional and a spot light with shadows. Add more: three compiles programs for each new light setup in the frame that first draws it; ours draws that frame with a program it has, and compiles one made for the new lights in the background. Shadows: the first ${SHADOW_BUDGET.directionalAndSpot} directional and spot lights (our materials' budget).`,
  });
  lights.$children.append(help);
  const refresh = lightRows(lights, state, apply);
  refresh();
  return { gui, refresh };
}
