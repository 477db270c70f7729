// The command line end to end: `npm run cli -- render <page> …` in a child process, with its
// own Vite server and headless Chromium, waiting on the page's rendered signal.
import { execFile } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { afterAll, describe, expect, it } from 'vitest';
import { REPO_ROOT } from '../../tools/browser/server';

const TSX = join(REPO_ROOT, 'node_modules', '.bin', 'tsx');
// Each render starts its own Vite server and Chromium, and Vite transforms the lab cold: minutes on a busy machine.
const CLI_TIMEOUT_MS = 280_000;
const TEST_TIMEOUT_MS = 300_000;
const dir = mkdtempSync(join(tmpdir(), 'shading-lab-cli-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

function cli(...args: string[]): Promise<{ code: number; stdout: string; stderr: string }> {
  return new Promise((resolve) => {
    execFile(TSX, ['tools/cli/main.ts', ...args], { cwd: REPO_ROOT, timeout: CLI_TIMEOUT_MS }, (error, stdout, stderr) => {
      const code = error ? (typeof error.code === 'number' ? error.code : 1) : 0;
      resolve({ code, stdout, stderr });
    });
  });
}

const hex = (h: string) => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16));

/** Fraction of pixels within `tol` (/255, every channel) of `rgb`. */
function fractionNear(png: PNG, rgb: number[], tol: number): number {
  let n = 0;
  for (let i = 0; i < png.data.length; i += 4) if (Math.abs(png.data[i] - rgb[0]) <= tol && Math.abs(png.data[i + 1] - rgb[1]) <= tol && Math.abs(png.data[i + 2] - rgb[2]) <= tol) n++;
  return n / (png.width * png.height);
}

/** Standard deviation of Rec. 709 luma over the picture, in /255: 0 for a uniform picture. */
function lumaStd(png: PNG): number {
  let s = 0;
  let s2 = 0;
  const n = png.width * png.height;
  for (let i = 0; i < png.data.length; i += 4) {
    const y = 0.2126 * png.data[i] + 0.7152 * png.data[i + 1] + 0.0722 * png.data[i + 2];
    s += y;
    s2 += y * y;
  }
  return Math.sqrt(Math.max(0, s2 / n - (s / n) ** 2));
}

describe('npm run cli -- render', () => {
  it('renders the Procedural page with a pattern and colours from the flags, at the size asked', async () => {
    const out = join(dir, 'checker.png');
    const [c1, c2] = ['#e01010', '#1010e0'];
    const r = await cli('render', 'procedural', '--m.pattern', 'checker', '--m.color1', c1, '--m.color2', c2, '--m.antialias', 'none', '--width', '480', '--height', '320', '--out', out);
    expect(r.stderr).toBe('');
    expect(r.code).toBe(0);
    expect(r.stdout).toContain(`wrote ${out}`);
    expect(existsSync(out)).toBe(true);
    const png = PNG.sync.read(readFileSync(out));
    expect([png.width, png.height]).toEqual([480, 320]);
    expect(lumaStd(png)).toBeGreaterThan(10);
    // Both checker colours are on screen (unlit, no anti-aliasing: the bytes are the colours), so the flags reached the page.
    expect(fractionNear(png, hex(c1), 12)).toBeGreaterThan(0.05);
    expect(fractionNear(png, hex(c2), 12)).toBeGreaterThan(0.05);
  }, TEST_TIMEOUT_MS);

  it('renders the Textures page from a demo with a flag over it', async () => {
    const out = join(dir, 'textures.png');
    const r = await cli('render', 'textures', '--demo', 'mip-colours', '--m.bias', '1', '--width', '400', '--height', '300', '--out', out);
    expect(r.stderr).toBe('');
    expect(r.code).toBe(0);
    expect(r.stdout).toContain('demo=mip-colours');
    expect(r.stdout).toContain('m.bias=1');
    const png = PNG.sync.read(readFileSync(out));
    expect([png.width, png.height]).toEqual([400, 300]);
    expect(lumaStd(png)).toBeGreaterThan(10);
    // No colour covers the whole view: not a blank or single-colour frame.
    const first = [png.data[0], png.data[1], png.data[2]];
    expect(fractionNear(png, first, 4)).toBeLessThan(0.9);
  }, TEST_TIMEOUT_MS);

  it('refuses an unknown flag and a bad value before rendering, naming them, with exit code 2', async () => {
    const out = join(dir, 'never.png');
    const r = await cli('render', 'procedural', '--m.nope', '3', '--m.pattern', 'hexagons', '--out', out);
    expect(r.code).toBe(2);
    expect(r.stderr).toContain('render procedural: unknown option --m.nope; `npm run cli -- options procedural` lists them');
    expect(r.stderr).toMatch(/PatternMaterial: option "pattern" got "hexagons"; allowed: one of 'stripes', .*'checker'/);
    expect(existsSync(out)).toBe(false);
  }, TEST_TIMEOUT_MS);
});
