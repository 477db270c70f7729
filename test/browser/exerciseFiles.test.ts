import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodePixels, openHarness, type EncodedPixels, type HarnessPage, type Pixels } from './harness/page';
import type { DrawResult, FileExercise, Shaders } from './page/scenes/exerciseFiles';

// The course's extra exercise files (src/course/sets/extra/NN-id.json), each drawn in headless
// Chromium with three's ShaderMaterial as the Exercises page draws it: the starter, the solution
// and every mistake compile; the solution draws a picture (not one flat colour) and is told apart
// from the starter and from every mistake by more than 8/255 at the 99th percentile in at least
// one view; mistakes are told apart from each other and from the starter, so the one named is
// the one made. A mistake that renders like the solution must break one of the exercise's rules.

const DIR = join(__dirname, '../../src/course/sets/extra');
const GEOMETRIES = ['knot', 'bowl', 'coarseSphere', 'plane', 'colouredKnot', 'sphere', 'box'];
/** Told apart: the p99 of the per-pixel error, in /255, in at least one view. */
const APART = 8;
/** Two mistakes (or a mistake and the starter) must differ by more than the grader's match tolerance. */
const MATCH = 2;

interface ExerciseFile extends FileExercise {
  title: string;
  statement: string;
  section: string;
  starter: Shaders;
  solution: Shaders;
  hints: string[];
  mistakes: { id: string; message: string; code: Shaders }[];
  rules?: { forbid: { token: string; message: string }[] };
}

const jsonIn = (dir: string) =>
  readdirSync(dir)
    .filter((f) => f.endsWith('.json'))
    .sort();
const files = jsonIn(DIR);
const exercises = files.map((f) => ({ file: f, ex: JSON.parse(readFileSync(join(DIR, f), 'utf8')) as ExerciseFile }));

// The fields of the set format (docs/exercises.md).
const EXERCISE_FIELDS = ['id', 'title', 'statement', 'section', 'geometry', 'doubleSided', 'vertexColors', 'lights', 'starter', 'solution', 'views', 'hints', 'mistakes', 'target', 'rules'];
const VIEW_FIELDS = ['label', 'camera', 'rotation', 'scale', 'uniforms', 'sceneLights'];

/** Per pixel, the largest channel difference (alpha included) where either picture covers it; the 99th percentile (nearest rank). */
function p99(a: Pixels, b: Pixels): number {
  const errors: number[] = [];
  for (let o = 0; o < a.data.length; o += 4) {
    if (a.data[o + 3] === 0 && b.data[o + 3] === 0) continue;
    let e = 0;
    for (let c = 0; c < 4; c++) e = Math.max(e, Math.abs(a.data[o + c] - b.data[o + c]));
    errors.push(e);
  }
  errors.sort((x, y) => x - y);
  return errors.length ? errors[Math.max(0, Math.ceil(0.99 * errors.length) - 1)] : 0;
}

function colours(p: Pixels): { covered: number; distinct: number } {
  const seen = new Set<number>();
  let covered = 0;
  for (let o = 0; o < p.data.length; o += 4) {
    if (p.data[o + 3] === 0) continue;
    covered++;
    seen.add((p.data[o] << 16) | (p.data[o + 1] << 8) | p.data[o + 2]);
  }
  return { covered, distinct: seen.size };
}

