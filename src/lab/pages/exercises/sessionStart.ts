import type { PageContext } from '../../core/page';
import type { PageState } from '../../core/pageState';
import type { ShaderPair } from '../../../course/format';
import type { Grader, Graded } from '../../../course/grader';
import { fromUrl, type Loaded } from '../../../course/load';
import { solutionFaultsPaced } from '../../../course/solutions';
import type { createCatalog } from './catalog';
import { decodeShare } from './shareLink';

export type Catalog = ReturnType<typeof createCatalog>;
export type Admitted = { ok: true; said: string; first: Graded } | { ok: false; head: string; errors: string[] };

/**
 * A loaded set checked (its solutions compile and end, each in a task of its own, so that a
 * long set keeps the page answering) and added to the catalog, or why not, in words.
 */
export async function admitSet(given: Loaded, grader: Grader, catalog: Catalog): Promise<Admitted> {
  const key = /^https?:/.test(given.source) ? given.source : `file:${given.source}`;
  const errors = given.ok ? await solutionFaultsPaced(grader, given.set, key) : given.errors;
  if (!given.ok || errors.length) return { ok: false, head: `The exercise set ${given.source} was refused; the exercises already here keep working.`, errors };
  const { set } = given;
  catalog.add({ key, set, source: given.source });
  return { ok: true, said: `Loaded “${set.title}”: ${set.exercises.length} exercise${set.exercises.length === 1 ? '' : 's'} from ${given.source}.`, first: { setKey: key, ex: set.exercises[0] } };
}

export interface StartDeps {
  ctx: PageContext;
  state: PageState;
  problems: string[];
  catalog: Catalog;
  accept(l: Loaded, openIt: boolean): Promise<boolean>;
  open(g: Graded, code: ShaderPair): void;
  draftOf(g: Graded): ShaderPair;
  saveUrl(code: string): void;
  gone(): boolean;
}

/** The URL's set (fetched first), its exercise, with the link's shared code (checked first) or the student's own. */
export async function startSession(linkCode: string, { ctx, state, problems, catalog, accept, open, draftOf, saveUrl, gone }: StartDeps): Promise<void> {
  const wanted = state.values.ex as string;
  const setUrl = state.values.set as string;
  if (setUrl) {
    const l = await fromUrl(setUrl, location.href);
    if (gone()) return;
    await accept(l, false);
    if (gone()) return;
  }
  const found = catalog.find(wanted);
  const fromState = found ?? catalog.first();
  if (!found) problems.push(`ex=${JSON.stringify(wanted)}: no exercise of that id in the sets shown; the first one is shown instead.`);
  ctx.report(problems);
  if (!linkCode) return open(fromState, draftOf(fromState));
  const decoded = await decodeShare(linkCode);
  if (gone()) return;
  const shared = decoded.ok ? catalog.find(decoded.value.exercise, fromState.setKey) : null;
  if (decoded.ok && shared) return open(shared, decoded.value);
  problems.push(decoded.ok ? `This link names an exercise this lab does not have ("${decoded.value.exercise}"): its code was not loaded.` : decoded.message);
  ctx.report(problems);
  saveUrl('');
  open(fromState, draftOf(fromState));
}
