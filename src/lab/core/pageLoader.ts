import { el } from './dom';
import type { LabPage, PageEntry } from './page';
import { prepareSpare } from './spareView';

const nextTask = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

/**
 * Loads a page's code (its own chunk) with a line that says so in the viewport (role=status),
 * then hands the page over, the line gone. A chunk that does not arrive is said in words
 * (`failed`). Returns the cancel: the user went on before the code came.
 */
export function loadPage(viewport: HTMLElement, entry: PageEntry, loaded: (page: LabPage) => void, failed: (problem: string) => void): () => void {
  const line = el('div', 'lab-loading', `loading the ${entry.title} page…`);
  line.setAttribute('role', 'status');
  viewport.append(line);
  let cancelled = false;
  // The page's WebGL context in a task of its own while the code loads, and the mount in the
  // next one: three long sync steps, never two in one task.
  const view = entry.view;
  const spare = view ? nextTask().then(() => cancelled || prepareSpare(viewport, view.antialias, Math.min(window.devicePixelRatio, 2))) : null;
  Promise.all([entry.load(), spare])
    .then(async ([page]) => (spare && (await nextTask()), page))
    .then(
    (page) => {
      line.remove();
      if (cancelled) return;
      if (!page || typeof page.mount !== 'function') failed(`The ${entry.title} page's code has no page to mount (src/lab/pages/${entry.id}/index.ts exports no \`page\`).`);
      else loaded(page);
    },
    (e: unknown) => {
      line.remove();
      if (!cancelled) failed(`The ${entry.title} page could not be loaded (${(e as Error).message}): reload the lab to try again.`);
    },
  );
  return () => {
    cancelled = true;
    line.remove();
  };
}
