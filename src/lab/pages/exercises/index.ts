import './exercises.css';
import type { LabPage, PageContext } from '../../core/page';
import { createPageState } from '../../core/pageState';
import { renderedSignal } from '../../core/renderedSignal';
import { createSession } from './session';
import { SHARE_MAX_LENGTH } from './shareLink';
import { EXERCISES_SCHEMA } from './state';
import { el } from './ui';
// The course's note on this page: a file of its own in a build (no-inline: a data: URL cannot be opened from a link).
import notes from '../../../../docs/notes/README.md?url&no-inline';
import { meta } from './meta';

/** The page's signals: document.body.dataset.rendered = 'exercises' once a verdict is shown; dataset.graded = '<exercise>:pass|fail|error' after each check (the code lives in src/course; this page is its user interface). */
export const RENDERED_SIGNAL = 'exercises';

function mount(ctx: PageContext): () => void {
  const signal = renderedSignal(RENDERED_SIGNAL);
  delete document.body.dataset.graded;
  // A link too long for the schema is refused by decodeShare, in words: keep it out of the state.
  const query = new URLSearchParams(ctx.query);
  const linkCode = query.get('code') ?? '';
  if (linkCode.length > SHARE_MAX_LENGTH) query.delete('code');
  const state = createPageState({ ...ctx, query }, 'Exercises page', EXERCISES_SCHEMA);
  ctx.report(state.problems);

  const page = el('div', 'ex-page');
  const work = el('div', 'ex-work');
  const side = el('div', 'ex-results');
  // It scrolls: reachable from the keyboard, and named (axe: scrollable-region-focusable).
  side.tabIndex = 0;
  side.setAttribute('aria-label', 'Check results');
  page.append(work, side);
  ctx.viewport.append(page);
  const session = createSession({ ctx, state, problems: [...state.problems], page, work, side, shown: () => signal.raise() });
  void session.start(linkCode);
  return () => {
    session.dispose();
    page.remove();
    signal.clear();
  };
}

export const page: LabPage = {
  ...meta,
  notes,
  schemas: [{ owner: 'Exercises page', prefix: '', schema: EXERCISES_SCHEMA }],
  mount,
};
