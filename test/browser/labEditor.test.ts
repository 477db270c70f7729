import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { andCompiled, control, editorText, maxDiff, openEditor, pixel, typeAndCompile, viewPixels, type Rgba } from './editorPage';

// The Shader editor end to end, as a user drives it. Waits are on the page's own events (its
// rendered signal, its compile counter, two animation frames for a repaint), never on times.

type Lab = Awaited<ReturnType<typeof openEditor>>;
let lab: Lab;
beforeAll(async () => {
  lab = await openEditor('#/editor?mode=free');
});
afterAll(async () => lab?.close());

const programs = async () => Number(/(\d+) programs/.exec((await lab.page.locator('.editor-programs').textContent()) ?? '')![1]);
const setMode = (mode: string) => andCompiled(lab.page, () => control(lab.page, 'mode').locator('select').selectOption(mode));

/**
 * The lecture's diffuse shader on the unit sphere seen from (0, 0, 4) (fov 40°), computed here
 * from its formula with analytic normals: (clamp(n·(0,0,1)) · 0.5 + (0.1, 0.1, 0.2)) · (1, 0.8, 0.4),
 * written without colour conversion. Only pixels whose normal faces the eye (n·e ≥ 0.2):
 * the silhouette is the mesh's polygon, not the sphere.
 */
function lectureSphere(width: number, height: number): { x: number; y: number; rgb: number[] }[] {
  const t = Math.tan((20 * Math.PI) / 180);
  const out: { x: number; y: number; rgb: number[] }[] = [];
  for (let y = 0; y < height; y += 2)
    for (let x = 0; x < width; x += 2) {
      const d = [(((x + 0.5) / width) * 2 - 1) * t * (width / height), (1 - ((y + 0.5) / height) * 2) * t, -1];
      const len = Math.hypot(...d);
      const [dx, dy, dz] = d.map((c) => c / len);
      // |(0,0,4) + s d| = 1, nearer root
      const b = 4 * dz;
      const disc = b * b - 15;
      if (disc < 0) continue;
      const s = -b - Math.sqrt(disc);
      const n = [s * dx, s * dy, 4 + s * dz];
      if (-(n[0] * dx + n[1] * dy + n[2] * dz) < 0.2) continue;
      const light = Math.min(Math.max(n[2], 0), 1);
      out.push({ x, y, rgb: [(light * 0.5 + 0.1) * 1, (light * 0.5 + 0.1) * 0.8, (light * 0.5 + 0.2) * 0.4].map((c) => c * 255) });
    }
  return out;
}

const sphereErrors = (img: Rgba) => {
  const errs = lectureSphere(img.width, img.height).map(({ x, y, rgb }) => Math.max(...pixel(img, x, y).map((v, c) => Math.abs(v - rgb[c]))));
  errs.sort((a, b) => a - b);
  return { count: errs.length, p999: errs[Math.floor(errs.length * 0.999)], max: errs[errs.length - 1] };
};

