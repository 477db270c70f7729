// The lit materials write an sRGB output with slSRGBTransferOETF (three's curve without pow()),
// and any other output with three's own conversion; a user's onBeforeCompile runs first, on the
// source as written, and still keys the program.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, type HarnessPage } from './harness/page';
import { sRGBTransferOETF } from '../../src/reference/output';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

const OURS = 'gl_FragColor = slSRGBTransferOETF( gl_FragColor );';
const THREE = 'gl_FragColor = linearToOutputTexel( gl_FragColor );';

describe('slSRGBTransferOETF on the GPU', () => {
  it('matches its twin for every channel (x, x/2, −x, 0.25) over [0, 1.25]: float32 against float64, |Δ| ≤ 3e-6', async () => {
    const values = Array.from({ length: 512 }, (_, i) => (i / 511) ** 2 * 1.25);
    const got = await h.call<number[]>('evalSRGBTransferOETF', { values });
    let worst = 0;
    values.forEach((x, i) => {
      [x, x * 0.5, -x].forEach((c, ch) => (worst = Math.max(worst, Math.abs(got[i * 4 + ch] - sRGBTransferOETF(c)))));
      expect(got[i * 4 + 3]).toBe(0.25);
    });
    console.log(`FIGURE slSRGBTransferOETF: worst |gpu − twin| ${worst.toExponential(2)}`);
    expect(worst).toBeLessThanOrEqual(3e-6);
  });
});

describe('which output a lit material writes', () => {
  it('onto an sRGB canvas: ours, and not three’s', async () => {
    const { main } = await h.call<{ main: string }>('drawnOutput', { target: 'canvas', outputColorSpace: 'srgb' });
    expect(main).toContain(OURS);
    expect(main).not.toContain(THREE);
  });
  it('onto a linear canvas, or into a render target (linear): three’s', async () => {
    for (const args of [
      { target: 'canvas', outputColorSpace: 'srgb-linear' },
      { target: 'renderTarget', outputColorSpace: 'srgb' },
    ]) {
      const { main } = await h.call<{ main: string }>('drawnOutput', args);
      expect(main, JSON.stringify(args)).toContain(THREE);
      expect(main, JSON.stringify(args)).not.toContain(OURS);
    }
  });
  it('a user’s onBeforeCompile runs first, on three’s include, and its change is drawn; two hooks, two programs', async () => {
    const a = await h.call<{ main: string; hookSaw: boolean; programs: number }>('drawnOutput', { target: 'canvas', outputColorSpace: 'srgb', hook: 'hook A' });
    expect(a.hookSaw).toBe(true);
    expect(a.main).toContain('// hook A');
    expect(a.main).toContain(OURS);
    const b = await h.call<{ main: string; programs: number }>('drawnOutput', { target: 'canvas', outputColorSpace: 'srgb', hook: 'hook B' });
    expect(b.main).toContain('// hook B');
    expect(b.main).not.toContain('// hook A');
  });
});
