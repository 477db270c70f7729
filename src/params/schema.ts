import { Color, Texture, Vector3, type ColorRepresentation } from 'three';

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

/** The error every bad option throws: it names the option, the value and what is allowed. */
export class OptionError extends Error {
  constructor(
    readonly owner: string,
    readonly option: string,
    readonly value: unknown,
    readonly allowed: string,
  ) {
    super(`${owner}: option "${option}" got ${describe(value)}; allowed: ${allowed}`);
    this.name = 'OptionError';
  }
}

export function describe(value: unknown): string {
  // Long text (a shader edit) is cut, so the message stays one readable line.
  if (typeof value === 'string') return value.length > 80 ? `${JSON.stringify(value.slice(0, 60))}… (${value.length} characters)` : JSON.stringify(value);
  if (typeof value === 'number') return Number.isNaN(value) ? 'NaN' : String(value);
  if (value === null || value === undefined) return String(value);
  if (Array.isArray(value)) return `[${value.map(describe).join(', ')}]`;
  if (typeof value === 'object') {
    const ctor = (value as object).constructor?.name;
    return ctor && ctor !== 'Object' ? `a ${ctor}` : JSON.stringify(value) ?? 'an object';
  }
  return `${typeof value} ${String(value)}`;
}

export function allowedText(spec: ParamSpec): string {
  switch (spec.type) {
    case 'color':
      return `a colour (THREE.Color, 0xrrggbb number, CSS colour string or [r, g, b] in 0..1)${spec.nullable ? ' or null' : ''}`;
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

function isColorString(value: string): boolean {
  // THREE.Color.setStyle only warns on bad input; check the forms it really parses.
  if (/^#([0-9a-f]{3}|[0-9a-f]{6})$/i.test(value)) return true;
  if (/^(rgb|rgba|hsl|hsla)\(/i.test(value)) return true;
  return Object.prototype.hasOwnProperty.call(Color.NAMES, value.toLowerCase());
}

/** Checks one value against its spec and returns it normalised, or throws OptionError. */
export function validateParam(owner: string, name: string, spec: ParamSpec, value: unknown): ParamValue {
  const fail = (): never => {
    throw new OptionError(owner, name, value, allowedText(spec));
  };
  switch (spec.type) {
    case 'color': {
      if (value === null && spec.nullable) return null;
      if (value instanceof Color) return value.clone();
      if (typeof value === 'number' && Number.isInteger(value) && value >= 0 && value <= 0xffffff) return new Color(value);
      if (typeof value === 'string' && isColorString(value.trim())) return new Color(value.trim());
      if (Array.isArray(value) && value.length === 3 && value.every((c) => typeof c === 'number' && Number.isFinite(c) && c >= 0)) {
        return new Color().setRGB(value[0], value[1], value[2]);
      }
      return fail();
    }
    case 'number': {
      if (typeof value !== 'number' || !Number.isFinite(value)) return fail();
      if (spec.integer && !Number.isInteger(value)) return fail();
      if (spec.min !== undefined && (spec.exclusiveMin ? value <= spec.min : value < spec.min)) return fail();
      if (spec.max !== undefined && value > spec.max) return fail();
      return value;
    }
    case 'enum':
      if (typeof value !== 'string' || !spec.values.includes(value)) return fail();
      return value;
    case 'boolean':
      if (typeof value !== 'boolean') return fail();
      return value;
    case 'texture':
      if (value === null || value === undefined) return null;
      if (!(value as Texture).isTexture) return fail();
      return value as Texture;
    case 'vector3': {
      if ((value as Vector3)?.isVector3) {
        const v = value as Vector3;
        if (![v.x, v.y, v.z].every(Number.isFinite)) return fail();
        return v.clone();
      }
      if (Array.isArray(value) && value.length === 3 && value.every((c) => typeof c === 'number' && Number.isFinite(c))) {
        return new Vector3(value[0], value[1], value[2]);
      }
      return fail();
    }
    case 'text':
      if (typeof value !== 'string' || value.length > spec.maxLength) return fail();
      return value;
    case 'list': {
      if (!Array.isArray(value) || value.length > spec.max) return fail();
      return value.map((item, i) => {
        if (item === null || typeof item !== 'object' || Array.isArray(item)) {
          throw new OptionError(owner, `${name}[${i}]`, item, `an object with keys ${Object.keys(spec.item).join(', ')}`);
        }
        return validateOptions(owner, spec.item, item as Record<string, unknown>, `${name}[${i}].`, true);
      });
    }
  }
}

/**
 * Validates a whole options object: unknown keys are errors (a typo must not be
 * silently ignored). With `fill`, missing options take their defaults.
 */
export function validateOptions(
  owner: string,
  schema: Schema,
  options: Record<string, unknown>,
  prefix = '',
  fill = false,
): Record<string, ParamValue> {
  const out: Record<string, ParamValue> = {};
  for (const key of Object.keys(options)) {
    if (!Object.prototype.hasOwnProperty.call(schema, key)) {
      throw new OptionError(owner, prefix + key, options[key], `a known option: ${Object.keys(schema).join(', ')}`);
    }
    if (options[key] === undefined) continue;
    out[key] = validateParam(owner, prefix + key, schema[key], options[key]);
  }
  if (fill) {
    for (const [key, spec] of Object.entries(schema)) {
      if (!(key in out)) out[key] = validateParam(owner, prefix + key, spec, defaultOf(spec));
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
