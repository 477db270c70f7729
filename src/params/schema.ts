import { Color, Texture, Vector3, type ColorRepresentation } from 'three';
import { COLOR_STRING_FORMS, parseColorString } from './colorString';
import { describe, quoteName, UNREADABLE } from './describe';

/**
 * One declaration per option. The same entry drives validation (here), the lab's
 * controls (src/lab/core/controls.ts), URL state (./url.ts), the CLI's flags (tools/cli)
 * and the material's properties.
 *
 * `program: true` marks options whose change needs another shader program
 * (a define); the rest are uniforms and cost nothing to change.
 */
export type ParamSpec =
  | ColorSpec
  | NumberSpec
  | EnumSpec
  | BooleanSpec
  | TextureSpec
  | Vector3Spec
  | ListSpec
  | TextSpec;

interface BaseSpec {
  doc: string;
  /** The lab's label, in the lecture's words ('diffuse colour'); absent: a readable form of the name. */
  label?: string;
  /** The lecture's symbol, subscripts after '_' ('c_d', 'p', 'l_a'); shown after the label. */
  symbol?: string;
  program?: boolean;
  /** Lab grouping; options without one go under the material's name. */
  group?: string;
}
export interface ColorSpec extends BaseSpec {
  type: 'color';
  default: ColorRepresentation | null;
  /** null is allowed and means something the doc states (e.g. ambient: "the diffuse colour"). */
  nullable?: boolean;
}
export interface NumberSpec extends BaseSpec {
  type: 'number';
  default: number;
  min?: number;
  max?: number;
  /** min is excluded (for "> 0" options). */
  exclusiveMin?: boolean;
  integer?: boolean;
  /** Slider range in the lab when it differs from [min, max]. */
  ui?: { min: number; max: number; step?: number };
}
export interface EnumSpec extends BaseSpec {
  type: 'enum';
  values: readonly string[];
  default: string;
}
export interface BooleanSpec extends BaseSpec {
  type: 'boolean';
  default: boolean;
}
export interface TextureSpec extends BaseSpec {
  type: 'texture';
  default: null;
}
export interface Vector3Spec extends BaseSpec {
  type: 'vector3';
  default: readonly [number, number, number];
}
export interface ListSpec extends BaseSpec {
  type: 'list';
  item: Schema;
  max: number;
  default: readonly never[];
}

/** Free text (no lab control): e.g. the Shader editor's edit, kept in the URL. */
export interface TextSpec extends BaseSpec {
  type: 'text';
  default: string;
  maxLength: number;
}

export type Schema = Readonly<Record<string, ParamSpec>>;

/** The error every bad option throws: it names the option, the value and what is allowed (each cut to one short line). */
export class OptionError extends Error {
  constructor(
    readonly owner: string,
    readonly option: string,
    readonly value: unknown,
    readonly allowed: string,
  ) {
    super(`${owner}: option ${quoteName(option)} got ${describe(value)}; allowed: ${allowed}`);
    this.name = 'OptionError';
  }
}

export { describe };

/** Own properties only: an options object from JSON may hold '__proto__', 'constructor', 'toString' … as keys. */
export function hasOwn(object: object, key: string): boolean {
  return Object.prototype.hasOwnProperty.call(object, key);
}

/**
 * The options argument of a constructor or setOptions: null and undefined are no options,
 * as three's materials take them (Material.setValues); a number, a string, an array is refused.
 */
export function optionsArgument(owner: string, options: unknown): Record<string, unknown> {
  if (options === null || options === undefined) return {};
  let array = true;
  try {
    array = Array.isArray(options); // throws for a revoked Proxy
  } catch {
    // refused below, like an array
  }
  if (typeof options !== 'object' || array) throw new OptionError(owner, '(options)', options, 'an object of options, or null or undefined');
  return options as Record<string, unknown>;
}

/**
 * The own enumerable entries of an options object, each read once. A key whose getter throws,
 * or an object whose keys cannot be listed (a revoked Proxy), is an OptionError naming it.
 */
