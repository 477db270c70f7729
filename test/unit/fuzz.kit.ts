// The seeded fuzzer's parts: a PRNG, values drawn for a spec with what the test expects of each
// (valid: must be taken; bad: must be an OptionError naming it), and the checks every case makes.
// The expectations are the test's own reading of each option's declared type and range (the
// schemas are data); nothing here calls the validation it judges.
import { Color, MaterialLoader, Texture, Vector3 } from 'three';
import { afterAll, beforeAll, expect } from 'vitest';
import { PatternMaterial } from '../../src/materials/PatternMaterial';
import { PatternGroundTruthMaterial } from '../../src/materials/pattern/PatternGroundTruthMaterial';
import { PhongModelMaterial } from '../../src/materials/PhongModelMaterial';
import { TextureMaterial } from '../../src/materials/TextureMaterial';
import { OptionError, type ParamSpec, type Schema } from '../../src/params/schema';
import type { Kind } from '../../src/params/threeParameters';
import { mulberry32 } from '../shared/random';

export { mulberry32 };

/** A fuzzed material: its schema and three's parameters are what the cases are drawn from. */
export type FuzzedMaterial = PhongModelMaterial & { schema: Schema; threeParameters: Record<string, Kind> };
/** Every material class, by the type name MaterialLoader knows it by. */
export const FUZZED_CLASSES = [
  ['PhongModelMaterial', PhongModelMaterial],
  ['PatternMaterial', PatternMaterial],
  ['TextureMaterial', TextureMaterial],
  ['PatternGroundTruthMaterial', PatternGroundTruthMaterial],
] as unknown as [string, new (o?: unknown) => FuzzedMaterial][];

/** For the whole file: the classes registered with MaterialLoader, and Object.prototype as it was at the start when it ends. */
export function fuzzFileSetup(): void {
  let before = '';
  beforeAll(() => {
    before = prototypeSnapshot();
    for (const [type, cls] of FUZZED_CLASSES) MaterialLoader.registerMaterial(type, cls);
  });
  afterAll(() => expect(prototypeSnapshot()).toBe(before));
}


export class Rng {
  readonly next: () => number;
  constructor(seed: number) {
    this.next = mulberry32(seed);
  }
  int(lo: number, hi: number): number {
    return lo + Math.floor(this.next() * (hi - lo + 1));
  }
  pick<T>(items: readonly T[]): T {
    return items[Math.floor(this.next() * items.length)];
  }
  chance(p: number): boolean {
    return this.next() < p;
  }
}

/** A value and whether it must be taken ('valid') or refused ('bad'). */
export type Drawn = { value: unknown; valid: boolean };

/** Textures of this three, the only ones a texture option takes; looked up by uuid when loading. */
export const TEXTURES = [new Texture(), new Texture()];
export const TEXTURES_BY_UUID = Object.fromEntries(TEXTURES.map((t) => [t.uuid, t]));

// Colour strings three parses fully, and strings that are no colour (or one three would alter).
const GOOD_COLOR_STRINGS = ['#abc', '#A0B1C2', 'rgb(1, 2, 3)', 'rgba(255,0,0,1)', 'rgb(10%,50.5%,0%)', 'hsl(200, 50%, 40%)', 'hsla(-30,10%,90%,1)', 'skyblue', 'Gold'];
const BAD_COLOR_STRINGS = ['rgb(foo)', 'rgb(1,2)', 'rgb(1,2,3)x', 'rgb(256,0,0)', 'rgba(1,2,3,0.5)', 'hsl(1,2,3)', '#ggg', '#1234', 'reddish', 'constructor', '__proto__', '', 'x'.repeat(300)];

const cyclicArray: unknown[] = [1];
cyclicArray.push(cyclicArray);
const cyclicObject: Record<string, unknown> = {};
cyclicObject.self = cyclicObject;
const revoked = Proxy.revocable({}, {});
revoked.revoke();
const HUGE_ARRAY = new Array(1e6).fill(1);
/** Values no option takes: cyclic, huge, hostile (each throws when looked at in its own way). */
export const HOSTILE: unknown[] = [
  cyclicArray,
  cyclicObject,
  HUGE_ARRAY,
  'h'.repeat(1e5),
  JSON.parse('['.repeat(500) + ']'.repeat(500)),
  new Proxy({}, new Proxy({}, { get: () => () => { throw new TypeError('trap'); } })),
  revoked.proxy,
  Object.defineProperty({}, 'x', { enumerable: true, get: () => { throw new RangeError('getter'); } }),
  Symbol('s'),
  10n,
  () => 1,
  Object.create(null),
  { isTexture: true },
  { isColor: true, r: 1, g: 1, b: 1 },
  { isVector3: true },
  new Date(0),
  /x/,
  new Map(),
  JSON.parse('{"__proto__": {"polluted": true}}'),
  JSON.parse('{"constructor": {"prototype": {"polluted": true}}}'),
];

