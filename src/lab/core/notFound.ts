import { el } from './dom';
import type { PageMeta } from './page';

/** The rendered signal (document.body.dataset.rendered) of the page shown for an address that names no page. */
export const NOT_FOUND_SIGNAL = 'not-found';

/**
 * What an address that names no page (or does not decode) shows: why, in words, and a link to
 * every page, beside the navigation. The address is shown as text only, cut to a sensible length.
 */
export function showNotFound(viewport: HTMLElement, pages: readonly PageMeta[], problem: string): () => void {
  const box = el('div', 'lab-not-found');
  box.setAttribute('role', 'alert');
  const list = el('ul');
  for (const p of pages) {
    const a = el('a', undefined, p.title);
    a.href = `#/${p.id}`;
    const item = el('li');
    item.append(a, el('span', undefined, ` — ${p.description.split('. ')[0]}.`));
    list.append(item);
  }
  box.append(el('p', undefined, problem), el('p', undefined, 'The pages of the lab:'), list);
  viewport.append(box);
  document.body.dataset.rendered = NOT_FOUND_SIGNAL;
  return () => {
    box.remove();
    if (document.body.dataset.rendered === NOT_FOUND_SIGNAL) delete document.body.dataset.rendered;
  };
}

/** An address's text as a message shows it: at most `max` characters. */
export function shownAddress(text: string, max = 80): string {
  return text.length > max ? `${text.slice(0, max)}… (${text.length} characters)` : text;
}