export function ownEntries(owner: string, options: object, prefix = ''): [string, unknown][] {
  let keys: string[];
  try {
    keys = Object.keys(options);
  } catch {
    throw new OptionError(owner, prefix ? prefix.replace(/\.$/, '') : '(options)', UNREADABLE, 'an object whose keys can be listed');
  }
  return keys.map((key) => {
    try {
      return [key, (options as Record<string, unknown>)[key]];
    } catch {
      throw new OptionError(owner, prefix + key, UNREADABLE, 'a value that can be read (its getter threw)');
    }
  });
}

export function allowedText(spec: ParamSpec): string {
  switch (spec.type) {
    case 'color':
      return `a colour (THREE.Color, 0xrrggbb number, [r, g, b] of numbers ≥ 0, or a CSS colour string: ${COLOR_STRING_FORMS})${spec.nullable ? ' or null' : ''}`;
    case 'number': {
      const kind = spec.integer ? 'an integer' : 'a finite number';
      const lo = spec.min === undefined ? '' : `${spec.exclusiveMin ? '>' : '≥'} ${spec.min}`;
      const hi = spec.max === undefined ? '' : `≤ ${spec.max}`;
      return [kind, [lo, hi].filter(Boolean).join(' and ')].filter(Boolean).join(' ');
    }
    case 'enum':
      return `one of ${spec.values.map((v) => `'${v}'`).join(', ')}`;
    case 'boolean':
      return 'true or false';
    case 'texture':
      return 'a THREE.Texture or null';
    case 'vector3':
      return 'a THREE.Vector3 or [x, y, z] of finite numbers';
    case 'list':
      return `an array of at most ${spec.max} objects with keys ${Object.keys(spec.item).join(', ')}`;
    case 'text':
      return `text of at most ${spec.maxLength} characters`;
  }
}

/** Validated values: colours become THREE.Color, vectors THREE.Vector3, lists arrays of validated objects. */
export type ParamValue = Color | number | string | boolean | Texture | null | Vector3 | Record<string, unknown>[];

/**
 * Checks one value against its spec and returns it normalised, or throws OptionError.
 * A value that throws while it is looked at (a Proxy, a getter) is refused the same way:
 * whatever comes in, the only error that comes out names the option.
 */
export function validateParam(owner: string, name: string, spec: ParamSpec, value: unknown): ParamValue {
  let out: ParamValue | typeof BAD;
  try {
    out = check(owner, name, spec, value);
  } catch (e) {
    if (e instanceof OptionError) throw e;
    throw new OptionError(owner, name, value, allowedText(spec));
  }
  if (out === BAD) throw new OptionError(owner, name, value, allowedText(spec));
  return out;
}

const BAD = Symbol('bad');
const isFiniteTriple = (v: unknown): v is [number, number, number] =>
  Array.isArray(v) && v.length === 3 && v.every((c) => typeof c === 'number' && Number.isFinite(c));

function check(owner: string, name: string, spec: ParamSpec, value: unknown): ParamValue | typeof BAD {
  switch (spec.type) {
    case 'color':
      return checkColor(spec, value);
    case 'number': {
      if (typeof value !== 'number' || !Number.isFinite(value)) return BAD;
      if (spec.integer && !Number.isInteger(value)) return BAD;
      if (spec.min !== undefined && (spec.exclusiveMin ? value <= spec.min : value < spec.min)) return BAD;
      if (spec.max !== undefined && value > spec.max) return BAD;
      return value;
    }
    case 'enum':
      return typeof value === 'string' && spec.values.includes(value) ? value : BAD;
    case 'boolean':
      return typeof value === 'boolean' ? value : BAD;
    case 'texture':
      return checkTexture(owner, name, value);
    case 'vector3':
      return checkVector3(value);
    case 'text':
      return typeof value === 'string' && value.length <= spec.maxLength ? value : BAD;
    case 'list': {
      if (!Array.isArray(value) || value.length > spec.max) return BAD;
      return Array.from(value, (item: unknown, i) => {
        if (item === null || typeof item !== 'object' || Array.isArray(item)) {
          throw new OptionError(owner, `${name}[${i}]`, item, `an object with keys ${Object.keys(spec.item).join(', ')}`);
        }
        return validateOptions(owner, spec.item, item as Record<string, unknown>, `${name}[${i}].`, true);
      });
    }
  }
}

