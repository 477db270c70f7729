import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { compiles, control, openEditor, verdict, viewPixels } from './editorPage';

// Shaders that loop too long, in the Shader editor as a user types them: each ends in a
// message in words, the last good shader keeps drawing, and the page keeps answering while
// it checks (a trivial script is evaluated again and again during the check; the longest
// answer is logged with the time to the verdict, for the figures).

type Lab = Awaited<ReturnType<typeof openEditor>>;
let lab: Lab;
beforeAll(async () => {
  lab = await openEditor('#/editor?mode=free');
});
afterAll(async () => lab?.close());

const VERTEX = `varying vec3 fNormal;
varying vec3 fPosition;
void main()
{
    gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
    fNormal = normalize(normalMatrix * normal);
    fPosition = (modelViewMatrix * vec4(position, 1.0)).xyz;
}
`;
const fragment = (loop: string, decl = '') => `varying vec3 fNormal;
varying vec3 fPosition;
${decl}
void main()
{
    vec3 p = fPosition;
    float a = 0.0;
    ${loop}
    gl_FragColor = vec4(vec3(fract(a)), 1.0);
}
`;

// The last good shader: one flat colour (the guarded ones draw greys, r = g = b), so that
// what the view draws is told apart whatever the view's size (the status line can wrap).
const GOOD = fragment('a = 0.0;').replace('gl_FragColor = vec4(vec3(fract(a)), 1.0);', 'gl_FragColor = vec4(0.2, 0.6, 0.9, 1.0);');
const BACKGROUND = [7, 8, 11];
async function drawsGood(page: Page) {
  const img = await viewPixels(page);
  let good = 0;
  let grey = 0;
  for (let i = 0; i < img.data.length; i += 4) {
    const [r, g, b] = [img.data[i], img.data[i + 1], img.data[i + 2]];
    if (Math.abs(r - 51) <= 1 && Math.abs(g - 153) <= 1 && Math.abs(b - 230) <= 1) good++;
    else if (r === g && g === b && !(r === BACKGROUND[0] && g === BACKGROUND[1])) grey++;
  }
  return { good, grey };
}

const FORMS: { name: string; fragment: string }[] = [
  { name: 'while (true), break at 1e30', fragment: fragment('while (true) { a += sin(a + p.x); if (a > 1e30) break; }') },
  { name: 'for of 10^7', fragment: fragment('for (int i = 0; i < 10000000; i++) { a += sin(a + p.x); }') },
  { name: 'do … while', fragment: fragment('do { a += sin(a + p.x); } while (a < 1e30);') },
  { name: 'nested for, no braces', fragment: fragment('for (int i = 0; i < 100000; i++)\n        for (int j = 0; j < 100000; j++) a += sin(a + p.x);') },
  { name: 'for with a uniform bound', fragment: fragment('for (int i = 0; i < steps; i++) { a += sin(a + p.x); }', 'uniform int steps; // 0..100000000 = 10000000') },
];

/**
 * Runs `act` (which makes the page check) without waiting for it, and evaluates a trivial
 * script in the page (`done`: reading an attribute) until it holds: the longest of those
 * answers is how long the page stopped answering.
 */
async function whileChecking(page: Page, act: () => Promise<unknown>, done: (arg: number) => boolean, arg: number) {
  // The page's own long tasks meanwhile (what its main thread did), beside the answers' times
  // (which also count a machine too busy to run the page at all).
  await page.evaluate(() => {
    const w = window as unknown as { slLongTasks: number[]; slObserver?: PerformanceObserver };
    w.slLongTasks = [];
    w.slObserver?.disconnect();
    w.slObserver = new PerformanceObserver((list) => w.slLongTasks.push(...list.getEntries().map((e) => e.duration)));
    w.slObserver.observe({ type: 'longtask' });
  });
  const start = Date.now();
  const acting = act();
  let worst = 0;
  let pings = 0;
  for (;;) {
    const t = Date.now();
    const finished = await page.evaluate(done, arg);
    worst = Math.max(worst, Date.now() - t);
    pings++;
    if (finished) break;
    if (Date.now() - start > 20_000) throw new Error('no verdict within 20 s');
  }
  const verdictMs = Date.now() - start;
  await acting;
  const longestTaskMs = await page.evaluate(() => Math.round(Math.max(0, ...(window as unknown as { slLongTasks: number[] }).slLongTasks)));
  return { verdictMs, worstAnswerMs: worst, longestTaskMs, pings };
}

