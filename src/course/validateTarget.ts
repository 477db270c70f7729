import { TARGET_MATERIALS, TEXTURES, type ExerciseView, type TargetSpec, type Triple } from './format';
import { fail, FieldError, has, object, oneOf, own, shown, triple } from './fields';

// A target's options are the library material's own (the material refuses a wrong option
// name or value when it is built, naming it). Here: the shape, the view references
// `{"uniform": name}` (a uniform every view sets) and textures by name.

const FORBIDDEN_KEYS = ['__proto__', 'constructor', 'prototype'];

/** `{"uniform": name}` or `{"texture": name}` as a whole value; null for anything else. */
export function reference(v: unknown): { uniform: string } | { texture: string } | null {
  if (typeof v !== 'object' || v === null || Array.isArray(v)) return null;
  const keys = Object.keys(v);
  if (keys.length !== 1) return null;
  if (keys[0] === 'uniform' || keys[0] === 'texture') return v as { uniform: string } | { texture: string };
  return null;
}

function checkValue(v: unknown, path: string, views: readonly ExerciseView[], depth: number): void {
  if (depth > 6) throw new FieldError(`${path}: nested too deep (at most 6 levels)`);
  const ref = reference(v);
  if (ref && 'uniform' in ref) {
    const name = ref.uniform;
    const missing = views.findIndex((w) => typeof name !== 'string' || !Object.prototype.hasOwnProperty.call(w.uniforms, name));
    if (missing >= 0) throw new FieldError(`${path}.uniform: got ${shown(name)}; expected a uniform that every view sets (views[${missing}] sets ${Object.keys(views[missing].uniforms).join(', ') || 'none'})`);
    return;
  }
  if (ref && 'texture' in ref) return void oneOf(ref.texture, `${path}.texture`, TEXTURES);
  if (Array.isArray(v)) return v.forEach((x, i) => checkValue(x, `${path}[${i}]`, views, depth + 1));
  if (typeof v === 'object' && v !== null) {
    for (const [k, x] of Object.entries(v)) {
      if (FORBIDDEN_KEYS.includes(k)) throw new FieldError(`${path}: unknown field ${shown(k)}; it names no option`);
      checkValue(x, `${path}.${k}`, views, depth + 1);
    }
    return;
  }
  if (typeof v === 'number' && !Number.isFinite(v)) fail(path, v, 'a finite number');
}

function ambient(v: unknown, path: string, views: readonly ExerciseView[]): Triple | { uniform: string } {
  const ref = reference(v);
  if (ref && 'uniform' in ref) {
    checkValue(v, path, views, 0);
    return { uniform: ref.uniform };
  }
  return triple(v, path);
}

export function targetSpec(v: unknown, path: string, views: readonly ExerciseView[]): TargetSpec {
  const o = object(v, path, ['material', 'options', 'ambientLight'], ['material', 'options']);
  const material = oneOf(own(o, 'material'), `${path}.material`, TARGET_MATERIALS);
  const options = own(o, 'options');
  if (typeof options !== 'object' || options === null || Array.isArray(options)) fail(`${path}.options`, options, `an object of ${material} material options`);
  checkValue(options, `${path}.options`, views, 0);
  if (material === 'texture' && !has(options as Record<string, unknown>, 'map')) {
    throw new FieldError(`${path}.options.map: missing; a texture target needs its map, {"texture": name} or {"uniform": name}`);
  }
  const out: TargetSpec = { material, options: options as Record<string, unknown> };
  if (has(o, 'ambientLight')) {
    if (material !== 'phong') throw new FieldError(`${path}.ambientLight: only a "phong" target has a scene ambient light`);
    out.ambientLight = ambient(own(o, 'ambientLight'), `${path}.ambientLight`, views);
  }
  return out;
}
