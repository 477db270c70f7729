import { describe, expect, it } from 'vitest';
import { BUILT_IN } from '../../src/course/sets';
import { SECTIONS } from '../../src/course/sets/sections';

// issue 17 §3: at least 30 exercises, in the lecture's order, practising the nine techniques
// the first course lacked, each by the exercise written for it (its statement names it).

const NINE: [technique: string, id: string, statement: RegExp][] = [
  ['the inverse transpose for normals', 'normal-matrix', /inverse transpose/i],
  ['a point light given in world space', 'point-light-world', /world/i],
  ['a texture as the lit colour', 'texture-lit', /texture/i],
  ["three's own lights", 'three-lights', /lights: true/],
  ['plastic against metal', 'plastic-metal', /metal/i],
  ['setting up mip-maps and filters', 'mip-level', /mip-maps.*LinearMipmapLinearFilter/],
  ['built-ins instead of branches', 'built-ins', /step|built-in/i],
  ['too much blur', 'too-much-blur', /blur/i],
  ['procedural minification', 'stripes-box', /./],
];

describe('the built-in course', () => {
  const ids = BUILT_IN.exercises.map((e) => e.id);
  it('has at least 30 exercises, every one in a section of the lecture, in the lecture’s order', () => {
    expect(ids.length).toBeGreaterThanOrEqual(30);
    const ranks = BUILT_IN.exercises.map((e) => SECTIONS.indexOf(e.section ?? ''));
    expect(ranks.every((r) => r >= 0)).toBe(true);
    expect([...ranks].sort((a, b) => a - b)).toEqual(ranks);
  });

  it.each(NINE)('practises %s (%s)', (_technique, id, statement) => {
    const ex = BUILT_IN.exercises.find((e) => e.id === id);
    expect(ex, id).toBeDefined();
    expect(ex!.statement).toMatch(statement);
    expect(ex!.mistakes.length).toBeGreaterThanOrEqual(3);
  });

  it('has the exercise for three’s lights drawn with three’s lights in every view', () => {
    const ex = BUILT_IN.exercises.find((e) => e.id === 'three-lights')!;
    expect(ex.lights).toBe(true);
    for (const v of ex.views) expect(v.sceneLights?.map((l) => l.type)).toContain('directional');
  });
});
