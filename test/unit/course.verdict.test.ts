import { describe, expect, it } from 'vitest';
import type { Difference } from '../../src/course/compare';
import { judge } from '../../src/course/verdict';

// Right pictures written with a forbidden word: the rule's message, and the message of a
// known mistake that draws the same (the solution written with an if), both said.

const diff = (p99: number): Difference => ({ p99, max: p99, mean: p99 / 2, signedMean: 0, covered: 100, errors: new Int16Array(100).fill(p99) });
const RULE = 'No branches: choose with mix. (“if” in the fragment shader, line 3)';
const base = { labels: ['a', 'b'], target: [diff(0), diff(1)], flat: false };

describe('judge, with rules broken', () => {
  it('right pictures, a rule broken, a mistake drawing the same: the rule and the mistake are said, it fails', () => {
    const v = judge({ ...base, rules: [RULE], mistakes: [{ id: 'with-if', message: 'Right picture, but with an if.', diffs: [diff(0), diff(0)] }, { id: 'far', message: 'other', diffs: [diff(40), diff(30)] }] });
    expect(v.pass).toBe(false);
    expect(v.diagnosis).toEqual([RULE, 'Right picture, but with an if.']);
    expect(v.mistake).toBe('with-if');
    expect(v.summary).toMatch(/^The pictures match \(p99 1\/255\), but the code breaks the exercise's rules$/);
  });

  it('right pictures, a rule broken, no mistake drawing the same: the rule alone', () => {
    const v = judge({ ...base, rules: [RULE], mistakes: [{ id: 'far', message: 'other', diffs: [diff(40), diff(30)] }] });
    expect(v.diagnosis).toEqual([RULE]);
    expect(v.mistake).toBeUndefined();
  });

  it('a mistake whose message is the rule’s is said once', () => {
    const v = judge({ ...base, rules: [RULE], mistakes: [{ id: 'with-if', message: RULE, diffs: [diff(0), diff(0)] }] });
    expect(v.diagnosis).toEqual([RULE]);
  });

  it('right pictures and no rule broken: passes, no mistake named even if one draws the same', () => {
    const v = judge({ ...base, rules: [], mistakes: [{ id: 'with-if', message: 'x', diffs: [diff(0), diff(0)] }] });
    expect(v.pass).toBe(true);
    expect(v.diagnosis).toEqual([]);
  });
});
