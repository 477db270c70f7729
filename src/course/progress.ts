import type { ShaderPair } from './format';

// What the lab keeps for a student in localStorage, per set (a set's key: "built-in", the URL
// it was fetched from, or "file:<name>"): exercises passed, the code last written for each,
// and the code of each attempt (what an export hands in).

export interface SetProgress {
  passed: string[];
  drafts: Record<string, ShaderPair>;
  attempts: Record<string, ShaderPair[]>;
}
export interface Progress {
  sets: Record<string, SetProgress>;
}
export type LoadedProgress = { progress: Progress; problem?: string };

export const PROGRESS_KEY = 'shading-lab.exercises.v2';
/** Where unreadable progress is set aside (not lost) before a fresh start. */
export const CORRUPT_KEY = 'shading-lab.exercises.v2.unreadable';
/** The first version: the built-in exercises only. Read once into the built-in set. */
const LEGACY_KEY = 'shading-lab.exercises.v1';
/** Attempts kept per exercise: the latest. */
export const MAX_ATTEMPTS = 20;

type Store = Pick<Storage, 'getItem' | 'setItem'>;

const emptySet = (): SetProgress => ({ passed: [], drafts: {}, attempts: {} });
const isPair = (d: unknown): d is ShaderPair => typeof d === 'object' && d !== null && typeof (d as ShaderPair).vertex === 'string' && typeof (d as ShaderPair).fragment === 'string';
const pair = (d: ShaderPair): ShaderPair => ({ vertex: d.vertex, fragment: d.fragment });

function readSet(v: unknown): SetProgress {
  const o = (typeof v === 'object' && v !== null ? v : {}) as Record<string, unknown>;
  const out = emptySet();
  if (Array.isArray(o.passed)) out.passed = o.passed.filter((x): x is string => typeof x === 'string');
  for (const [id, d] of Object.entries((o.drafts as object) ?? {})) if (isPair(d)) out.drafts[id] = pair(d);
  for (const [id, list] of Object.entries((o.attempts as object) ?? {})) if (Array.isArray(list)) out.attempts[id] = list.filter(isPair).map(pair).slice(-MAX_ATTEMPTS);
  return out;
}

/** The saved progress; what cannot be read is set aside and said in words, and the rest starts afresh. */
export function loadProgress(storage: Store | null, builtInKey: string): LoadedProgress {
  let raw: string | null = null;
  try {
    raw = storage?.getItem(PROGRESS_KEY) ?? null;
    if (!raw) {
      const legacy = storage?.getItem(LEGACY_KEY);
      return { progress: { sets: legacy ? { [builtInKey]: readSet(JSON.parse(legacy)) } : {} } };
    }
    const v = JSON.parse(raw) as { sets?: unknown };
    if (typeof v !== 'object' || v === null || typeof v.sets !== 'object' || v.sets === null || Array.isArray(v.sets)) throw new Error('it has no "sets"');
    const sets: Record<string, SetProgress> = {};
    for (const [k, s] of Object.entries(v.sets)) sets[k] = readSet(s);
    return { progress: { sets } };
  } catch (e) {
    try {
      if (raw) storage?.setItem(CORRUPT_KEY, raw);
    } catch {
      /* storage full or refused: the fresh start below is all we can do */
    }
    const why = e instanceof SyntaxError ? 'it is not valid JSON' : (e as Error).message;
    return {
      progress: { sets: {} },
      problem: `Your saved exercise progress could not be read (${why}); it was set aside in localStorage as "${CORRUPT_KEY}" and the exercises start afresh.`,
    };
  }
}

/** Saves; returns false when the browser refuses (private mode, quota). */
export function saveProgress(storage: Pick<Storage, 'setItem'> | null, progress: Progress): boolean {
  try {
    storage?.setItem(PROGRESS_KEY, JSON.stringify(progress));
    return !!storage;
  } catch {
    return false;
  }
}

export const setOf = (p: Progress, key: string): SetProgress => p.sets[key] ?? emptySet();
const withSet = (p: Progress, key: string, s: SetProgress): Progress => ({ sets: { ...p.sets, [key]: s } });

export function withPassed(p: Progress, key: string, id: string): Progress {
  const s = setOf(p, key);
  return s.passed.includes(id) ? p : withSet(p, key, { ...s, passed: [...s.passed, id] });
}

export function withDraft(p: Progress, key: string, id: string, code: ShaderPair | null): Progress {
  const s = setOf(p, key);
  const drafts = { ...s.drafts };
  if (code) drafts[id] = pair(code);
  else delete drafts[id];
  return withSet(p, key, { ...s, drafts });
}

/** One more attempt, unless it is the same code as the last one. */
export function withAttempt(p: Progress, key: string, id: string, code: ShaderPair): Progress {
  const s = setOf(p, key);
  const list = s.attempts[id] ?? [];
  const last = list[list.length - 1];
  if (last && last.vertex === code.vertex && last.fragment === code.fragment) return p;
  return withSet(p, key, { ...s, attempts: { ...s.attempts, [id]: [...list, pair(code)].slice(-MAX_ATTEMPTS) } });
}
