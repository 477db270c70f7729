import { describe, expect, it } from 'vitest';
import { CORRUPT_KEY, loadProgress, MAX_ATTEMPTS, PROGRESS_KEY, saveProgress, withAttempt, withDraft, withPassed } from '../../src/course/progress';
import { buildResults, RESULTS_FORMAT } from '../../src/course/results';
import { BUILT_IN } from '../../src/course/sets';

const memory = () => {
  const m = new Map<string, string>();
  return { getItem: (k: string) => m.get(k) ?? null, setItem: (k: string, v: string) => void m.set(k, v), m };
};
const a = { vertex: 'v', fragment: 'f' };
const b = { vertex: 'v', fragment: 'g' };

describe('progress per set', () => {
  it('keeps passed exercises, drafts and attempts per set, across a save and a load', () => {
    const s = memory();
    let p = loadProgress(s, 'built-in').progress;
    expect(p).toEqual({ sets: {} });
    p = withDraft(withPassed(withPassed(p, 'built-in', 'x'), 'built-in', 'x'), 'built-in', 'x', a);
    p = withAttempt(withAttempt(withAttempt(p, 'https://t/s.json', 'x', a), 'https://t/s.json', 'x', a), 'https://t/s.json', 'x', b);
    expect(saveProgress(s, p)).toBe(true);
    const back = loadProgress(s, 'built-in');
    expect(back.problem).toBeUndefined();
    expect(back.progress.sets['built-in']).toEqual({ passed: ['x'], drafts: { x: a }, attempts: {} });
    // the same code twice in a row is one attempt
    expect(back.progress.sets['https://t/s.json'].attempts.x).toEqual([a, b]);
  });

  it('keeps the latest attempts only', () => {
    let p = loadProgress(null, 'built-in').progress;
    for (let i = 0; i < MAX_ATTEMPTS + 5; i++) p = withAttempt(p, 'k', 'x', { vertex: 'v', fragment: String(i) });
    expect(p.sets.k.attempts.x.length).toBe(MAX_ATTEMPTS);
    expect(p.sets.k.attempts.x[0].fragment).toBe('5');
  });

  it('recovers from corrupt storage in words, setting the unreadable text aside', () => {
    const s = memory();
    s.m.set(PROGRESS_KEY, '{not json');
    const r = loadProgress(s, 'built-in');
    expect(r.progress).toEqual({ sets: {} });
    expect(r.problem).toBe(`Your saved exercise progress could not be read (it is not valid JSON); it was set aside in localStorage as "${CORRUPT_KEY}" and the exercises start afresh.`);
    expect(s.m.get(CORRUPT_KEY)).toBe('{not json');
    s.m.set(PROGRESS_KEY, JSON.stringify({ sets: { k: { passed: ['a', 3], drafts: { b: { vertex: 1 }, c: a } } } }));
    expect(loadProgress(s, 'built-in').progress.sets.k).toEqual({ passed: ['a'], drafts: { c: a }, attempts: {} });
    s.m.set(PROGRESS_KEY, '[1,2]');
    expect(loadProgress(s, 'built-in').problem).toMatch(/could not be read \(it has no "sets"\)/);
    const full = { setItem: () => { throw new Error('QuotaExceededError'); } };
    expect(saveProgress(full, { sets: {} })).toBe(false);
  });

  it('reads the first version’s progress into the built-in set', () => {
    const s = memory();
    s.m.set('shading-lab.exercises.v1', JSON.stringify({ passed: ['stripes'], drafts: { stripes: a } }));
    expect(loadProgress(s, 'built-in').progress.sets['built-in']).toEqual({ passed: ['stripes'], drafts: { stripes: a }, attempts: {} });
  });
});

describe('the results file', () => {
  it('lists every exercise of every set with status pass | fail | untried and each attempt’s code', () => {
    let p = loadProgress(null, 'built-in').progress;
    p = withPassed(withAttempt(p, 'built-in', 'diffuse-clamp', a), 'built-in', 'diffuse-clamp');
    p = withAttempt(p, 'built-in', 'stripes', b);
    const r = buildResults([{ key: 'built-in', set: BUILT_IN }], p);
    expect(Object.keys(r)).toEqual(['format', 'exercises']);
    expect(r.format).toBe(RESULTS_FORMAT);
    expect(RESULTS_FORMAT).toBe('shading-lab-results/1');
    expect(r.exercises.length).toBe(BUILT_IN.exercises.length);
    expect(r.exercises[0]).toEqual({ set: 'built-in', id: 'diffuse-clamp', status: 'pass', attempts: [a] });
    expect(r.exercises.find((e) => e.id === 'stripes')).toEqual({ set: 'built-in', id: 'stripes', status: 'fail', attempts: [b] });
    expect(r.exercises.find((e) => e.id === 'gouraud')).toEqual({ set: 'built-in', id: 'gouraud', status: 'untried', attempts: [] });
  });
});