/** A forbidden token in code: a whole word (or "?", the ternary, as itself), outside comments. */
const uses = (code: Shaders, token: string) => {
  const text = `${code.vertex}\n${code.fragment}`.replace(/\/\*[\s\S]*?\*\//g, ' ').replace(/\/\/[^\n]*/g, '');
  return token === '?' ? text.includes('?') : new RegExp(`\\b${token}\\b`).test(text);
};

describe('the extra exercise files: their form', () => {
  it('are numbered in order, one exercise each, named by its id', () => {
    expect(files.length).toBeGreaterThanOrEqual(15);
    files.forEach((f, i) => expect(f).toBe(`${String(i + 1).padStart(2, '0')}-${exercises[i].ex.id}.json`));
    expect(new Set(exercises.map((e) => e.ex.id)).size).toBe(exercises.length);
  });

  it.each(exercises.map((e) => [e.ex.id, e.ex] as const))('%s has every field, ≥ 2 views that differ, ≥ 3 mistakes with messages', (_id, ex) => {
    const allowed = { exercise: EXERCISE_FIELDS, view: VIEW_FIELDS };
    for (const k of Object.keys(ex)) expect(allowed.exercise, `field ${k}`).toContain(k);
    for (const v of ex.views) {
      for (const k of Object.keys(v)) expect(allowed.view, `${v.label}: field ${k}`).toContain(k);
      for (const [k, u] of Object.entries(v.uniforms)) if (typeof u === 'object' && !Array.isArray(u)) expect(Object.keys(u), `${v.label}: uniform ${k}`).toEqual(['texture']);
    }
    for (const k of ['title', 'statement', 'section'] as const) expect(typeof ex[k] === 'string' && ex[k].length > 0, k).toBe(true);
    expect(GEOMETRIES).toContain(ex.geometry);
    expect(ex.hints.length).toBeGreaterThan(0);
    expect(ex.views.length).toBeGreaterThanOrEqual(2);
    const keys = Object.keys(ex.views[0].uniforms).sort();
    for (const v of ex.views) {
      expect(Object.keys(v.uniforms).sort(), `${v.label}: every view sets the same uniforms`).toEqual(keys);
      expect(v.camera).toHaveLength(3);
    }
    for (let i = 0; i < ex.views.length; i++)
      for (let j = i + 1; j < ex.views.length; j++) {
        const [a, b] = [ex.views[i], ex.views[j]];
        expect(JSON.stringify(a.camera), `${a.label} / ${b.label}: cameras`).not.toBe(JSON.stringify(b.camera));
        expect(JSON.stringify([a.uniforms, a.sceneLights]), `${a.label} / ${b.label}: lights or parameters`).not.toBe(JSON.stringify([b.uniforms, b.sceneLights]));
      }
    expect(ex.mistakes.length).toBeGreaterThanOrEqual(3);
    expect(new Set(ex.mistakes.map((m) => m.id)).size).toBe(ex.mistakes.length);
    for (const m of ex.mistakes) expect(m.message.length, m.id).toBeGreaterThan(40);
    for (const rule of ex.rules?.forbid ?? []) {
      expect(uses(ex.solution, rule.token), `the solution breaks its own rule "${rule.token}"`).toBe(false);
      expect(uses(ex.starter, rule.token), `the starter breaks the rule "${rule.token}"`).toBe(false);
    }
  });
});

describe('the extra exercise files, drawn', () => {
  let h: HarnessPage;
  beforeAll(async () => {
    h = await openHarness();
  }, 200_000);
  afterAll(async () => h?.close());

  it.each(exercises.map((e) => [e.ex.id, e.ex] as const))('%s: all compile; the solution is told apart from the starter and every mistake', async (id, ex) => {
    const shaders: Record<string, Shaders> = { solution: ex.solution, starter: ex.starter };
    for (const m of ex.mistakes) shaders[`mistake:${m.id}`] = m.code;
    const drawn = await h.call<Record<string, DrawResult>>('drawExerciseFile', { exercise: ex, shaders });
    const pictures: Record<string, Pixels[]> = {};
    for (const [name, r] of Object.entries(drawn)) {
      expect(r.ok ? '' : r.log, `${id} ${name} compiles`).toBe('');
      if (r.ok) pictures[name] = r.views.map((v: EncodedPixels) => decodePixels(v));
    }
    const solution = pictures.solution;
    for (const [i, p] of solution.entries()) {
      const c = colours(p);
      expect(c.covered, `${ex.views[i].label}: the object covers the picture`).toBeGreaterThan(0.1 * 128 * 128);
      expect(c.distinct, `${ex.views[i].label}: the solution is not one flat colour`).toBeGreaterThanOrEqual(2);
    }
    const apart = (a: Pixels[], b: Pixels[]) => a.map((p, i) => p99(p, b[i]));
    const report: string[] = [];
    const starter = apart(solution, pictures.starter);
    report.push(`starter ${starter.join('/')}`);
    expect(Math.max(...starter), `${id}: the starter draws like the solution`).toBeGreaterThan(APART);
    for (const m of ex.mistakes) {
      const d = apart(solution, pictures[`mistake:${m.id}`]);
      report.push(`${m.id} ${d.join('/')}`);
      const broken = (ex.rules?.forbid ?? []).filter((r) => uses(m.code, r.token));
      if (Math.max(...d) <= APART) expect(broken.length, `${id}: mistake ${m.id} draws like the solution and breaks no rule`).toBeGreaterThan(0);
      else expect(Math.max(...apart(pictures.starter, pictures[`mistake:${m.id}`])), `${id}: mistake ${m.id} draws like the starter`).toBeGreaterThan(MATCH);
    }
    for (let i = 0; i < ex.mistakes.length; i++)
      for (let j = i + 1; j < ex.mistakes.length; j++) {
        const [a, b] = [ex.mistakes[i].id, ex.mistakes[j].id];
        expect(Math.max(...apart(pictures[`mistake:${a}`], pictures[`mistake:${b}`])), `${id}: mistakes ${a} and ${b} draw alike`).toBeGreaterThan(MATCH);
      }
    console.log(`${id}: solution against (p99 /255 per view) ${report.join('; ')}`);
  });
});
