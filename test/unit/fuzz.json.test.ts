// Seeded fuzzing of JSON round trips with tampered fields (issue 18, part 6). Each case writes a
// random valid material with toJSON, tampers one field (an option in the shadingLab block, a
// field of a fixed light, one of three's fields, the block itself; set, deleted, or a new key,
// '__proto__' included) and loads it with MaterialLoader. The load must give a material whose
// own toJSON round-trips, or an OptionError naming the tampered field. Never a TypeError from
// inside, and Object.prototype stays as it was.
import { describe, expect, it } from 'vitest';
import type { ParamSpec } from '../../src/params/schema';
import { drawForKind, drawForSpec, expectOutcome, expectRoundTrip, fuzzFileSetup, FUZZED_CLASSES, HOSTILE, loadJSON, Rng, setOwn, TEXTURES, UNKNOWN_KEYS, validObject, type Drawn, type FuzzedMaterial } from './fuzz.kit';

type Material = FuzzedMaterial;
const CLASSES = FUZZED_CLASSES;

const SEED = 0x15011;
const CASES = 150;
const JSON_KINDS = ['number', 'numberOrNull', 'boolean', 'string', 'stringOrNull', 'constant'];

fuzzFileSetup();

/**
 * A value for an option's JSON field, and whether loading must take it. The JSON forms are what
 * toJSON writes (colours as numbers, vectors as arrays, textures by uuid); a value that is
 * not JSON (a Color, a Texture) is not a JSON field's value and counts as bad.
 */
function drawJSONForSpec(rng: Rng, spec: ParamSpec): Drawn {
  if (spec.type === 'texture') {
    return rng.pick<Drawn>([
      { value: null, valid: true },
      { value: rng.pick(TEXTURES).uuid, valid: true },
      { value: 'no-such-uuid', valid: false },
      { value: 5, valid: false },
      { value: { isTexture: true }, valid: false },
      { value: '__proto__', valid: false },
    ]);
  }
  const drawn = drawForSpec(rng, spec);
  // A good value as a file carries it (a Color becomes its hex number, a Vector3 { x, y, z }); bad
  // ones stay as they are, non-JSON ones included: fromJSON is handed objects, not only parsed text.
  return drawn.valid ? { value: JSON.parse(JSON.stringify(drawn.value)), valid: true } : drawn;
}

type Tamper = { json: Record<string, any>; bad: string[]; what: string };

/** One tampering of a material's JSON, and the field a correct fromJSON must name (none: it must load). */
function tamper(rng: Rng, m: Material, json: Record<string, any>): Tamper {
  const block = json.shadingLab as Record<string, unknown>;
  const names = Object.keys(m.schema);
  const r = rng.next();
  if (r < 0.45) {
    const name = rng.pick(names);
    const drawn = drawJSONForSpec(rng, m.schema[name]);
    block[name] = drawn.value;
    return { json, bad: drawn.valid ? [] : [`shadingLab.${name}`], what: `shadingLab.${name} set` };
  }
  if (r < 0.55) {
    delete block[rng.pick(names)]; // a missing option keeps the material's own value
    return { json, bad: [], what: 'an option deleted' };
  }
  if (r < 0.65) {
    const key = rng.pick(UNKNOWN_KEYS);
    setOwn(block, key, rng.pick([1, 'x', null, { polluted: true }]));
    return { json, bad: [`shadingLab.${key}`], what: `unknown key ${key.slice(0, 20)}` };
  }
  if (r < 0.72) {
    const value = rng.pick([null, 'x', 5, [], true, ...HOSTILE.slice(0, 3)]);
    json.shadingLab = value;
    return { json, bad: ['shadingLab'], what: 'the block replaced' };
  }
  if (r < 0.75) {
    delete json.shadingLab;
    return { json, bad: [], what: 'the block deleted' };
  }
  const lights = block.fixedLights as Record<string, unknown>[] | undefined;
  if (r < 0.87 && lights && lights.length > 0) {
    const i = rng.int(0, lights.length - 1);
    const item = (m.schema.fixedLights as Extract<ParamSpec, { type: 'list' }>).item;
    if (rng.chance(0.2)) {
      lights[i] = rng.pick([1, null, 'x', [] as unknown]) as never;
      return { json, bad: [`shadingLab.fixedLights[${i}]`], what: 'a light replaced' };
    }
    const key = rng.pick(Object.keys(item));
    const drawn = drawJSONForSpec(rng, item[key]);
    lights[i][key] = drawn.value;
    return { json, bad: drawn.valid ? [] : [`shadingLab.fixedLights[${i}].${key}`], what: `fixedLights[${i}].${key} set` };
  }
  // one of three's fields of this material (PatternGroundTruthMaterial has none)
  const fields = Object.entries(m.threeParameters).filter(([, k]) => JSON_KINDS.includes(k.kind));
  if (fields.length === 0) return { json: { ...json, roughness: 'x' }, bad: [], what: 'a field of other materials' };
  const [field, kind] = rng.pick(fields);
  const drawn = drawForKind(rng, kind);
  json[field] = drawn.value;
  return { json, bad: drawn.valid ? [] : [field], what: `three's ${field} set` };
}

describe('JSON fuzz: tampered fields are named, or the material loads and round-trips', () => {
  for (const [type, cls] of CLASSES) {
    it(`${type} JSON fuzz (seed 0x15011, ${CASES} cases)`, () => {
      const rng = new Rng(SEED);
      const probe = new cls();
      let loaded = 0;
      for (let i = 0; i < CASES; i++) {
        const original = new cls(validObject(rng, probe.schema));
        const t = tamper(rng, probe, JSON.parse(JSON.stringify(original.toJSON())));
        const label = `${type} seed 0x15011 case ${i} (${t.what})`;
        const back = expectOutcome(() => loadJSON(t.json), t.bad, label);
        if (back) {
          loaded++;
          expect(back).toBeInstanceOf(cls);
          expectRoundTrip(back as Material, label);
        }
      }
      expect(loaded).toBeGreaterThan(CASES / 10);
      expect(loaded).toBeLessThan(CASES * 0.9);
    });
  }
});
