import type { Color, Texture, Vector3 } from 'three';
import { hasOwn, OptionError, ownEntries, validateParam, type ParamSpec, type ParamValue, type Schema } from '../params/schema';
import { isTextureRef, TEXTURE_REF } from '../params/threeJSON';

/** three's toJSON meta: where textures (and their images) are collected. */
export type JSONMeta = { textures?: Record<string, unknown>; images?: Record<string, unknown> } | string | undefined;

/** The key of our options in a material's JSON, beside three's own fields. */
export const OPTIONS_KEY = 'shadingLab';

// One option's JSON form: colours as hex numbers, vectors as [x, y, z], textures by uuid
// (their data goes to meta.textures, as three's Material.toJSON does it).
function valueToJSON(spec: ParamSpec, value: ParamValue, meta: JSONMeta): unknown {
  if (value === null) return null;
  switch (spec.type) {
    case 'color':
      return (value as Color).getHex();
    case 'vector3':
      return (value as Vector3).toArray();
    case 'texture':
      return meta && typeof meta === 'object' ? (value as Texture).toJSON(meta as never).uuid : (value as Texture).uuid;
    case 'list':
      return (value as Record<string, ParamValue>[]).map((item) => optionsToJSON(spec.item, item, meta));
    default:
      return value;
  }
}

/** The options as JSON (a few hundred bytes: no uniforms, no shader text). */
export function optionsToJSON(schema: Schema, params: Record<string, ParamValue>, meta: JSONMeta): Record<string, unknown> {
  return Object.fromEntries(Object.entries(schema).map(([name, spec]) => [name, valueToJSON(spec, params[name], meta)]));
}

/**
 * The inverse of optionsToJSON, every field checked: values ready for setOptions (textures
 * looked up by uuid), or an OptionError naming the field ('shadingLab.fixedLights[0].type').
 * An absent block is no options; a key that is not an option is an error, as in a
 * constructor (a tampered or mistyped field must not vanish in silence).
 */
export function optionsFromJSON(owner: string, schema: Schema, data: unknown, textures: Record<string, Texture>, prefix = `${OPTIONS_KEY}.`): Record<string, ParamValue> {
  if (data === undefined) return {};
  if (data === null || typeof data !== 'object' || Array.isArray(data)) {
    throw new OptionError(owner, prefix.slice(0, -1), data, 'an object of options (what toJSON writes)');
  }
  const out: Record<string, ParamValue> = {};
  for (const [name, value] of ownEntries(owner, data, prefix)) {
    if (!hasOwn(schema, name)) throw new OptionError(owner, prefix + name, value, `a known option: ${Object.keys(schema).join(', ')}`);
    out[name] = valueFromJSON(owner, prefix + name, schema[name], value, textures);
  }
  return out;
}

function valueFromJSON(owner: string, field: string, spec: ParamSpec, value: unknown, textures: Record<string, Texture>): ParamValue {
  if (spec.type === 'texture') {
    if (value === null) return null;
    if (!isTextureRef(value, textures)) throw new OptionError(owner, field, value, TEXTURE_REF);
    return textures[value];
  }
  if (spec.type !== 'list') return validateParam(owner, field, spec, value);
  if (!Array.isArray(value) || value.length > spec.max) {
    throw new OptionError(owner, field, value, `an array of at most ${spec.max} objects with keys ${Object.keys(spec.item).join(', ')}`);
  }
  const items = Array.from(value, (item: unknown, i) => {
    if (item === null || typeof item !== 'object' || Array.isArray(item)) {
      throw new OptionError(owner, `${field}[${i}]`, item, `an object with keys ${Object.keys(spec.item).join(', ')}`);
    }
    return optionsFromJSON(owner, spec.item, item, textures, `${field}[${i}].`);
  });
  return validateParam(owner, field, spec, items);
}
