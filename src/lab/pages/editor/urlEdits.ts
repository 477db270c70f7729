import type { PageState } from '../../core/pageState';
import type { Sources } from './compiler';
import { applyPatch, makePatch } from './sourcePatch';
import { EDITOR_SCHEMA, type Stage } from './state';

const KEY: Record<Stage, 'vs' | 'fs'> = { vertex: 'vs', fragment: 'fs' };

/** The user's compiled edits in the URL (`fs`, `vs`): the changed lines of each shader, so that a link shares them. */
export function urlEdits(state: PageState) {
  return {
    /** The URL's edits on top of `originals`; an edit that does not apply is dropped and said why. */
    read(originals: Sources): { sources: Sources; problems: string[] } {
      const sources = { ...originals };
      const problems: string[] = [];
      for (const stage of ['vertex', 'fragment'] as const) {
        const patch = state.values[KEY[stage]] as string;
        try {
          sources[stage] = applyPatch(originals[stage], patch);
        } catch (e) {
          problems.push(`URL: the ${stage} shader edit (${KEY[stage]}) was not applied — ${(e as Error).message}; showing the starting shader.`);
          state.set(KEY[stage], '');
        }
      }
      if (problems.length) state.save();
      return { sources, problems };
    },
    /** Keeps `sources` as edits of `originals`; returns what could not be kept. */
    save(originals: Sources, sources: Sources): string[] {
      const problems: string[] = [];
      for (const stage of ['vertex', 'fragment'] as const) {
        const patch = makePatch(originals[stage], sources[stage]);
        const max = EDITOR_SCHEMA[KEY[stage]].maxLength;
        if (patch.length > max) problems.push(`The ${stage} shader compiled but its edit is too long to keep in the URL (${patch.length} characters of changed lines; at most ${max}).`);
        else state.set(KEY[stage], patch);
      }
      state.save();
      return problems;
    },
    clear() {
      state.set('fs', '');
      state.set('vs', '');
    },
  };
}