function checkColor(spec: ColorSpec, value: unknown): Color | null | typeof BAD {
  if (value === null && spec.nullable) return null;
  if (value instanceof Color) return value.clone();
  if (typeof value === 'number') return Number.isInteger(value) && value >= 0 && value <= 0xffffff ? new Color(value) : BAD;
  if (typeof value === 'string') return parseColorString(value) ?? BAD;
  // [r, g, b] in three's working (linear) space, like Color.setRGB; above 1 is allowed (HDR), below 0 is not.
  if (isFiniteTriple(value) && value.every((c) => c >= 0)) return new Color().setRGB(value[0], value[1], value[2]);
  return BAD;
}

/**
 * A texture option takes a THREE.Texture of the copy of three this library imports. A
 * look-alike ({ isTexture: true }) would fail later in the renderer, far from its cause; and a
 * texture of a second copy of three is mixed by the material with its own copy's objects (the
 * sampler copies of TextureMaterial, the mip colours), which three itself warns against
 * ("Multiple instances of Three.js being imported"). three is a peer dependency: one copy.
 */
function checkTexture(owner: string, name: string, value: unknown): Texture | null | typeof BAD {
  if (value === null || value === undefined) return null;
  if (value instanceof Texture) return value;
  if (typeof value === 'object' && (value as { isTexture?: unknown }).isTexture === true) {
    throw new OptionError(owner, name, value, 'a THREE.Texture of the three that shading-lab imports, or null (this object says isTexture but is not one: a look-alike, or a texture of a second copy of three)');
  }
  return BAD;
}

function checkVector3(value: unknown): Vector3 | typeof BAD {
  if (isFiniteTriple(value)) return new Vector3(value[0], value[1], value[2]);
  // A THREE.Vector3, or any { x, y, z } of finite numbers (what the option's type takes).
  if (value === null || typeof value !== 'object' || Array.isArray(value)) return BAD;
  const { x, y, z } = value as { x?: unknown; y?: unknown; z?: unknown };
  return [x, y, z].every((c) => typeof c === 'number' && Number.isFinite(c)) ? new Vector3(x as number, y as number, z as number) : BAD;
}

/**
 * Validates a whole options object: unknown keys are errors (a typo must not be
 * silently ignored), own keys only. With `fill`, missing options take their defaults.
 */
export function validateOptions(
  owner: string,
  schema: Schema,
  options: Record<string, unknown>,
  prefix = '',
  fill = false,
): Record<string, ParamValue> {
  const out: Record<string, ParamValue> = {};
  for (const [key, value] of ownEntries(owner, options, prefix)) {
    if (!hasOwn(schema, key)) throw new OptionError(owner, prefix + key, value, `a known option: ${Object.keys(schema).join(', ')}`);
    if (value === undefined) continue;
    out[key] = validateParam(owner, prefix + key, schema[key], value);
  }
  if (fill) {
    for (const [key, spec] of Object.entries(schema)) {
      if (!hasOwn(out, key)) out[key] = validateParam(owner, prefix + key, spec, defaultOf(spec));
    }
  }
  return out;
}

export function defaultOf(spec: ParamSpec): unknown {
  return spec.type === 'vector3' ? [...spec.default] : spec.type === 'list' ? [] : spec.default;
}

/** All defaults, validated (colours as THREE.Color). */
export function defaults(owner: string, schema: Schema): Record<string, ParamValue> {
  return validateOptions(owner, schema, {}, '', true);
}
