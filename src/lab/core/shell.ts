import { el } from './dom';
import { isModified, resolveDemoLink, withoutDemo } from './demoLink';
import type { LabPage, PageContext, Preset } from './page';
import { buildShell, type ShellDom } from './shellDom';

/** Route in the hash: #/<page id>?<state>. Nothing from it is ever written as HTML. */
function parseHash(): { id: string; query: URLSearchParams } {
  const h = location.hash.replace(/^#\/?/, '');
  const [id, q] = [h.split('?')[0], h.split('?').slice(1).join('?')];
  return { id: decodeURIComponent(id), query: new URLSearchParams(q) };
}

const hashOf = (page: LabPage, q: URLSearchParams) => `#/${page.id}${q.toString() ? `?${q.toString()}` : ''}`;

/** The page's own text, or the demo's title and text, marked "(modified)" with a way back once a control changed it. */
function describe(dom: ShellDom, page: LabPage, preset: Preset | undefined, modified: boolean): void {
  dom.description.demo.textContent = preset ? preset.title : '';
  dom.description.modified.textContent = preset && modified ? '(modified)' : '';
  dom.description.modified.title = preset && modified ? `The demo "${preset.title}", changed by a control or the link` : '';
  dom.description.text.textContent = preset ? `: ${preset.description}` : page.description;
  dom.backToDemo.hidden = !(preset && modified);
  dom.backToDemo.title = preset ? `Back to the state of the demo "${preset.title}"` : '';
  dom.presetSelect.value = preset ? preset.id : '';
}

function fillPresets(select: HTMLSelectElement, page: LabPage): void {
  const presets = page.presets ?? [];
  const none = el('option', undefined, presets.length ? 'Choose a demo…' : 'No demos');
  none.value = '';
  select.replaceChildren(none, ...presets.map((p) => Object.assign(el('option', undefined, p.title), { value: p.id, title: p.description })));
  select.disabled = presets.length === 0;
  select.setAttribute('aria-label', `Demo of the ${page.title} page`);
}

/**
 * The lab's frame (see buildShell) and its routing: `#/<page>?demo=<id>&<key>=<value>…`
 * mounts the page with the demo's state and the URL's keys over it. A control change writes
 * back only what differs from the demo, beside `demo=<id>`, so the link stays the demo's.
 */
export function mountShell(root: HTMLElement, pages: LabPage[]): void {
  let current: { page: LabPage; preset: Preset | undefined } | null = null;
  const dom = buildShell(root, () => current?.preset && (location.hash = hashOf(current.page, new URLSearchParams({ demo: current.preset.id }))));
  const tabs = new Map<string, HTMLAnchorElement>();
  for (const p of pages) {
    const a = el('a', 'lab-tab', p.title);
    a.href = `#/${p.id}`;
    a.title = p.description;
    dom.nav.append(a);
    tabs.set(p.id, a);
  }

  let unmount: (() => void) | null = null;
  const report = (messages: string[]) => {
    dom.status.replaceChildren(...messages.map((m) => el('div', 'lab-status-error', m)));
    dom.status.classList.toggle('has-errors', messages.length > 0);
  };

  const mount = () => {
    const { id, query } = parseHash();
    const page = pages.find((p) => p.id === id) ?? pages[0];
    if (!page) return;
    unmount?.();
    unmount = null;
    dom.viewport.replaceChildren();
    dom.panel.replaceChildren();
    report([]);
    const link = resolveDemoLink(query, page.presets ?? []);
    let shellProblems = [...(id && id !== page.id ? [`No page "${id}"; showing ${page.title}.`] : []), ...link.problems];
    current = { page, preset: link.preset };
    for (const [pid, a] of tabs) {
      a.classList.toggle('active', pid === page.id);
      if (pid === page.id) a.setAttribute('aria-current', 'page');
      else a.removeAttribute('aria-current');
    }
    tabs.get(page.id)?.scrollIntoView({ block: 'nearest', inline: 'nearest' });
    dom.title.textContent = page.title;
    dom.notes.hidden = !page.notes;
    dom.notes.href = page.notes ?? '';
    dom.notes.title = `The course's notes on what the ${page.title} page shows (opens in a new tab)`;
    fillPresets(dom.presetSelect, page);
    describe(dom, page, link.preset, link.modified);
    const ctx: PageContext = {
      viewport: dom.viewport,
      panel: dom.panel,
      query: link.query,
      fromLink: link.fromLink,
      demoState: link.preset?.state ?? {},
      setQuery(q) {
        if (link.preset) q.set('demo', link.preset.id);
        else q.delete('demo');
        // `demo` first, so a link reads as the demo and what was changed in it.
        const ordered = new URLSearchParams(link.preset ? { demo: link.preset.id } : {});
        for (const [k, v] of q) if (k !== 'demo') ordered.set(k, v);
        // replaceState fires no hashchange: the page is not remounted by its own writes.
        history.replaceState(null, '', hashOf(page, ordered));
        shellProblems = [];
        describe(dom, page, link.preset, isModified(ordered));
      },
      // The shell's own findings about the URL stay beside the page's, until the page rewrites the URL.
      report: (messages) => report([...shellProblems, ...messages]),
    };
    try {
      unmount = page.mount(ctx);
    } catch (e) {
      ctx.report([`${page.title} failed to start: ${(e as Error).message}`]);
    }
    if (shellProblems.length && !dom.status.children.length) report(shellProblems);
  };

  dom.presetSelect.addEventListener('change', () => {
    if (!current) return;
    const { page, preset } = current;
    const chosen = page.presets?.find((p) => p.id === dom.presetSelect.value);
    // "Choose a demo…" leaves the demo and keeps what is on screen, its values written out.
    if (!chosen) location.hash = hashOf(page, preset ? withoutDemo(parseHash().query, preset) : parseHash().query);
    else location.hash = hashOf(page, new URLSearchParams({ demo: chosen.id }));
  });
  window.addEventListener('hashchange', mount);
  mount();
}
