import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openLab } from './harness/page';
import { canvasPixels, meanDiff } from './harness/labPage';

type Lab = Awaited<ReturnType<typeof openLab>>;
let lab: Lab;
beforeAll(async () => {
  lab = await openLab('#/editor');
});
afterAll(async () => lab?.close());

const shot = () => canvasPixels(lab.page, 500, '.editor-view canvas');
const edit = async (from: string, to: string) => {
  const code = lab.page.locator('.editor-code textarea');
  const text = await code.inputValue();
  expect(text).toContain(from);
  await code.fill(text.replace(from, to));
  await code.press('Control+Enter');
};

describe('the Shader editor page', () => {
  it('shows the material’s GLSL with its functions listed', async () => {
    const text = await lab.page.locator('.editor-code textarea').inputValue();
    expect(text).toContain('float slBlinnSpecular(');
    // the library's chunks are written out, once each; three's own includes stay
    expect(text).not.toMatch(/^[ \t]*#include <sl_/m);
    expect(text.split('float slLambert(').length).toBe(2);
    expect(text).toContain('#include <common>');
    const options = await lab.page.locator('.editor-toolbar select option').allTextContents();
    expect(options).toEqual(expect.arrayContaining(['slLambert', 'slBlinnSpecular', 'slPhongSceneLights']));
  });

  it('an edit compiles and changes the picture: no highlight without slBlinnSpecular', async () => {
    const before = await shot();
    await edit('return lit * pow(max(dot(n, h), 1e-8), p);', 'return 0.0;');
    const after = await shot();
    expect(meanDiff(before, after)).toBeGreaterThan(1);
    expect(await lab.page.locator('.editor-log').textContent()).toMatch(/Compiled/);
  });

  it('a compiled edit is kept in the URL: the link opens with it compiled; a link for another shader is refused in words', async () => {
    const hash = new URL(lab.page.url()).hash;
    expect(hash).toMatch(/[?&]edit=/);
    const again = await openLab(hash);
    try {
      await again.page.waitForFunction(() => /Compiled/.test(document.querySelector('.editor-log')?.textContent ?? ''), null, { timeout: 30_000 });
      const text = await again.page.locator('.editor-code textarea').inputValue();
      expect(text).not.toContain('return lit * pow(max(dot(n, h), 1e-8), p);');
      expect(text).toContain('return 0.0;');
    } finally {
      await again.close();
    }
    const stale = hash.replace(/edit=[0-9a-f]{8}/, 'edit=00000000');
    expect(stale).not.toBe(hash);
    const other = await openLab(stale);
    try {
      await other.page.waitForFunction(() => /not applied/.test(document.querySelector('.lab-status')?.textContent ?? ''), null, { timeout: 30_000 });
      expect(await other.page.locator('.lab-status').textContent()).toMatch(/another version of this shader/);
      expect(await other.page.locator('.editor-code textarea').inputValue()).toContain('return lit * pow(max(dot(n, h), 1e-8), p);');
      expect(new URL(other.page.url()).hash).not.toMatch(/edit=/);
    } finally {
      await other.close();
    }
  });

  it('a shader that does not compile is reported with its line, and the last good one keeps rendering', async () => {
    const good = await shot();
    await edit('float slLambert(vec3 n, vec3 l) {', 'float slLambert(vec3 n, vec3 l) {\n  undefinedThing;');
    // SwiftShader compiles on the CPU: wait for the verdict rather than a fixed time (600 ms was too short under load).
    await lab.page.waitForFunction(() => /Did not compile|Compiled/.test(document.querySelector('.editor-log')?.textContent ?? ''), null, { timeout: 30_000 });
    const logText = (await lab.page.locator('.editor-log').textContent()) ?? '';
    expect(logText).toMatch(/Did not compile/);
    expect(logText).toMatch(/line \d+: .*undefinedThing/);
    // Its line number is a line of the edited text.
    const line = Number(/line (\d+):/.exec(logText)![1]);
    expect((await lab.page.locator('.editor-code textarea').inputValue()).split('\n')[line - 1]).toContain('undefinedThing');
    expect(await lab.page.locator('.lab-status').textContent()).toMatch(/did not compile/);
    expect(meanDiff(good, await shot())).toBeLessThan(0.5);
  });
});
