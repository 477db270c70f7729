import { Texture } from 'three';
import { hasOwn, OptionError, ownEntries } from './schema';
import type { Kind } from './threeParameters';

/**
 * three's own fields of a material's JSON (what Material.toJSON writes: side, opacity,
 * normalScale as [x, y], textures by uuid …), checked before three's Material.fromJSON reads
 * them: three assigns whatever is there, so a tampered file would leave `side: "x"` or a NaN
 * colour on the material. Only the fields of the material's own parameter table are kept
 * (and uuid): fields of other material types mean nothing to ours, and our own options come
 * from the `shadingLab` block alone.
 */
export function threeFieldsFromJSON(owner: string, table: Record<string, Kind>, json: object, textures: Record<string, Texture>): Record<string, unknown> {
  const out: Record<string, unknown> = {};
  for (const [key, value] of ownEntries(owner, json)) {
    if (key === 'uuid') {
      if (typeof value !== 'string') throw new OptionError(owner, key, value, 'a string');
      out.uuid = value;
    } else if (hasOwn(table, key) && value !== undefined) {
      const allowed = jsonAllowed(table[key], value, textures);
      if (allowed) throw new OptionError(owner, key, value, allowed);
      out[key] = value;
    }
  }
  return out;
}

const EULER_ORDERS = ['XYZ', 'YXZ', 'ZXY', 'ZYX', 'YZX', 'XZY'];
const finite = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);
const finiteArray = (v: unknown, n: number): boolean => Array.isArray(v) && v.length === n && v.every(finite);
const plainObject = (v: unknown): v is Record<string, unknown> => v !== null && typeof v === 'object' && !Array.isArray(v);

/** What the field's JSON form must be, when `value` is not that (undefined when it is). */
function jsonAllowed(k: Kind, value: unknown, textures: Record<string, Texture>): string | undefined {
  switch (k.kind) {
    case 'number':
      return finite(value) ? undefined : 'a finite number';
    case 'numberOrNull':
      return value === null || finite(value) ? undefined : 'a finite number or null';
    case 'boolean':
      return typeof value === 'boolean' ? undefined : 'true or false';
    case 'string':
      return typeof value === 'string' ? undefined : 'a string';
    case 'stringOrNull':
      return value === null || typeof value === 'string' ? undefined : 'a string or null';
    case 'color':
      return Number.isInteger(value) && (value as number) >= 0 && (value as number) <= 0xffffff ? undefined : 'a colour as a 0xrrggbb number';
    case 'texture':
      return isTextureRef(value, textures) ? undefined : TEXTURE_REF;
    case 'vector2':
      return finite(value) || finiteArray(value, 2) ? undefined : '[x, y] of finite numbers';
    case 'euler':
      return isEulerJSON(value) ? undefined : `[x, y, z] of finite numbers and an order (${EULER_ORDERS.join(', ')})`;
    case 'planes':
      return Array.isArray(value) && value.every((p) => plainObject(p) && finiteArray(p.normal, 3) && finite(p.constant)) ? undefined : 'an array of planes { normal: [x, y, z], constant }';
    case 'object':
      return plainObject(value) ? undefined : 'a plain object';
    case 'constant':
      return (k.nullable && value === null) || Object.values(k.values).includes(value as number)
        ? undefined
        : `one of ${Object.values(k.values).join(', ')}${k.nullable ? ' or null' : ''}`;
  }
}

function isEulerJSON(v: unknown): boolean {
  if (!Array.isArray(v) || (v.length !== 3 && v.length !== 4)) return false;
  return v.slice(0, 3).every(finite) && (v.length === 3 || EULER_ORDERS.includes(v[3] as string));
}

/** What a texture field of a material's JSON may be. */
export const TEXTURE_REF = "the uuid of a texture given to the loader (MaterialLoader's setTextures, as ObjectLoader does), or null";

/** A texture field's value: a uuid the loader was given a THREE.Texture for. */
export function isTextureRef(value: unknown, textures: Record<string, Texture>): value is string {
  return typeof value === 'string' && !!textures && hasOwn(textures, value) && textures[value] instanceof Texture;
}