describe('the Shader editor: free mode', () => {
  it('renders the lecture’s template: the diffuse sphere its formula gives (max ≤ 2/255 over the lit interior)', async () => {
    expect(await editorText(lab.page)).toContain('float light = twoSided ? abs(dot(nhat, lightDir)) : clamp(dot(nhat, lightDir), 0.0, 1.0);');
    const e = sphereErrors(await viewPixels(lab.page));
    expect(e.count).toBeGreaterThan(5000);
    expect(e.p999).toBeLessThanOrEqual(1.5);
    expect(e.max).toBeLessThanOrEqual(2);
    expect(lab.errors).toEqual([]);
  });

  it('a syntax error is marked at its line in the user’s numbering, the last good shader keeps drawing; fixing it clears the mark', async () => {
    const good = await viewPixels(lab.page);
    const template = await editorText(lab.page);
    const lines = template.split('\n');
    const at = lines.findIndex((l) => l.includes('vec3 nhat = normalize(fNormal);')) + 1;
    const broken = [...lines.slice(0, at), '    undefinedThing;', ...lines.slice(at)].join('\n');
    expect(await typeAndCompile(lab.page, broken)).toBe('error');
    const userLine = at + 1; // 1-based line of the inserted text
    expect(await lab.page.locator('.editor-log').textContent()).toMatch(new RegExp(`line ${userLine}: .*undefinedThing`));
    // The inline message sits under that line, whose text is the broken one.
    const marked = lab.page.locator('.cm-line', { has: lab.page.locator('.cm-lintRange-error') });
    await expect.poll(() => marked.count()).toBe(1);
    expect(await marked.textContent()).toBe('    undefinedThing;');
    expect(await lab.page.locator('.lab-code-inline-error').textContent()).toMatch(/undefinedThing/);
    expect(await lab.page.locator('.lab-status').textContent()).toMatch(/did not compile/);
    expect(maxDiff(good, await viewPixels(lab.page))).toBe(0); // the same program: the same pixels

    expect(await typeAndCompile(lab.page, template)).toBe('ok');
    expect(await lab.page.locator('.cm-lintRange-error').count()).toBe(0);
    expect(await lab.page.locator('.lab-code-inline-error').count()).toBe(0);
    expect(sphereErrors(await viewPixels(lab.page)).max).toBeLessThanOrEqual(2);
  });

  it('uniforms become controls; changing one changes the picture with no new program', async () => {
    const source = [
      'uniform float k;   // 0..2 = 1',
      'uniform vec3 tint; // color = #ffffff',
      'uniform bool flip; // = false',
      'uniform int steps; // 1..8 = 4',
      'void main() {',
      '  vec3 c = tint * k * float(steps) / 8.0;',
      '  gl_FragColor = vec4(flip ? vec3(1.0) - c : c, 1.0);',
      '}',
    ].join('\n');
    expect(await typeAndCompile(lab.page, source)).toBe('ok');
    for (const name of ['k', 'tint', 'flip', 'steps']) expect(await control(lab.page, name).count()).toBe(1);
    const centre = async () => {
      const img = await viewPixels(lab.page);
      return pixel(img, img.width / 2, img.height / 2);
    };
    const near = (got: number[], want: number[]) => got.forEach((v, i) => expect(Math.abs(v - want[i]), `channel ${i}: ${v} vs ${want[i]}`).toBeLessThanOrEqual(1));
    near(await centre(), [127.5, 127.5, 127.5]);
    const count = await programs();

    const k = control(lab.page, 'k').locator('input[type=text]');
    await k.fill('1.5');
    await k.press('Enter');
    near(await centre(), [191.25, 191.25, 191.25]);
    const tint = control(lab.page, 'tint').locator('input[type=text]');
    await tint.fill('#ff0000');
    await tint.press('Enter');
    near(await centre(), [191.25, 0, 0]);
    await control(lab.page, 'flip').locator('input[type=checkbox]').click();
    near(await centre(), [63.75, 255, 255]);
    const steps = control(lab.page, 'steps').locator('input[type=text]');
    await steps.fill('8');
    await steps.press('Enter');
    near(await centre(), [0, 255, 255]);
    expect(await programs()).toBe(count);
  });

  it('a compiled edit is kept in the URL and a link opens with it; a link made for another shader is refused in words', async () => {
    const hash = new URL(lab.page.url()).hash;
    expect(hash).toMatch(/[?&]fs=/);
    const again = await openEditor(hash);
    try {
      expect(await editorText(again.page)).toContain('uniform int steps; // 1..8 = 4');
      expect(await again.page.evaluate(() => (document.querySelector('.editor-layout') as HTMLElement).dataset.compile)).toBe('ok');
    } finally {
      await again.close();
    }
    const stale = hash.replace(/fs=[0-9a-f]{8}/, 'fs=00000000');
    expect(stale).not.toBe(hash);
    const other = await openEditor(stale);
    try {
      expect(await other.page.locator('.lab-status').textContent()).toMatch(/not applied — it was made to another version of this shader/);
      expect(await editorText(other.page)).toContain('float light = twoSided ? abs(dot(nhat, lightDir))');
      expect(new URL(other.page.url()).hash).not.toMatch(/fs=[^&]/); // no edit kept
    } finally {
      await other.close();
    }
  });

  it('Copy as module: the exported ES module, imported in the browser, draws the editor’s pixels (max ≤ 1/255)', async () => {
    const page = lab.page;
    await andCompiled(page, () => page.locator('.editor-reset').click());
    await andCompiled(page, () => control(page, 'lights').locator('input[type=checkbox]').click());
    await control(page, 'shape').locator('select').selectOption('torusKnot');
    expect(await editorText(page)).toContain('#include <lights_pars_begin>');
    const base = control(page, 'baseColor').locator('input[type=text]');
    await base.fill('#40c0ff');
    await base.press('Enter');
    await page.locator('.editor-copy').click();
    const source = await page.locator('.editor-export-text').inputValue();
    expect(source).toMatch(/^import \* as THREE from 'three';$/m);
    expect(source).toContain('lights: true');
    expect(source).toContain('baseColor: { value: new THREE.Color(0.25098039215686274, 0.7529411764705882, 1) }');

    const editor = await viewPixels(page);
    const exported = await page.evaluate(async (text) => {
      const threeUrl = new URL('/node_modules/three/build/three.module.js', location.origin).href;
      const rewritten = text.replace("from 'three';", `from '${threeUrl}';`);
      const url = URL.createObjectURL(new Blob([rewritten], { type: 'text/javascript' }));
      // import() spelt out of vitest's sight (it would rewrite a literal one for Node).
      const load = new Function('u', 'return import(u)') as (u: string) => Promise<Record<string, any>>;
      const mod = await load(url);
      const THREE = await load(threeUrl);
      const shown = document.querySelector('.editor-canvas canvas') as HTMLCanvasElement;
      const canvas = Object.assign(document.createElement('canvas'), { width: shown.width, height: shown.height });
      const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
      renderer.setSize(shown.width, shown.height, false);
      const { scene, camera } = mod.createExample(shown.width / shown.height);
      renderer.render(scene, camera);
      const ctx = Object.assign(document.createElement('canvas'), { width: canvas.width, height: canvas.height }).getContext('2d')!;
      ctx.drawImage(canvas, 0, 0);
      const d = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
      renderer.dispose();
      return { width: canvas.width, height: canvas.height, data: Array.from(d) };
    }, source);
    const other = { width: exported.width, height: exported.height, data: Uint8Array.from(exported.data) };
    // the knot is drawn (not a blank both ways): a good part of the view is lit
    let lit = 0;
    for (let i = 0; i < other.data.length; i += 4) if (other.data[i + 2] > 60) lit++;
    expect(lit / (other.width * other.height)).toBeGreaterThan(0.05);
    expect(maxDiff(editor, other)).toBeLessThanOrEqual(1);
  });

  it('Download PNG saves the view: the file decodes to the canvas’s pixels (max 0/255)', async () => {
    const { PNG } = await import('pngjs');
    const download = lab.page.waitForEvent('download');
    await lab.page.locator('.editor-png').click();
    const file = await download;
    expect(file.suggestedFilename()).toBe('shader-view.png');
    const chunks: Buffer[] = [];
    for await (const c of (await file.createReadStream())!) chunks.push(c as Buffer);
    const png = PNG.sync.read(Buffer.concat(chunks));
    expect(maxDiff({ width: png.width, height: png.height, data: png.data }, await viewPixels(lab.page))).toBe(0);
  });
});