const finiteNumbers = [0, -0, 1, -1, 0.5, 1e-300, 1e300, -1e300, 123.456];

/** A value for one of our options: valid about half the time. */
export function drawForSpec(rng: Rng, spec: ParamSpec, depth = 0): Drawn {
  if (rng.chance(0.08)) return { value: rng.pick(HOSTILE), valid: false };
  const valid = rng.chance(0.55);
  return { value: valid ? validFor(rng, spec, depth) : badFor(rng, spec), valid };
}

function validFor(rng: Rng, spec: ParamSpec, depth: number): unknown {
  switch (spec.type) {
    case 'color': {
      const forms = [
        () => new Color(rng.next(), rng.next(), rng.next()),
        () => rng.int(0, 0xffffff),
        () => rng.pick(GOOD_COLOR_STRINGS),
        () => [rng.next() * 2, rng.next(), 0],
        () => (spec.nullable ? null : 0),
      ];
      return rng.pick(forms)();
    }
    case 'number':
      return numberIn(rng, spec);
    case 'enum':
      return rng.pick(spec.values);
    case 'boolean':
      return rng.chance(0.5);
    case 'texture':
      return rng.chance(0.5) ? null : rng.pick(TEXTURES);
    case 'vector3': {
      const xyz = [rng.pick(finiteNumbers), rng.pick(finiteNumbers), rng.pick(finiteNumbers)];
      return rng.pick([() => xyz, () => new Vector3(...xyz), () => ({ x: xyz[0], y: xyz[1], z: xyz[2] })])();
    }
    case 'list':
      return Array.from({ length: rng.int(0, depth > 0 ? 0 : spec.max) }, () => validObject(rng, spec.item, depth + 1));
    case 'text':
      return 'x'.repeat(rng.int(0, spec.maxLength));
  }
}

function numberIn(rng: Rng, spec: Extract<ParamSpec, { type: 'number' }>): number {
  const lo = spec.min ?? -1e6;
  const hi = spec.max ?? lo + 1e6;
  const candidates = [lo, hi, lo + (hi - lo) * rng.next(), Math.round(lo + (hi - lo) * rng.next())].filter(
    (v) => Number.isFinite(v) && !(spec.exclusiveMin && v <= lo) && (!spec.integer || Number.isInteger(v)) && v >= lo && v <= hi,
  );
  return candidates.length ? rng.pick(candidates) : (spec.min ?? 0) + 1;
}

function badFor(rng: Rng, spec: ParamSpec): unknown {
  const common = [null, true, 'x', {}, [], NaN];
  switch (spec.type) {
    case 'color':
      return rng.pick([...common.filter((v) => !(v === null && spec.nullable)), ...BAD_COLOR_STRINGS, 0x1000000, -1, 1.5, [1, 2], [1, 2, -1], [NaN, 0, 0], [1, 2, 3, 4]]);
    case 'number': {
      const out: unknown[] = [NaN, Infinity, -Infinity, '5', null, true, [1]];
      if (spec.min !== undefined) out.push(spec.exclusiveMin ? spec.min : spec.min - 1);
      if (spec.max !== undefined) out.push(spec.max + 1, spec.max * 10 + 1);
      if (spec.integer) out.push((spec.min ?? 0) + 0.5);
      return rng.pick(out);
    }
    case 'enum':
      return rng.pick([...common, 'nope', spec.values[0].toUpperCase() + '!', 5, '__proto__', 'constructor', 'toString']);
    case 'boolean':
      return rng.pick([0, 1, 'true', null, [], {}]);
    case 'texture':
      return rng.pick([{ isTexture: true }, 'map.png', 5, {}, [], true]);
    case 'vector3':
      return rng.pick([[1, 2], [1, 2, NaN], [1, 2, Infinity], '1,2,3', { x: 1, y: 2 }, { x: '1', y: 2, z: 3 }, null, 5, [1, 2, 3, 4]]);
    case 'list':
      return rng.pick([
        'x',
        {},
        [1],
        [null],
        [[]],
        Array.from({ length: spec.max + 1 }, () => ({})),
        [{ type: 'area' }],
        [{ unknown: 1 }],
        [JSON.parse('{"__proto__": {"type": "point"}}')],
        [{ toString: 1 }],
      ]);
    case 'text':
      return rng.pick([5, null, 'x'.repeat(spec.maxLength + 1)]);
  }
}

