/**
 * A value as a short line of text, for error messages. Whatever a caller passes (a cyclic
 * object, a million-element array, a Proxy whose traps throw, a getter that throws, a
 * BigInt) gives a line of at most MAX_DESCRIPTION characters and never throws: an error
 * about a bad value must not be lost to an error while describing it.
 */
export const MAX_DESCRIPTION = 160;
const MAX_ITEMS = 6;
const MAX_DEPTH = 2;

/** Stands for a value that threw when it was read (a getter, a Proxy), in an OptionError. */
export const UNREADABLE: unique symbol = Symbol('a value that cannot be read');

export function describe(value: unknown): string {
  if (value === UNREADABLE) return 'a value that cannot be read';
  try {
    return cut(describeAt(value, 0, new Set()), MAX_DESCRIPTION);
  } catch {
    return 'a value that cannot be read';
  }
}

/** A name (an option's, a key's) as it appears in a message: quoted, escaped, cut. */
export function quoteName(name: string): string {
  return name.length > 80 ? `${JSON.stringify(name.slice(0, 60))}… (${name.length} characters)` : JSON.stringify(name);
}

function cut(text: string, max: number): string {
  return text.length > max ? `${text.slice(0, max - 1)}…` : text;
}

// Long text (a shader edit) is cut, so the message stays one readable line.
function describeString(value: string): string {
  return value.length > 80 ? `${JSON.stringify(value.slice(0, 60))}… (${value.length} characters)` : JSON.stringify(value);
}

function describeAt(value: unknown, depth: number, seen: Set<object>): string {
  switch (typeof value) {
    case 'string':
      return describeString(value);
    case 'number':
      return Object.is(value, -0) ? '-0' : String(value);
    case 'bigint':
      return cut(`${value}n`, 40);
    case 'symbol':
      return cut(value.toString(), 40);
    case 'function':
      return typeof value.name === 'string' && value.name ? `a function ${cut(value.name, 40)}` : 'a function';
    case 'boolean':
    case 'undefined':
      return String(value);
  }
  if (value === null) return 'null';
  const object = value as object;
  if (seen.has(object)) return '(cyclic)';
  seen.add(object);
  try {
    return describeObjectOrArray(object, depth, seen);
  } finally {
    seen.delete(object); // only an object inside itself is cyclic; one shown twice is not
  }
}

function describeObjectOrArray(object: object, depth: number, seen: Set<object>): string {
  if (Array.isArray(object)) return describeArray(object, depth, seen);
  const proto = Object.getPrototypeOf(object) as { constructor?: unknown } | null;
  if (proto !== null && proto !== Object.prototype) {
    const ctor = proto.constructor;
    const name = typeof ctor === 'function' && typeof ctor.name === 'string' ? ctor.name : '';
    return name ? `a ${cut(name, 40)}` : 'an object';
  }
  return describeObject(object as Record<string, unknown>, depth, seen);
}

function describeArray(array: unknown[], depth: number, seen: Set<object>): string {
  if (depth >= MAX_DEPTH) return `an array of ${array.length} items`;
  const shown = array.slice(0, MAX_ITEMS).map((v) => describeAt(v, depth + 1, seen));
  const more = array.length > MAX_ITEMS ? `, … (${array.length} items)` : '';
  return `[${shown.join(', ')}${more}]`;
}

function describeObject(object: Record<string, unknown>, depth: number, seen: Set<object>): string {
  const keys = Object.keys(object);
  if (depth >= MAX_DEPTH) return `an object with ${keys.length} keys`;
  const shown = keys.slice(0, MAX_ITEMS).map((k) => `${quoteName(k)}:${describeAt(object[k], depth + 1, seen)}`);
  const more = keys.length > MAX_ITEMS ? `,… (${keys.length} keys)` : '';
  return `{${shown.join(',')}${more}}`;
}
