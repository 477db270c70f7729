import { describe, expect, it } from 'vitest';
import { compare, distinctColours, percentile, type Picture } from '../../src/course/compare';
import { heatColour } from '../../src/lab/pages/exercises/heatmap';
import { judge, PASS_P99 } from '../../src/course/verdict';

// Pictures made by hand, so every expected number is counted here, not computed by the code under test.

/** A 10×10 picture: every pixel `rgb`, alpha 255, except those `paint` changes. */
function picture(rgb: [number, number, number], paint: (i: number) => [number, number, number, number] | null = () => null): Picture {
  const data = new Uint8Array(400);
  for (let i = 0; i < 100; i++) data.set(paint(i) ?? [...rgb, 255], 4 * i);
  return { width: 10, height: 10, data };
}

describe('compare', () => {
  it('measures the largest channel difference per pixel over the pixels either covers', () => {
    const a = picture([100, 100, 100], (i) => (i < 20 ? [0, 0, 0, 0] : i === 99 ? [140, 100, 100, 255] : null));
    const b = picture([100, 100, 100], (i) => (i < 10 ? [0, 0, 0, 0] : i >= 90 && i < 99 ? [100, 103, 101, 255] : null));
    const d = compare(a, b);
    // pixels 0–9 covered by neither; 10–19 by b only (alpha 255 off); 90–98 off by 3; 99 off by 40
    expect(d.covered).toBe(90);
    expect(d.errors[5]).toBe(-1);
    expect(d.errors[15]).toBe(255);
    expect(d.errors[95]).toBe(3);
    expect(d.errors[99]).toBe(40);
    expect(d.max).toBe(255);
    // sorted: 70 zeros, 9 threes, 40, then ten 255s: the 99th percentile of 90 is the 90th value
    expect(d.p99).toBe(255);
    expect(d.mean).toBeCloseTo((9 * 3 + 40 + 10 * 255) / 90, 10);
  });

  it('percentile is the nearest rank', () => {
    expect(percentile([5, 1, 4, 2, 3], 0.99)).toBe(5);
    expect(percentile([5, 1, 4, 2, 3], 0.5)).toBe(3);
    expect(percentile(Array.from({ length: 200 }, (_, i) => i), 0.99)).toBe(197);
    expect(percentile([], 0.99)).toBe(0);
  });

  it('refuses pictures of different sizes', () => {
    expect(() => compare(picture([0, 0, 0]), { width: 5, height: 20, data: new Uint8Array(400) })).toThrow(/different sizes/);
  });

  it('counts distinct colours of the covered pixels', () => {
    expect(distinctColours(picture([10, 20, 30]))).toBe(1);
    expect(distinctColours(picture([10, 20, 30], (i) => (i % 2 ? [1, 2, 3, 255] : i === 4 ? [9, 9, 9, 0] : null)))).toBe(2);
  });
});

describe('judge', () => {
  const same = compare(picture([50, 60, 70]), picture([50, 60, 70]));
  const off = compare(picture([50, 60, 70]), picture([40, 60, 70]));
  // yours 20/255 darker in red: −20/3 per channel on average
  const darker = compare(picture([40, 60, 70]), picture([60, 60, 70]));
  const labels = ['view A', 'view B'];

  it('passes at p99 ≤ 2/255 in every view and reports the worst pixel', () => {
    const two = compare(picture([50, 60, 70], (i) => (i === 0 ? [50, 60, 99, 255] : [52, 60, 70, 255])), picture([50, 60, 70]));
    const v = judge({ labels, target: [same, two], mistakes: [], flat: false });
    expect(v.pass).toBe(true);
    expect(v.summary).toBe(`p99 2/255 ≤ ${PASS_P99}/255 in all 2 views · worst pixel 29/255`);
    expect(v.views.map((x) => x.pass)).toEqual([true, true]);
  });

  it('fails when one view fails, and says which', () => {
    const v = judge({ labels, target: [same, darker], mistakes: [], flat: false });
    expect(v.pass).toBe(false);
    expect(v.views.map((x) => x.pass)).toEqual([true, false]);
    expect(v.diagnosis.join(' ')).toMatch(/matches in “view A” but not in “view B”/);
    // the mean over both views: (0 − 20/3) / 2
    expect(v.diagnosis.join(' ')).toMatch(/darker than the target by 3\.3\/255/);
    // half the pixels of both views together are off
    expect(v.diagnosis.join(' ')).toMatch(/50% of the object’s pixels are off by more than 2\/255/);
  });

  it('names a known mistake whose rendering yours matches in every view', () => {
    const v = judge({
      labels,
      target: [off, off],
      mistakes: [
        { id: 'near', message: 'close but not it', diffs: [same, off] },
        { id: 'it', message: 'this one', diffs: [same, same] },
      ],
      flat: true,
    });
    expect(v.mistake).toBe('it');
    expect(v.diagnosis).toEqual(['this one']);
  });

  it('says when the picture is one flat colour', () => {
    expect(judge({ labels, target: [off, off], mistakes: [], flat: true }).diagnosis[0]).toMatch(/one flat colour/);
  });
});

describe('the heat map', () => {
  it('tells exact pixels, 1/255 and 100/255 apart, and brightens with the error up to 255/255 (no saturation at 64/255)', () => {
    const luma = (c: readonly number[]) => c[0] + c[1] + c[2];
    const far = (a: readonly number[], b: readonly number[]) => Math.max(...a.map((x, i) => Math.abs(x - b[i])));
    expect(heatColour(-1)).not.toEqual(heatColour(0));
    expect(far(heatColour(0), heatColour(1))).toBeGreaterThanOrEqual(20);
    expect(far(heatColour(1), heatColour(100))).toBeGreaterThanOrEqual(150);
    const ramp = [1, 3, 8, 16, 32, 64, 128, 255].map((e) => luma(heatColour(e)));
    for (let i = 1; i < ramp.length; i++) expect(ramp[i]).toBeGreaterThan(ramp[i - 1]);
    expect(far(heatColour(64), heatColour(255))).toBeGreaterThanOrEqual(40);
  });
});

describe('judge, with the set’s rules and warnings', () => {
  const same = compare(picture([50, 60, 70]), picture([50, 60, 70]));
  it('fails a picture that matches when the code breaks a rule, and says the rule', () => {
    const v = judge({ labels: ['a', 'b'], target: [same, same], mistakes: [], flat: false, rules: ['no if here'], warnings: ['uniform x'] });
    expect(v.pass).toBe(false);
    expect(v.diagnosis).toEqual(['no if here']);
    expect(v.warnings).toEqual(['uniform x']);
  });
  it('two stripes’ colours are not called one flat colour by the grader (flat means exactly one colour)', () => {
    // grading.ts: flat when distinctColours(p, 2) <= 1
    expect(distinctColours(picture([1, 2, 3], (i) => (i % 2 ? [9, 9, 9, 255] : null)), 2)).toBe(2);
  });
});
