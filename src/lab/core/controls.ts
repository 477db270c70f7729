import GUI from 'lil-gui';
import type { ColorController, Controller, NumberController } from 'lil-gui';
import type { Color } from 'three';
import type { ParamSpec, Schema } from '../../params/schema';
import { labelControl } from './controlLabel';
import { guardNumberBox, keyboardSlider } from './numberControl';

export interface SchemaControls {
  /** Shows a new value without firing onChange (after a preset or an undo). */
  set(name: string, value: unknown): void;
  controllers: Record<string, Controller>;
  /** The folder of each schema `group`, to open or close them. */
  folders: Map<string, GUI>;
}

// What a control edits: colours as sRGB hex text (THREE.Color holds linear values, and a
// picker must show what the user typed), vectors as their three numbers.
function toControl(spec: ParamSpec, value: unknown): unknown {
  // A nullable colour left at null (ambient: "the diffuse colour") shows white until picked.
  if (spec.type === 'color') return value === null ? '#ffffff' : `#${(value as Color).getHexString()}`;
  return value;
}

/** The lil-gui controller for one option's type; numbers get a slider where a range is known. */
function addControl(folder: GUI, proxy: Record<string, unknown>, name: string, spec: ParamSpec): Controller {
  switch (spec.type) {
    case 'color':
      return folder.addColor(proxy, name);
    case 'enum':
      return folder.add(proxy, name, [...spec.values]);
    case 'number': {
      // lil-gui sliders are linear; options that span decades get a number box and a linear slider.
      const lo = spec.ui?.min ?? spec.min;
      const hi = spec.ui?.max ?? spec.max;
      return lo !== undefined && hi !== undefined ? folder.add(proxy, name, lo, hi, spec.ui?.step ?? (spec.integer ? 1 : undefined)) : folder.add(proxy, name);
    }
    default:
      return folder.add(proxy, name);
  }
}

/**
 * lil-gui controls for every option of a schema that has a control form (texture and
 * list options are left to the page). Folders follow the schema's `group`; labels,
 * symbols, ranges, choices and tooltips all come from the schema entry.
 *
 * `onChange` may return false to refuse a value (PageState.control does, after reporting
 * why): the control then shows the last good value again.
 */
export function addSchemaControls(
  gui: GUI,
  schema: Schema,
  values: Record<string, unknown>,
  onChange: (name: string, value: unknown) => boolean | void,
  options: { only?: readonly string[]; skip?: readonly string[] } = {},
): SchemaControls {
  const proxy: Record<string, unknown> = {};
  const controllers: Record<string, Controller> = {};
  // What each control last showed that the page took: a refused value goes back to it.
  const lastGood: Record<string, unknown> = {};
  const folders = new Map<string, GUI>();
  const folderFor = (group: string | undefined): GUI => {
    if (!group) return gui;
    let f = folders.get(group);
    if (!f) folders.set(group, (f = gui.addFolder(group)));
    return f;
  };
  for (const [name, spec] of Object.entries(schema)) {
    if (options.only && !options.only.includes(name)) continue;
    if (options.skip?.includes(name)) continue;
    if (spec.type === 'texture' || spec.type === 'list' || spec.type === 'vector3' || spec.type === 'text') continue;
    proxy[name] = toControl(spec, values[name]);
    const folder = folderFor(spec.group);
    const c = addControl(folder, proxy, name, spec);
    lastGood[name] = proxy[name];
    c.onChange((v: unknown) => {
      if (onChange(name, v) === false) {
        proxy[name] = lastGood[name];
        if (spec.type === 'number') (c as NumberController).$input.value = String(lastGood[name]);
        return;
      }
      lastGood[name] = v;
    });
    const commit = (v: unknown) => c.setValue(v);
    if (spec.type === 'number') {
      guardNumberBox(c as NumberController, spec, commit);
      keyboardSlider(c as NumberController, spec, commit);
    }
    // The colour swatch opens the system picker from the keyboard too (lil-gui leaves it out of the tab order).
    if (spec.type === 'color') (c as ColorController).$input.tabIndex = 0;
    labelControl(c, name, spec);
    controllers[name] = c;
  }
  return {
    controllers,
    folders,
    set(name, value) {
      const spec = schema[name];
      const c = controllers[name];
      if (!spec || !c) return;
      proxy[name] = toControl(spec, value);
      c.updateDisplay();
      lastGood[name] = proxy[name];
    },
  };
}

/** The page's lil-gui panel, filling the lab's side panel. */
export function createPanel(host: HTMLElement, title: string): GUI {
  const gui = new GUI({ container: host, title });
  gui.domElement.style.width = '100%';
  return gui;
}
