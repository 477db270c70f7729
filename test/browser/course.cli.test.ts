// The teacher's check end to end: `npm run cli -- exercises check <file>` in a child process
// (its own Vite server and headless Chromium, the course's grader), on the built-in set, on a
// set written only from the docs (taken from docs/teachers-guide.md itself), and on sets it
// must refuse or fail.
import { execFile } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { REPO_ROOT } from '../../tools/browser/server';
import { BUILT_IN } from '../../src/course/sets';

const TSX = join(REPO_ROOT, 'node_modules', '.bin', 'tsx');
const CLI_TIMEOUT_MS = 420_000;
const TEST_TIMEOUT_MS = 450_000;
const dir = mkdtempSync(join(tmpdir(), 'shading-lab-check-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

function check(file: string): Promise<{ code: number; out: string }> {
  return new Promise((resolve) => {
    execFile(TSX, ['tools/cli/main.ts', 'exercises', 'check', file], { cwd: REPO_ROOT, timeout: CLI_TIMEOUT_MS, maxBuffer: 8 << 20 }, (error, stdout, stderr) => {
      const code = error ? (typeof error.code === 'number' ? error.code : 1) : 0;
      resolve({ code, out: stdout + stderr });
    });
  });
}

const lineOf = (out: string, start: string) => out.split('\n').find((l) => l.includes(start)) ?? `(no line "${start}")`;

describe('npm run cli -- exercises check', () => {
  it('holds for every check of the built-in course, with the diagnoses the issue asked for', async () => {
    // the whole built-in course: lecture.json and every exercise file of src/course/sets/extra/
    const r = await check('built-in');
    expect(r.code, r.out).toBe(0);
    const set = BUILT_IN;
    const checks = set.exercises.reduce((n, e) => n + 2 + e.mistakes.length, 0);
    expect(r.out).toContain(`all ${checks} checks hold`);
    expect(r.out).not.toContain('FAIL');
    // every mistake of every exercise is told its own message
    for (const ex of set.exercises) for (const m of ex.mistakes) expect(lineOf(r.out, `${ex.id} · mistake ${m.id}:`)).toContain(`fails: ${m.message}`);
    // the stripes with smoothstep starter (hard stripes, two colours) is not "one flat colour"
    expect(lineOf(r.out, 'stripes-smoothstep · starter:')).toContain('The edges are still hard steps');
    expect(lineOf(r.out, 'stripes-smoothstep · starter:')).not.toContain('flat colour');
    // the Phong starter and the eye-vector sign flip are not told that reflect is the fault
    for (const what of ['phong-specular · starter:', 'phong-specular · mistake no-highlight:']) {
      expect(lineOf(r.out, what)).toContain('No highlight shows where the camera looks');
      expect(lineOf(r.out, what)).not.toMatch(/reflect\(lightDir, n\) mirrors/);
    }
    // mat3(modelMatrix) for normals fails, in the stretched view
    expect(lineOf(r.out, 'world-space · mistake model-matrix-normal:')).toContain('fails: The normal is transformed by the model matrix itself');
  }, TEST_TIMEOUT_MS);

  it('holds for the set a teacher writes from docs/teachers-guide.md', async () => {
    const guide = readFileSync(join(REPO_ROOT, 'docs/teachers-guide.md'), 'utf8');
    const blocks = [...guide.matchAll(/```json\n([\s\S]*?)```/g)].map((m) => m[1]);
    const whole = blocks.find((b) => b.includes('"format"') && b.includes('"views"'));
    if (!whole) throw new Error('the guide has no whole set');
    const file = join(dir, 'normals-and-checks.json');
    writeFileSync(file, whole);
    const r = await check(file);
    expect(r.code, r.out).toBe(0);
    expect(r.out).toContain('all 8 checks hold');
    expect(lineOf(r.out, 'checker-no-if · mistake colours-swapped:')).toContain('fails: The colours are swapped');
  }, TEST_TIMEOUT_MS);

  it('holds for the set written from docs/exercises.md alone (test/fixtures/docs-only-set.json)', async () => {
    const r = await check(join(REPO_ROOT, 'test/fixtures/docs-only-set.json'));
    expect(r.code, r.out).toBe(0);
    expect(r.out).toContain('all 10 checks hold');
    // right pictures with a forbidden if: the rule's message and the mistake's, both
    expect(lineOf(r.out, 'checker-no-branches · mistake with-if:')).toMatch(/fails: No branches in this exercise: choose the colour with mix\. \(“if” in the fragment shader, line 9\) \/ Right picture, but with a branch/);
  }, TEST_TIMEOUT_MS);

  it('refuses a bad file naming the field (exit 2), and fails a set whose mistake passes (exit 1)', async () => {
    const bad = join(dir, 'bad.json');
    writeFileSync(bad, JSON.stringify({ format: 'shading-lab-exercises/0', title: 'x', exercises: [] }));
    const r = await check(bad);
    expect(r.code).toBe(2);
    expect(r.out).toContain('format: got "shading-lab-exercises/0"; expected "shading-lab-exercises/1"');

    const lecture = JSON.parse(readFileSync(join(REPO_ROOT, 'src/course/sets/lecture.json'), 'utf8'));
    const one = lecture.exercises.find((e: { id: string }) => e.id === 'stripes');
    // a "mistake" that is the solution with a comment added, and a starter that is the solution
    one.mistakes = [{ id: 'not-a-mistake', message: 'This is no mistake at all.', code: { ...one.solution, fragment: `// same\n${one.solution.fragment}` } }];
    one.starter = one.solution;
    const weak = join(dir, 'weak.json');
    writeFileSync(weak, JSON.stringify({ format: 'shading-lab-exercises/1', title: 'Weak', exercises: [one] }));
    const w = await check(weak);
    expect(w.code, w.out).toBe(1);
    expect(lineOf(w.out, 'stripes · starter:')).toMatch(/^FAIL .*PASSES but must fail/);
    expect(lineOf(w.out, 'stripes · mistake not-a-mistake:')).toMatch(/^FAIL .*PASSES but must fail/);
    expect(w.out).toContain('2 of 3 checks failed');
  }, TEST_TIMEOUT_MS);
});