async function typeThenCompile(page: Page, stage: 'fragment' | 'vertex', text: string) {
  await page.locator(`.editor-tab`, { hasText: stage === 'fragment' ? 'Fragment' : 'Vertex' }).click();
  await page.locator('.cm-content').click();
  await page.keyboard.press('Control+A');
  await page.keyboard.insertText(text);
  const before = await compiles(page);
  return whileChecking(
    page,
    () => page.keyboard.press('Control+Enter'),
    (n) => Number((document.querySelector('.editor-layout') as HTMLElement).dataset.compiles) > n,
    before,
  );
}

/** The last good shader, compiled in the fragment tab (the tab a test left is not assumed). */
async function good() {
  await typeThenCompile(lab.page, 'fragment', GOOD);
  expect(await verdict(lab.page)).toBe('ok');
}

/**
 * How long the page may stop answering during a check: its longest task at most 1 s (or, on
 * a machine so busy that a correct shader's compile alone holds it longer, twice that: the
 * driver's link status is a wait, SwiftShader has no KHR_parallel_shader_compile); an
 * answer to a script at most that plus what an idle page's answer took in this run (the
 * round trip itself, on a shared machine).
 */
let baselineMs = 0;
let idleMs = 0;
const taskBound = () => Math.max(1000, 2 * baselineMs);
const answerBound = () => taskBound() + idleMs;

const log = () => lab.page.locator('.editor-log').textContent();

