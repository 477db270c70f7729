import { Color } from 'three';
import { OptionError, validateParam, type ParamSpec, type ParamValue, type Schema } from './schema';

/** Text form of one value, for URLs and CLI flags. Textures have none. */
export function formatParam(spec: ParamSpec, value: unknown): string | undefined {
  switch (spec.type) {
    case 'color':
      return value === null ? 'none' : (value as Color).getHexString();
    case 'number':
      return String(Number((value as number).toPrecision(6)));
    case 'enum':
    case 'boolean':
    case 'text':
      return String(value);
    case 'vector3': {
      const v = value as { x: number; y: number; z: number } | number[];
      return (Array.isArray(v) ? v : [v.x, v.y, v.z]).map((c) => Number(c.toPrecision(6))).join(',');
    }
    case 'list':
      return JSON.stringify(
        (value as Record<string, unknown>[]).map((item) =>
          Object.fromEntries(Object.entries(item).map(([k, v]) => [k, formatParam(spec.item[k], v)])),
        ),
      );
    case 'texture':
      return undefined;
  }
}

/** Parses the text form back; throws OptionError naming the option when the text is wrong. */
export function parseParam(owner: string, name: string, spec: ParamSpec, text: string): ParamValue {
  const bad = (): never => {
    throw new OptionError(owner, name, text, allowedTextForText(spec));
  };
  switch (spec.type) {
    case 'color': {
      const t = text.trim();
      if (t === 'none' && spec.nullable) return null;
      const hex = /^#?([0-9a-f]{6})$/i.exec(t);
      return validateParam(owner, name, spec, hex ? `#${hex[1]}` : t);
    }
    case 'number': {
      if (!/^\s*[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?\s*$/i.test(text)) return bad();
      return validateParam(owner, name, spec, Number(text));
    }
    case 'enum':
    case 'text':
      return validateParam(owner, name, spec, text);
    case 'boolean':
      if (text !== 'true' && text !== 'false') return bad();
      return text === 'true';
    case 'vector3': {
      const parts = text.split(',').map((p) => p.trim());
      if (parts.length !== 3 || parts.some((p) => !/^[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i.test(p))) return bad();
      return validateParam(owner, name, spec, parts.map(Number));
    }
    case 'list': {
      let items: unknown;
      try {
        items = JSON.parse(text);
      } catch {
        return bad();
      }
      if (!Array.isArray(items) || items.length > spec.max) return bad();
      return items.map((item, i) => {
        if (item === null || typeof item !== 'object' || Array.isArray(item)) return bad();
        const out: Record<string, ParamValue> = {};
        for (const [k, v] of Object.entries(item as Record<string, unknown>)) {
          const sub = spec.item[k];
          if (!sub) throw new OptionError(owner, `${name}[${i}].${k}`, v, `a known key: ${Object.keys(spec.item).join(', ')}`);
          out[k] = parseParam(owner, `${name}[${i}].${k}`, sub, String(v));
        }
        return (validateParam(owner, name, spec, [out]) as Record<string, unknown>[])[0];
      }) as ParamValue;
    }
    case 'texture':
      return bad();
  }
}

function allowedTextForText(spec: ParamSpec): string {
  switch (spec.type) {
    case 'number':
      return 'a decimal number';
    case 'boolean':
      return "'true' or 'false'";
    case 'vector3':
      return "three comma-separated numbers 'x,y,z'";
    case 'list':
      return 'a JSON array of objects';
    default:
      return 'no text form (set it in code)';
  }
}

/** Writes every value that differs from the default, so shared URLs stay short. */
export function writeQuery(schema: Schema, values: Record<string, unknown>, defaults: Record<string, unknown>, into: URLSearchParams, prefix = ''): void {
  for (const [key, spec] of Object.entries(schema)) {
    if (!(key in values)) continue;
    const text = formatParam(spec, values[key]);
    if (text === undefined) continue;
    const def = key in defaults ? formatParam(spec, defaults[key]) : undefined;
    if (text === def) into.delete(prefix + key);
    else into.set(prefix + key, text);
  }
}

/**
 * Reads the schema's options from a query string. Bad entries do not throw: they
 * come back as errors, so the caller can keep its last good state and say why.
 */
export function readQuery(owner: string, schema: Schema, query: URLSearchParams, prefix = ''): { values: Record<string, ParamValue>; errors: OptionError[] } {
  const values: Record<string, ParamValue> = {};
  const errors: OptionError[] = [];
  for (const [key, text] of query) {
    if (!key.startsWith(prefix)) continue;
    const name = key.slice(prefix.length);
    // Own keys only: a name on Object.prototype (`constructor`, `toString`) is no option.
    if (!Object.hasOwn(schema, name)) continue;
    const spec = schema[name];
    try {
      values[name] = parseParam(owner, name, spec, text);
    } catch (e) {
      if (e instanceof OptionError) errors.push(e);
      else throw e;
    }
  }
  return { values, errors };
}
