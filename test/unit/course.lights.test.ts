import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { BUILT_IN } from '../../src/course/sets';
import { validateSet } from '../../src/course/validate';

// three's own lights in the set format: the exercise's `lights: true` and each view's
// `sceneLights`, read as declared (src/course/format.ts SceneLight), refused in words naming
// the field, the value and what is allowed.

const exercise = JSON.parse(readFileSync('src/course/sets/extra/16-three-lights.json', 'utf8'));
const setOf = (ex: unknown) => ({ format: 'shading-lab-exercises/1', title: 'Lights', exercises: [ex] });
const clone = () => JSON.parse(JSON.stringify(exercise));
const refusal = (ex: unknown) => {
  const r = validateSet(setOf(ex));
  if (r.ok) throw new Error('accepted');
  return r.errors.join('\n');
};

describe('sceneLights', () => {
  it('the three-lights exercise is read with its lights, and is in the built-in course after the normal-matrix exercise', () => {
    const r = validateSet(setOf(exercise));
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    const ex = r.value.exercises[0];
    expect(ex.lights).toBe(true);
    expect(ex.views[1].sceneLights).toEqual([
      { type: 'ambient', color: [0.12, 0.1, 0.06] },
      { type: 'directional', color: [0.6, 0.6, 0.6], position: [3, 1, 1] },
      { type: 'directional', color: [0.25, 0.35, 0.6], position: [-2, -1, 2] },
      { type: 'point', color: [0.45, 0.45, 0.3], position: [0.5, 1.8, 1.5], decay: 0 },
    ]);
    const ids = BUILT_IN.exercises.map((e) => e.id);
    expect(ids.indexOf('three-lights')).toBe(ids.indexOf('normal-matrix') + 1);
  });

  it('intensity, distance and decay are read where three has them', () => {
    const ex = clone();
    ex.views[0].sceneLights = [
      { type: 'ambient', color: [0.1, 0.1, 0.1], intensity: 2 },
      { type: 'point', color: [1, 1, 1], position: [1, 1, 1], intensity: 0.5, distance: 4, decay: 1 },
    ];
    const r = validateSet(setOf(ex));
    expect(r.ok && r.value.exercises[0].views[0].sceneLights).toEqual(ex.views[0].sceneLights);
  });

  it('refuses scene lights without "lights": true on the exercise', () => {
    const ex = clone();
    delete ex.lights;
    expect(refusal(ex)).toBe('exercises[0].views[0].sceneLights: three\'s lights reach the shaders only with "lights": true on the exercise');
  });

  it('refuses a light of an unknown type, a field its type does not have, a missing colour, a bad number', () => {
    const withLight = (light: unknown) => {
      const ex = clone();
      ex.views[1].sceneLights = [light];
      return refusal(ex);
    };
    expect(withLight({ type: 'spot', color: [1, 1, 1], position: [1, 1, 1] })).toMatch(/^exercises\[0\]\.views\[1\]\.sceneLights\[0\]\.type: got "spot"; expected one of .*ambient.*directional.*point/);
    expect(withLight({ type: 'ambient', color: [1, 1, 1], position: [1, 1, 1] })).toMatch(/^exercises\[0\]\.views\[1\]\.sceneLights\[0\]: unknown field "position"; allowed: type, color, intensity$/);
    expect(withLight({ type: 'directional', position: [1, 1, 1] })).toBe('exercises[0].views[1].sceneLights[0].color: missing; this field is required');
    expect(withLight({ type: 'point', color: [1, 1, 1], position: [1, 1, 1], decay: -1 })).toMatch(/^exercises\[0\]\.views\[1\]\.sceneLights\[0\]\.decay: got -1; expected a number ≥ 0/);
    expect(withLight({ type: 'directional', color: [1, 1, 1], position: [0, 0, 0] })).toMatch(/^exercises\[0\]\.views\[1\]\.sceneLights\[0\]\.position: got \[0, 0, 0\]; a directional light shines from its position towards the origin/);
  });

  it('the JSON Schema declares the same light types and fields as the validator', async () => {
    const { LIGHT_TYPES } = await import('../../src/course/format');
    const schema = JSON.parse(readFileSync('src/course/exercises.schema.json', 'utf8'));
    const kinds = schema.$defs.sceneLight.oneOf.map((o: { properties: { type: { const: string } } }) => o.properties.type.const);
    expect(kinds).toEqual([...LIGHT_TYPES]);
    expect(schema.$defs.view.properties.sceneLights.items.$ref).toBe('#/$defs/sceneLight');
    expect(schema.$defs.exercise.properties.lights.type).toBe('boolean');
    const fields = Object.fromEntries(schema.$defs.sceneLight.oneOf.map((o: { properties: object; required: string[] }) => [(o.properties as { type: { const: string } }).type.const, Object.keys(o.properties)]));
    expect(fields).toEqual({ ambient: ['type', 'color', 'intensity'], directional: ['type', 'color', 'intensity', 'position'], point: ['type', 'color', 'intensity', 'position', 'distance', 'decay'] });
  });
});
