import type { Color, Texture, Vector3 } from 'three';
import type { ParamSpec, ParamValue, Schema } from '../params/schema';

/** three's toJSON meta: where textures (and their images) are collected. */
export type JSONMeta = { textures?: Record<string, unknown>; images?: Record<string, unknown> } | string | undefined;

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

/** The inverse of optionsToJSON: values ready for setOptions (textures looked up by uuid). */
export function optionsFromJSON(schema: Schema, data: Record<string, unknown>, textures: Record<string, Texture>): Record<string, unknown> {
  const out: Record<string, unknown> = {};
  for (const [name, value] of Object.entries(data)) {
    const spec = schema[name];
    if (!spec) continue; // an option of another version: ignored rather than fatal
    if (spec.type === 'texture') out[name] = value === null ? null : (textures?.[value as string] ?? null);
    else if (spec.type === 'list') out[name] = (value as Record<string, unknown>[]).map((item) => optionsFromJSON(spec.item, item, textures));
    else out[name] = value;
  }
  return out;
}