describe('the Shader editor bounds the loops of what it compiles', () => {
  it('baseline: an idle page’s answer and a correct shader’s compile (no loop), for the figures', async () => {
    await good();
    for (let i = 0; i < 20; i++) {
      const t = Date.now();
      await lab.page.evaluate(() => 1 + 1);
      idleMs = Math.max(idleMs, Date.now() - t);
      await new Promise((r) => setTimeout(r, 50));
    }
    const t = await typeThenCompile(lab.page, 'fragment', GOOD.replace('void main()', '// baseline\nvoid main()'));
    console.log(`guard [editor, baseline] idle page: longest answer ${idleMs} ms`);
    console.log(`guard [editor, baseline] a correct shader: verdict in ${t.verdictMs} ms; longest page answer ${t.worstAnswerMs} ms, longest task ${t.longestTaskMs} ms`);
    expect(await verdict(lab.page)).toBe('ok');
    baselineMs = Math.max(t.longestTaskMs, t.worstAnswerMs);
  });

  for (const form of FORMS)
    it(`${form.name}: stopped by the guard, told in words, the last good shader still drawn, the page answering`, async () => {
      await good();
      const t = await typeThenCompile(lab.page, 'fragment', form.fragment);
      console.log(`guard [editor, fragment] ${form.name}: verdict in ${t.verdictMs} ms; longest page answer ${t.worstAnswerMs} ms, longest task ${t.longestTaskMs} ms (${t.pings} answers)`);
      expect(await verdict(lab.page)).toBe('guard');
      expect(await log()).toContain('The fragment shader’s loops ran past 1024 iterations for one pixel, and the loop guard stopped them'.replace('’', "'"));
      const seen = await drawsGood(lab.page);
      expect(seen.good).toBeGreaterThan(20_000);
      expect(seen.grey).toBe(0);
      expect(t.worstAnswerMs).toBeLessThan(answerBound());
      expect(t.longestTaskMs).toBeLessThan(taskBound());
      expect(t.verdictMs).toBeLessThan(20_000);
    });

  it('a vertex shader that never ends its loop: stopped, told as the vertex shader’s', async () => {
    await good();
    const t = await typeThenCompile(lab.page, 'vertex', VERTEX.replace('void main()\n{', 'void main()\n{\n    float a = 0.0;\n    while (true) { a += sin(a + position.x); if (a > 1e30) break; }'));
    console.log(`guard [editor, vertex] while (true): verdict in ${t.verdictMs} ms; longest page answer ${t.worstAnswerMs} ms, longest task ${t.longestTaskMs} ms`);
    const [v, said] = [await verdict(lab.page), await log()];
    await typeThenCompile(lab.page, 'vertex', VERTEX); // back to the template's, for the tests after
    expect(await verdict(lab.page)).toBe('ok');
    expect(v).toBe('guard');
    expect(said).toContain("The vertex shader's loops ran past 256 iterations for one vertex");
    expect(t.worstAnswerMs).toBeLessThan(answerBound());
    expect(t.longestTaskMs).toBeLessThan(taskBound());
  });

  it('a uniform bound raised from its control past the budget is put back, in words, and never drawn', async () => {
    const src = fragment('for (int i = 0; i < steps; i++) { a += 0.001; }', 'uniform int steps; // 0..100000000 = 10');
    await typeThenCompile(lab.page, 'fragment', src);
    expect(await verdict(lab.page)).toBe('ok');
    const input = control(lab.page, 'steps').locator('input');
    const t = await whileChecking(
      lab.page,
      () => input.fill('10000000'),
      () => (document.querySelector('.editor-layout') as HTMLElement).dataset.uniformGuard === '1',
      0,
    );
    console.log(`guard [editor, uniform control] steps = 10^7: verdict in ${t.verdictMs} ms; longest page answer ${t.worstAnswerMs} ms, longest task ${t.longestTaskMs} ms`);
    expect(await log()).toMatch(/^steps = 10000000 was not drawn: The fragment shader's loops ran past 1024 iterations .* steps is back to 10\.$/);
    expect(t.worstAnswerMs).toBeLessThan(answerBound());
    expect(t.longestTaskMs).toBeLessThan(taskBound());
  });

  it('a loop heavy for a whole frame (within the budget per pixel) is refused by its estimate, in words', async () => {
    const t = await typeThenCompile(lab.page, 'fragment', fragment('for (int i = 0; i < 1000; i++) { a += sin(a + p.x); }'));
    console.log(`guard [editor, frame estimate] for of 1000 a pixel: verdict in ${t.verdictMs} ms; longest page answer ${t.worstAnswerMs} ms, longest task ${t.longestTaskMs} ms`);
    expect(await verdict(lab.page)).toBe('guard');
    expect(await log()).toMatch(/would run about \d+ million iterations a frame \(at most 1000 for one pixel\); the page draws at most 10 million a frame/);
  });

  it('a loop that cannot be guarded (in a #define) is refused at its line, not run', async () => {
    const src = fragment('LOOP a += 0.1;', '#define LOOP for (int i = 0; i < 10; i++)');
    await typeThenCompile(lab.page, 'fragment', src);
    expect(await verdict(lab.page)).toBe('guard');
    expect(await log()).toContain('line 3: a #define holds a loop, which the loop guard cannot reach');
    expect(await lab.page.locator('.cm-lintRange-error, .cm-diagnostic-error, .cm-lint-marker-error').count()).toBeGreaterThan(0);
  });

  it('a syntax error inside a guarded shader is still reported at the user’s line', async () => {
    const src = fragment('for (int i = 0; i < 4; i++) { a += 0.1; }\n    a = oops;');
    await typeThenCompile(lab.page, 'fragment', src);
    expect(await verdict(lab.page)).toBe('error');
    expect(await log()).toMatch(/line 9: .*oops/);
    expect(lab.errors).toEqual([]);
  });
});
