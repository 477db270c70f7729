import { checkSourceSize } from './guard/sourceSize';
import type { Triple } from './format';

// The field readers of the set's validation: each takes a value and its path in the file,
// and returns the value typed or throws a FieldError naming the path, the value found and
// what is allowed. Nothing is read through a prototype.

/** A refusal of one field; collected, not thrown past validateSet. */
export class FieldError extends Error {}

export type Obj = Record<string, unknown>;
export const own = (o: Obj, k: string): unknown => (Object.prototype.hasOwnProperty.call(o, k) ? o[k] : undefined);
export const has = (o: Obj, k: string) => Object.prototype.hasOwnProperty.call(o, k);

/** A value as a teacher would recognise it in the file: short, JSON. */
export function shown(v: unknown): string {
  if (v === undefined) return 'nothing';
  const text = JSON.stringify(v) ?? String(v);
  return text.length > 60 ? `${text.slice(0, 57)}…` : text;
}

export const fail = (path: string, v: unknown, allowed: string): never => {
  throw new FieldError(`${path}: got ${shown(v)}; expected ${allowed}`);
};

export function object(v: unknown, path: string, fields: readonly string[], required: readonly string[]): Obj {
  if (typeof v !== 'object' || v === null || Array.isArray(v)) fail(path, v, `an object with ${required.map((f) => `"${f}"`).join(', ')}`);
  const o = v as Obj;
  for (const k of Object.keys(o)) {
    if (!fields.includes(k)) throw new FieldError(`${path}: unknown field ${shown(k)}; allowed: ${fields.join(', ')}`);
  }
  for (const k of required) if (!has(o, k)) throw new FieldError(`${path}.${k}: missing; this field is required`);
  return o;
}

// Text fields are plain text: the lab shows them with textContent only. Markup in them is a
// mistake of the file's author (it would show as tags), so it is refused.
const MARKUP = /<\/?[A-Za-z!][^>]*>|&[A-Za-z]+;|&#\d+;/;

export function text(v: unknown, path: string, max = 2000): string {
  if (typeof v !== 'string' || v.trim() === '') return fail(path, v, 'a non-empty string');
  if (v.length > max) throw new FieldError(`${path}: ${v.length} characters; at most ${max}`);
  const m = MARKUP.exec(v);
  if (m) throw new FieldError(`${path}: holds markup (${shown(m[0])}); it is plain text, shown as written, never as HTML — write it without tags or entities`);
  return v;
}

export function code(v: unknown, path: string): string {
  if (typeof v !== 'string') return fail(path, v, 'GLSL source as a string');
  const tooLong = checkSourceSize(path, v);
  if (tooLong) throw new FieldError(tooLong);
  return v;
}

const ID = /^[a-z0-9][a-z0-9-]{0,63}$/;
export function id(v: unknown, path: string): string {
  if (typeof v !== 'string' || !ID.test(v)) return fail(path, v, 'an id: lower-case letters, digits and "-", 1 to 64 characters');
  return v;
}

export function oneOf<T extends string>(v: unknown, path: string, values: readonly T[]): T {
  if (typeof v !== 'string' || !values.includes(v as T)) return fail(path, v, `one of ${values.map((x) => `"${x}"`).join(', ')}`);
  return v as T;
}

export function triple(v: unknown, path: string): Triple {
  if (!Array.isArray(v) || v.length !== 3 || !v.every((x) => typeof x === 'number' && Number.isFinite(x))) return fail(path, v, 'three finite numbers [x, y, z]');
  return [v[0], v[1], v[2]];
}

export function list<T>(v: unknown, path: string, min: number, item: (x: unknown, p: string) => T): T[] {
  if (!Array.isArray(v)) return fail(path, v, `an array${min ? ` of at least ${min}` : ''}`);
  if (v.length < min) throw new FieldError(`${path}: ${v.length} item${v.length === 1 ? '' : 's'}; at least ${min} needed`);
  return v.map((x, i) => item(x, `${path}[${i}]`));
}

