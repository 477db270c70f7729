import type { ShaderPair } from './types';

/** What the lab remembers for a student, in localStorage: exercises passed, and the code last written for each. */
export interface Progress {
  passed: string[];
  drafts: Record<string, ShaderPair>;
}

export const PROGRESS_KEY = 'shading-lab.exercises.v1';

const empty = (): Progress => ({ passed: [], drafts: {} });

/** The saved progress; a missing, unreadable or foreign entry is a fresh start (storage may be disabled). */
export function loadProgress(storage: Pick<Storage, 'getItem'> | null): Progress {
  try {
    const raw = storage?.getItem(PROGRESS_KEY);
    if (!raw) return empty();
    const v = JSON.parse(raw) as Partial<Progress>;
    const passed = Array.isArray(v.passed) ? v.passed.filter((x): x is string => typeof x === 'string') : [];
    const drafts: Record<string, ShaderPair> = {};
    for (const [id, d] of Object.entries(v.drafts ?? {})) {
      if (d && typeof d.vertex === 'string' && typeof d.fragment === 'string') drafts[id] = { vertex: d.vertex, fragment: d.fragment };
    }
    return { passed, drafts };
  } catch {
    return empty();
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

export function withPassed(p: Progress, id: string): Progress {
  return p.passed.includes(id) ? p : { ...p, passed: [...p.passed, id] };
}

export function withDraft(p: Progress, id: string, code: ShaderPair | null): Progress {
  const drafts = { ...p.drafts };
  if (code) drafts[id] = code;
  else delete drafts[id];
  return { ...p, drafts };
}
