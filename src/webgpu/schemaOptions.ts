// The schema side of a node material: the same validation, errors, aliases and JSON as the WebGL
// classes' SchemaMaterial (src/materials/SchemaMaterial.ts), for a class that must extend one of
// three's node materials instead of ShaderMaterial. The schemas themselves are src/params'.
import type { Texture } from 'three';
import { hasOwn, OptionError, optionsArgument, ownEntries, validateOptions, validateParam, type ParamValue, type Schema } from '../params/schema';
import { assignThreeParameter, checkThreeParameter, type Kind } from '../params/threeParameters';
import { hasFixedLights } from './classicLit';

/** three's `color` is our `diffuse`, as in the WebGL classes. */
const ALIASES: Record<string, string> = { color: 'diffuse' };

export interface SchemaHost {
  readonly owner: string;
  readonly schema: Schema;
  readonly threeParameters: Record<string, Kind>;
}

/** The option an alias names, where the schema has that option. */
export function aliasOf(schema: Schema, key: string): string | undefined {
  const alias = hasOwn(ALIASES, key) ? ALIASES[key] : undefined;
  return alias !== undefined && hasOwn(schema, alias) ? alias : undefined;
}

/** Options split into ours (validated) and three's (checked), as SchemaMaterial's constructor and setOptions take them. */
export function splitOptions(host: SchemaHost, options: unknown): { own: Record<string, ParamValue>; three: Record<string, unknown> } {
  const own: Record<string, unknown> = Object.create(null);
  const three: Record<string, unknown> = Object.create(null);
  const entries = ownEntries(host.owner, optionsArgument(host.owner, options));
  for (const [key, value] of entries) {
    if (value === undefined) continue;
    const alias = aliasOf(host.schema, key);
    if (alias) {
      if (entries.some(([k, v]) => k === alias && v !== undefined)) throw new OptionError(host.owner, key, value, `only one of "${key}" and "${alias}" (the same colour)`);
      own[alias] = validateParam(host.owner, key, host.schema[alias], value);
    } else if (!hasOwn(host.schema, key) && hasOwn(host.threeParameters, key)) {
      checkThreeParameter(host.owner, host.threeParameters, key, value);
      three[key] = value;
    } else {
      own[key] = value;
    }
  }
  return { own: validateOptions(host.owner, host.schema, own), three };
}

/** The schema option a name stands for, or the OptionError a constructor gives for it. */
export function optionName(host: SchemaHost, name: string, value: unknown): string {
  if (typeof name === 'string' && hasOwn(host.schema, name)) return name;
  const alias = typeof name === 'string' ? aliasOf(host.schema, name) : undefined;
  if (alias) return alias;
  throw new OptionError(host.owner, String(name), value, `a known option: ${Object.keys(host.schema).join(', ')}`);
}

interface ParamTarget {
  readonly params?: Record<string, ParamValue>;
  setParam(name: string, value: unknown): void;
}

const installed = new WeakSet<object>();

/**
 * Every schema option (and `color`, three's name of `diffuse`) as an accessor on the class
 * prototype, once per class, before three's constructor assigns its defaults (those
 * assignments are ignored: the schema's defaults follow). three's nodes then read the
 * material's `color`, `specular`, `shininess`, `emissive`, `map` through them.
 */
export function installSchemaProperties(cls: { prototype: object }, schema: Schema): void {
  if (installed.has(cls)) return;
  installed.add(cls);
  const names = [...Object.keys(schema), ...Object.keys(ALIASES).filter((a) => aliasOf(schema, a))];
  for (const name of names) {
    const option = aliasOf(schema, name) ?? name;
    Object.defineProperty(cls.prototype, name, {
      configurable: true,
      enumerable: true,
      get(this: ParamTarget) {
        return this.params?.[option];
      },
      set(this: ParamTarget, value: unknown) {
        if (this.params) this.setParam(name, value);
      },
    });
  }
}

/** The textures an option set holds (for dispose and JSON). */
export const texturesOf = (params: Record<string, ParamValue>): Texture[] => Object.values(params).filter((v): v is Texture => !!v && (v as Texture).isTexture === true);

/** A node material whose options are a schema: its values, and the one way each validated value is stored. */
export interface OptionHost extends SchemaHost {
  readonly params: Record<string, ParamValue>;
  needsUpdate: boolean;
}
/** What a class does with a validated value besides storing it (uniforms, side, warnings). */
export type ApplyOption = (name: string, value: ParamValue) => void;

/**
 * Stores a validated value, as SchemaMaterial does: the material is rebuilt where the option
 * changes the program, and where fixed lights come or go (they are data otherwise).
 */
export function storeOption(host: OptionHost, name: string, value: ParamValue, apply: ApplyOption): void {
  const before = host.params[name];
  if (name === 'fixedLights' && hasFixedLights(before) !== hasFixedLights(value)) host.needsUpdate = true;
  host.params[name] = value;
  apply(name, value);
  const spec = host.schema[name];
  if ('program' in spec && spec.program && before !== value) host.needsUpdate = true;
}

/** The constructor's work: the schema's defaults, then `options` (ours and three's), everything validated before anything is stored. */
export function initOptions(host: OptionHost, options: unknown, apply: ApplyOption): void {
  const { own, three } = splitOptions(host, options);
  const values = { ...validateOptions(host.owner, host.schema, {}, '', true), ...own };
  Object.defineProperty(host, 'params', { value: {}, enumerable: false });
  for (const [key, value] of Object.entries(values)) storeOption(host, key, value, apply);
  for (const [key, value] of Object.entries(three)) assignThreeParameter(host as unknown as Record<string, unknown>, key, value);
}

/** setParam: one option validated and stored, by its name or alias. */
export function setOption(host: OptionHost, name: string, value: unknown, apply: ApplyOption): void {
  const option = optionName(host, name, value);
  storeOption(host, option, validateParam(host.owner, name, host.schema[option], value), apply);
}

/** setOptions: several options (ours and three's), all validated before any is stored. */
export function setOptions(host: OptionHost, options: unknown, apply: ApplyOption): void {
  const { own, three } = splitOptions(host, options);
  for (const [key, value] of Object.entries(own)) storeOption(host, key, value, apply);
  for (const [key, value] of Object.entries(three)) assignThreeParameter(host as unknown as Record<string, unknown>, key, value);
}