/** An object of valid options of a schema (a random subset of its keys). */
export function validObject(rng: Rng, schema: Schema, depth = 0): Record<string, unknown> {
  const out: Record<string, unknown> = {};
  for (const [key, spec] of Object.entries(schema)) if (rng.chance(0.5)) out[key] = validFor(rng, spec, depth);
  return out;
}

/** A value for one of three's parameters, with its validity by the kind's meaning (three's types). */
export function drawForKind(rng: Rng, kind: Kind): Drawn {
  const hostile = rng.pick(HOSTILE);
  const pool: Drawn[] = [
    { value: hostile, valid: typeof hostile === 'string' && (kind.kind === 'string' || kind.kind === 'stringOrNull') },
    { value: 'x', valid: kind.kind === 'string' || kind.kind === 'stringOrNull' },
    { value: null, valid: ['stringOrNull', 'numberOrNull', 'texture', 'planes'].includes(kind.kind) || (kind.kind === 'constant' && !!kind.nullable) },
    { value: true, valid: kind.kind === 'boolean' },
    { value: NaN, valid: false },
    { value: 0.5, valid: kind.kind === 'number' || kind.kind === 'numberOrNull' },
  ];
  if (kind.kind === 'constant') pool.push({ value: rng.pick(Object.values(kind.values)), valid: true }, { value: 12345, valid: false });
  if (kind.kind === 'color') pool.push({ value: rng.pick(GOOD_COLOR_STRINGS), valid: true }, { value: rng.pick(BAD_COLOR_STRINGS), valid: false }, { value: 0xffffff + 1, valid: false });
  if (kind.kind === 'texture') pool.push({ value: rng.pick(TEXTURES), valid: true }, { value: { isTexture: true }, valid: false });
  return rng.pick(pool);
}

/** Own keys that are no option (prototype names included): each must be refused by name. */
export const UNKNOWN_KEYS = ['nope', 'Shininess', '__proto__', 'constructor', 'toString', 'hasOwnProperty', 'valueOf', 'isPrototypeOf', '__defineSetter__', '', 'k'.repeat(1000)];

/** Sets an own, enumerable key (works for '__proto__' too, as JSON.parse makes it). */
export function setOwn(target: Record<string, unknown>, key: string, value: unknown): void {
  Object.defineProperty(target, key, { value, enumerable: true, writable: true, configurable: true });
}

/** Runs f; expects it to succeed (valid) or to throw an OptionError naming one of `bad` (a field, or inside it). */
export function expectOutcome<T>(f: () => T, bad: string[], label: string): T | undefined {
  let result: T | undefined;
  let err: unknown;
  try {
    result = f();
  } catch (e) {
    err = e;
  }
  if (bad.length === 0) {
    if (err) throw new Error(`${label}: expected to be taken, threw ${String((err as Error)?.message ?? err).slice(0, 300)}`);
    return result;
  }
  if (!(err instanceof OptionError)) throw new Error(`${label}: expected an OptionError naming one of ${bad.join(', ').slice(0, 200)}, got ${err === undefined ? 'no error' : String(err).slice(0, 300)}`);
  const named = bad.some((b) => err.option === b || err.option.startsWith(`${b}[`) || err.option.startsWith(`${b}.`));
  expect(named, `${label}: error names ${err.option.slice(0, 100)}, expected one of ${bad.join(', ').slice(0, 200)}`).toBe(true);
  expect(err.message.length, `${label}: message length`).toBeLessThan(1200);
  expect(err.message).toContain('; allowed: ');
  return undefined;
}

/** toJSON as plain JSON text, and the material it loads back as. */
export const jsonText = (m: { toJSON(): unknown }) => JSON.stringify(m.toJSON());
export const loadJSON = (json: unknown) => new MaterialLoader().setTextures(TEXTURES_BY_UUID).parse(json as never);

/** A valid material's toJSON must load back as a material whose toJSON is the same text. */
export function expectRoundTrip(m: { toJSON(): unknown }, label: string): void {
  const text = jsonText(m);
  const back = loadJSON(JSON.parse(text));
  expect(jsonText(back), `${label}: toJSON round trip`).toBe(text);
}

/** What Object.prototype and Array.prototype hold now; compared after a run (no pollution). */
export function prototypeSnapshot(): string {
  const names = (o: object) => Reflect.ownKeys(o).map(String).sort().join(',');
  return `${names(Object.prototype)}|${names(Array.prototype)}|${String(({} as Record<string, unknown>).polluted)}`;
}