// The library's shaders are long: SwiftShader takes tens of seconds per compile on a loaded CPU.
describe('the Shader editor: library mode, through onBeforeCompile', { timeout: 400_000 }, () => {
  it('shows the material’s GLSL with the library’s chunks written out, functions listed', async () => {
    expect(await setMode('library')).toBe('ok');
    const text = await editorText(lab.page);
    expect(text).toContain('float slBlinnSpecular(');
    expect(text).not.toMatch(/^[ \t]*#include <sl_/m);
    expect(text.split('float slLambert(').length).toBe(2);
    expect(text).toContain('#include <common>');
    const options = await lab.page.locator('.editor-jump option').allTextContents();
    expect(options).toEqual(expect.arrayContaining(['slLambert', 'slBlinnSpecular']));
  });

  it('an edit compiles and only removes light: no highlight without slBlinnSpecular (no pixel brighter by > 1/255, the highlight ≥ 60/255 darker)', async () => {
    const before = await viewPixels(lab.page);
    const text = await editorText(lab.page);
    const from = 'return lit * pow(max(dot(n, h), 1e-8), p);';
    expect(text).toContain(from);
    expect(await typeAndCompile(lab.page, text.replace(from, 'return 0.0;'))).toBe('ok');
    const after = await viewPixels(lab.page);
    let brighter = 0;
    let darkest = 0;
    for (let i = 0; i < after.data.length; i += 4)
      for (let c = 0; c < 3; c++) {
        brighter = Math.max(brighter, after.data[i + c] - before.data[i + c]);
        darkest = Math.max(darkest, before.data[i + c] - after.data[i + c]);
      }
    expect(brighter).toBeLessThanOrEqual(1);
    expect(darkest).toBeGreaterThanOrEqual(60);
  });

  it('the library’s own uniforms get no controls; a uniform the user adds gets one, without touching the material’s', async () => {
    const text = await editorText(lab.page);
    const edited = text.replace('void main() {', 'uniform float boost; // 0..4 = 2\nvoid main() {');
    expect(edited).not.toBe(text);
    expect(await typeAndCompile(lab.page, edited)).toBe('ok');
    expect(await control(lab.page, 'boost').count()).toBe(1);
    expect(await control(lab.page, 'shininess').count()).toBe(0);
  });
});
