import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, type HarnessPage } from './harness/page';
import type { SolutionDiff } from './page/scenes/guard';

// The loop guard must not change what a correct shader draws: every built-in exercise
// solution is drawn by the exercises' grader as written and guarded, and shaders with every
// loop form that end within the budget are drawn both ways too. 0/255, every pixel.

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

describe('the loop guard changes no picture of a correct shader', () => {
  it('every built-in exercise solution, every view: guarded and as written differ by max 0/255', async () => {
    const diffs = await h.call<SolutionDiff[]>('guardSolutionDiffs');
    expect(diffs.length).toBeGreaterThanOrEqual(15);
    for (const d of diffs) {
      expect(d.drawn, `${d.id} draws something`).toBeGreaterThan(1000);
      expect({ id: d.id, max: d.max }).toEqual({ id: d.id, max: 0 });
    }
  });

  it('every built-in exercise solution grades as passing with the guard on (as the page grades it)', async () => {
    const grades = await h.call<{ id: string; kind: string; pass: boolean; said: string }[]>('guardSolutionGrades');
    expect(grades.length).toBeGreaterThanOrEqual(30);
    for (const g of grades) expect(g, g.said).toMatchObject({ id: g.id, kind: 'verdict', pass: true });
  });

  // Loops that end well within the budget: for with a uniform bound, nested, do, while with
  // break, continue, a loop without braces, discard.
  const LOOPS = `varying vec2 vUv;
uniform int count;
void main() {
  float a = 0.0;
  for (int i = 0; i < count; i++) {
    if (i % 3 == 1) continue;
    for (int j = 0; j < 4; j++) a += sin(float(i * j) + vUv.x * 7.0) * 0.01;
  }
  int k = 0;
  do { a += 0.002 * float(k); k++; } while (k < 10);
  while (true) { a *= 0.97; if (a < 0.5) break; }
  for (int m = 0; m < 3; m++) a += vUv.y * 0.05;
  if (vUv.x > 0.95) discard;
  gl_FragColor = vec4(a, fract(a * 10.0), vUv.y, 1.0);
}`;

  it('a shader with every loop form, ending within the budget (count = 40): max 0/255', async () => {
    const r = await h.call<{ max: number; lit: number; loops: number }>('guardPictureDiff', { fragment: LOOPS, size: 64, uniforms: { count: 40 } });
    expect(r.loops).toBe(5);
    expect(r.lit).toBeGreaterThan(3000);
    expect(r.max).toBe(0);
  });
});
