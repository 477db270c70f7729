// Seeded fuzzing of every material's options and setters (issue 18, part 6). Each case is an
// options object of a few entries (our options, three's parameters, the alias `color`, unknown
// and prototype names), each value valid or bad by the test's own reading of the schema: the
// material must be made, and its toJSON must round-trip, or an OptionError must name a bad
// entry. Never a TypeError or RangeError from inside, and Object.prototype stays as it was.
// A failing case prints its class, seed and index: rerun with the same seed to replay it.
import { describe, expect, it } from 'vitest';
import { drawForKind, drawForSpec, expectOutcome, expectRoundTrip, fuzzFileSetup, FUZZED_CLASSES, jsonText, Rng, setOwn, UNKNOWN_KEYS, type Drawn, type FuzzedMaterial } from './fuzz.kit';

type Material = FuzzedMaterial;
const CLASSES = FUZZED_CLASSES;

// three's parameters whose values the kit knows how to judge (plain values, colours, textures)
const FUZZED_KINDS = ['number', 'numberOrNull', 'boolean', 'string', 'stringOrNull', 'color', 'texture', 'constant'];

const SEED = 0x5eed;
const OPTION_CASES = 200;
const SETTER_CASES = 200;
const SETTER_SEED = 0x5e77e7;

fuzzFileSetup();

/** One options object, and the keys a correct validation must refuse (empty: it must be taken). */
function drawOptions(rng: Rng, m: Material): { options: Record<string, unknown>; bad: string[] } {
  const own = Object.keys(m.schema);
  const three = Object.entries(m.threeParameters).filter(([, k]) => FUZZED_KINDS.includes(k.kind));
  const options: Record<string, unknown> = {};
  const bad: string[] = [];
  for (let n = rng.int(1, 4); n > 0; n--) {
    const r = rng.next();
    let key: string;
    let drawn: Drawn;
    if (r < 0.65) drawn = drawForSpec(rng, m.schema[(key = rng.pick(own))]);
    else if (r < 0.8 && three.length) {
      const [k, kind] = rng.pick(three);
      drawn = drawForKind(rng, kind);
      key = k;
    } else if (r < 0.88 && 'diffuse' in m.schema) drawn = drawForSpec(rng, m.schema[(key = 'color') && 'diffuse']);
    else drawn = { value: rng.chance(0.5) ? 1 : { a: 1 }, valid: false }, (key = rng.pick(UNKNOWN_KEYS));
    if (Object.prototype.hasOwnProperty.call(options, key)) continue;
    if (rng.chance(0.05)) drawn = { value: undefined, valid: true }; // undefined is no option, as in three
    setOwn(options, key, drawn.value);
    if (!drawn.valid) bad.push(key);
  }
  const has = (k: string) => Object.prototype.hasOwnProperty.call(options, k) && options[k] !== undefined;
  if (has('color') && has('diffuse')) bad.push('color'); // the same colour twice
  return { options, bad };
}

describe('options fuzz: every class takes good options and names bad ones', () => {
  for (const [type, cls] of CLASSES) {
    it(`${type} options fuzz (seed 0x5eed, ${OPTION_CASES} cases)`, () => {
      const rng = new Rng(SEED);
      const probe = new cls();
      let taken = 0;
      for (let i = 0; i < OPTION_CASES; i++) {
        const { options, bad } = drawOptions(rng, probe);
        const label = `${type} seed 0x5eed case ${i}`;
        const m = expectOutcome(() => new cls(options), bad, `${label} constructor`);
        if (m) {
          taken++;
          expectRoundTrip(m, label);
        }
        // setOptions on a material in use: the same verdict, and a refused call changes nothing
        const target = new cls();
        const text = jsonText(target);
        if (!expectOutcome(() => target.setOptions(options), bad, `${label} setOptions`)) expect(jsonText(target), `${label} unchanged`).toBe(text);
      }
      // both outcomes are exercised, not only one
      expect(taken).toBeGreaterThan(OPTION_CASES / 10);
      expect(taken).toBeLessThan(OPTION_CASES * 0.9);
    });
  }
});

describe('setter fuzz: property assignment and setParam validate like the constructor', () => {
  for (const [type, cls] of CLASSES) {
    it(`${type} setter fuzz (seed 0x5e77e7, ${SETTER_CASES} cases)`, () => {
      const rng = new Rng(SETTER_SEED);
      const m = new cls();
      const names = Object.keys(m.schema);
      for (let i = 0; i < SETTER_CASES; i++) {
        const label = `${type} seed 0x5e77e7 setter case ${i}`;
        const text = jsonText(m);
        if (rng.chance(0.15)) {
          // an unknown name through setParam (a property of that name is not ours to check)
          const name = rng.pick(UNKNOWN_KEYS);
          expectOutcome(() => m.setParam(name, 1), [name], label);
          expect(jsonText(m), `${label} unchanged`).toBe(text);
          continue;
        }
        const name = rng.pick(names);
        const { value, valid } = drawForSpec(rng, m.schema[name]);
        const assign = rng.chance(0.5) ? () => ((m as unknown as Record<string, unknown>)[name] = value) : () => m.setParam(name, value);
        if (value === undefined && !valid) continue;
        expectOutcome(assign, valid ? [] : [name], label);
        if (!valid) expect(jsonText(m), `${label} unchanged`).toBe(text);
        else expectRoundTrip(m, label);
      }
    });
  }
});
