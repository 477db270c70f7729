import { describe, expect, it } from 'vitest';
import { blend, heatPosition, LEGEND_TICKS } from '../../src/lab/pages/exercises/heatmap';

// The third picture's modes, on hand-made 4×1 pictures: every expected byte counted here.
const target = new Uint8ClampedArray([10, 10, 10, 255, 20, 20, 20, 255, 30, 30, 30, 255, 40, 40, 40, 255]);
const yours = new Uint8ClampedArray([110, 110, 110, 255, 120, 120, 120, 255, 130, 130, 130, 255, 140, 140, 140, 255]);

describe('compare modes', () => {
  it('slide: the target left of the split, yours right of it, a white line at the split', () => {
    const out = blend(target, yours, 4, 'slide', 0.5);
    expect([...out.slice(0, 4)]).toEqual([10, 10, 10, 255]);
    expect([...out.slice(4, 8)]).toEqual([20, 20, 20, 255]);
    expect([...out.slice(8, 12)]).toEqual([255, 255, 255, 255]);
    expect([...out.slice(12, 16)]).toEqual([140, 140, 140, 255]);
  });
  it('onion skin: yours over the target at the opacity given', () => {
    expect([...blend(target, yours, 4, 'onion', 0.25).slice(0, 4)]).toEqual([35, 35, 35, 255]);
    expect([...blend(target, yours, 4, 'onion', 1)]).toEqual([...yours]);
  });
  it('the legend’s ticks sit on the log scale: 1/255 at the left, 255/255 at the right, 16 near the middle', () => {
    expect(heatPosition(LEGEND_TICKS[0])).toBe(0);
    expect(heatPosition(255)).toBe(1);
    expect(heatPosition(16)).toBeCloseTo(Math.log(16) / Math.log(255), 12);
    expect(heatPosition(100) - heatPosition(1)).toBeGreaterThan(0.8);
  });
});
