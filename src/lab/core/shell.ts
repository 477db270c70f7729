import './shell.css';
import { el } from './dom';
import { isModified, resolveDemoLink, withoutDemo } from './demoLink';
import type { LabPage, PageContext, PageEntry, PageMeta, Preset } from './page';
import { loadPage } from './pageLoader';
import { releaseSpare } from './spareView';
import { showNotFound, shownAddress } from './notFound';
import { buildShell, type ShellDom } from './shellDom';

/**
 * Route in the hash: #/<page id>?<state>. Nothing from it is ever written as HTML. A page id
 * that does not decode (a cut escape, `%E0%A4%A`) comes back as `undecodable`, never as a throw.
 */
function parseHash(): { id: string; query: URLSearchParams; undecodable?: string } {
  const h = location.hash.replace(/^#\/?/, '');
  const cut = h.indexOf('?');
  const raw = cut < 0 ? h : h.slice(0, cut);
  const query = new URLSearchParams(cut < 0 ? '' : h.slice(cut + 1));
  try {
    return { id: decodeURIComponent(raw), query };
  } catch {
    return { id: raw, query, undecodable: raw };
  }
}

const hashOf = (page: PageMeta, q: URLSearchParams) => `#/${page.id}${q.toString() ? `?${q.toString()}` : ''}`;

/** What the frame says above the not-found view (src/lab/core/notFound.ts). */
const NO_PAGE = { title: 'No such page', description: 'This address names no page of the lab: choose one in the navigation.' } as const;

/** The page's own text, or the demo's title and text, marked "(modified)" with a way back once a control changed it. */
function describe(dom: ShellDom, page: Pick<LabPage, 'description'>, preset: Preset | undefined, modified: boolean): void {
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
export function mountShell(root: HTMLElement, pages: PageEntry[]): void {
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
  // The status line: the shell's findings about the link (until the page rewrites the URL), the
  // page state's (bad URL values: until the user changes a control) and the page's own report.
  let shellProblems: string[] = [];
  let linkProblems: string[] = [];
  let pageMessages: string[] = [];
  const show = () => {
    const messages = [...new Set([...shellProblems, ...linkProblems, ...pageMessages])];
    dom.status.replaceChildren(...messages.map((m) => el('div', 'lab-status-error', m)));
    dom.status.classList.toggle('has-errors', messages.length > 0);
  };
  // A control the user changed is the link's values left behind: its problems go (the page's own stay).
  const userChanged = (e: Event) => {
    if (!linkProblems.length || !(e.target instanceof HTMLElement)) return;
    pageMessages = pageMessages.filter((m) => !linkProblems.includes(m));
    linkProblems = [];
    show();
  };
  dom.panel.addEventListener('change', userChanged);

  const clear = () => {
    unmount?.();
    unmount = null;
    releaseSpare();
    current = null;
    dom.viewport.replaceChildren();
    dom.panel.replaceChildren();
    shellProblems = [];
    linkProblems = [];
    pageMessages = [];
    show();
  };

  const setActive = (page: PageMeta | null) => {
    for (const [pid, a] of tabs) {
      a.classList.toggle('active', pid === page?.id);
      if (pid === page?.id) a.setAttribute('aria-current', 'page');
      else a.removeAttribute('aria-current');
    }
    if (page) tabs.get(page.id)?.scrollIntoView({ block: 'nearest', inline: 'nearest' });
  };

  /** An address that names no page: said in words, with every page to go to; nothing is mounted. */
  const notFound = (problem: string) => {
    setActive(null);
    dom.title.textContent = NO_PAGE.title;
    dom.presetSelect.replaceChildren();
    dom.presetSelect.disabled = true;
    describe(dom, NO_PAGE, undefined, false);
    shellProblems = [problem];
    show();
    unmount = showNotFound(dom.viewport, pages, problem);
  };

  // Each navigation's number: a page whose code arrives after the user went on is not mounted.
  let navigation = 0;
  const mount = () => {
    const { id, query, undecodable } = parseHash();
    clear();
    const seq = ++navigation;
    if (undecodable !== undefined) return notFound(`The address "#/${shownAddress(undecodable)}" does not decode (a broken %-escape), so it names no page.`);
    const entry = id ? pages.find((p) => p.id === id) : pages[0];
    if (!entry) return pages.length ? notFound(`No page "${shownAddress(id)}" in this lab (pages: ${pages.map((p) => p.id).join(', ')}).`) : undefined;
    setActive(entry);
    dom.title.textContent = entry.title;
    dom.notes.hidden = true;
    dom.presetSelect.disabled = true;
    describe(dom, entry, undefined, false);
    unmount = loadPage(dom.viewport, entry, (page) => seq === navigation && start(page, query), (problem) => {
      if (seq !== navigation) return;
      pageMessages = [problem];
      show();
    });
  };

  /** The page's code is here: its demos, its state from the link, and its mount. */
  const start = (page: LabPage, query: URLSearchParams) => {
    const link = resolveDemoLink(query, page.presets ?? []);
    shellProblems = link.problems;
    current = { page, preset: link.preset };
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
      report(messages) {
        pageMessages = messages;
        show();
      },
      linkProblems(messages) {
        linkProblems = [...linkProblems, ...messages];
        show();
      },
    };
    try {
      unmount = page.mount(ctx);
    } catch (e) {
      ctx.report([`${page.title} failed to start: ${(e as Error).message}`]);
    }
    show();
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
