import type GUI from 'lil-gui';
import { TEXTURE_NAMES, type UniformControl } from '../../core/uniformControls';
import type { ControlValue } from './uniformValues';

export interface UniformPanel {
  /** Controls for these uniforms; a value the user set is kept while its declaration (kind, range, start) stays the same. */
  show(controls: readonly UniformControl[]): void;
  /** The current value of every control shown, by uniform name. */
  values(): Map<string, { control: UniformControl; value: ControlValue }>;
  destroy(): void;
}

const hex = ([r, g, b]: [number, number, number]) => `#${[r, g, b].map((c) => Math.round(c * 255).toString(16).padStart(2, '0')).join('')}`;
const rgb = (h: string): [number, number, number] => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16) / 255) as [number, number, number];

/** A lil-gui folder of one control per uniform: slider, colour, checkbox, stepper, texture. */
export function createUniformPanel(gui: GUI, onValue: (control: UniformControl, value: ControlValue) => void): UniformPanel {
  const folder = gui.addFolder('Uniforms (from your source)');
  const current = new Map<string, { control: UniformControl; value: ControlValue }>();
  const empty = document.createElement('p');
  empty.className = 'editor-uniforms-empty';
  empty.textContent = 'Declare a uniform to get a control: uniform float k; // 0..10 = 2 — uniform vec3 c; // color = #ff8800 — bool, int, sampler2D.';

  const add = (c: UniformControl, value: ControlValue) => {
    const entry = { control: c, value };
    current.set(c.name, entry);
    const set = (v: ControlValue) => {
      entry.value = v;
      onValue(c, v);
    };
    set(value);
    const proxy: Record<string, unknown> = { [c.name]: c.kind === 'color' ? hex(value as [number, number, number]) : value };
    if (c.kind === 'slider') folder.add(proxy, c.name, c.min, c.max).onChange(set);
    else if (c.kind === 'stepper')
      folder.add(proxy, c.name).step(1).onChange((v: number) => set(Math.round(Math.min(c.max, Math.max(c.min, v)))));
    else if (c.kind === 'color') folder.addColor(proxy, c.name).onChange((v: string) => set(rgb(v)));
    else if (c.kind === 'checkbox') folder.add(proxy, c.name).onChange(set);
    else folder.add(proxy, c.name, [...TEXTURE_NAMES]).onChange(set);
  };

  return {
    show(controls) {
      const before = new Map(current);
      current.clear();
      for (const c of [...folder.controllers]) c.destroy();
      for (const c of controls) {
        const kept = before.get(c.name);
        add(c, kept && JSON.stringify(kept.control) === JSON.stringify(c) ? kept.value : c.value);
      }
      if (controls.length === 0) folder.$children.append(empty);
      else empty.remove();
    },
    values: () => new Map(current),
    destroy: () => folder.destroy(),
  };
}
