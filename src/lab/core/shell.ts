import type { LabPage, PageContext, Preset } from './page';

function el<K extends keyof HTMLElementTagNameMap>(tag: K, className?: string, text?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

/** Route in the hash: #/<page id>?<state>. Nothing from it is ever written as HTML. */
function parseHash(): { id: string; query: URLSearchParams } {
  const h = location.hash.replace(/^#\/?/, '');
  const [id, q] = [h.split('?')[0], h.split('?').slice(1).join('?')];
  return { id: decodeURIComponent(id), query: new URLSearchParams(q) };
}

/**
 * The lab's frame: navigation between pages, the demo (preset) menu, the stage the page
 * draws in, the control panel and the status line where problems are reported.
 */
export function mountShell(root: HTMLElement, pages: LabPage[]): void {
  root.className = 'lab';
  const header = el('header', 'lab-header');
  const brand = el('a', 'lab-brand');
  brand.href = '#/';
  brand.append(el('span', 'lab-logo'), el('span', 'lab-brand-name', 'shading-lab'));
  const nav = el('nav', 'lab-nav');
  const presetLabel = el('label', 'lab-preset');
  presetLabel.append(el('span', undefined, 'Demo'));
  const presetSelect = el('select');
  presetSelect.setAttribute('aria-label', 'Demo preset');
  presetLabel.append(presetSelect);
  header.append(brand, nav, presetLabel);

  const main = el('main', 'lab-main');
  const stage = el('section', 'lab-stage');
  const intro = el('div', 'lab-intro');
  const title = el('h1');
  const description = el('p');
  intro.append(title, description);
  const viewportHost = el('div', 'lab-viewport');
  stage.append(intro, viewportHost);
  const panel = el('aside', 'lab-panel');
  main.append(stage, panel);
  const status = el('footer', 'lab-status');
  status.setAttribute('role', 'status');
  root.append(header, main, status);

  const tabs = new Map<string, HTMLAnchorElement>();
  for (const p of pages) {
    const a = el('a', 'lab-tab', p.title);
    a.href = `#/${p.id}`;
    a.title = p.description;
    nav.append(a);
    tabs.set(p.id, a);
  }

  let unmount: (() => void) | null = null;
  let ownHash = '';
  let current: LabPage | null = null;

  const report = (messages: string[]) => {
    status.replaceChildren(...messages.map((m) => el('div', 'lab-status-error', m)));
    status.classList.toggle('has-errors', messages.length > 0);
  };

  const showPresets = (page: LabPage, query: URLSearchParams) => {
    const presets: Preset[] = page.presets ?? [];
    const none = el('option', undefined, presets.length ? 'Choose a demo…' : 'No demos');
    none.value = '';
    presetSelect.replaceChildren(none, ...presets.map((p) => Object.assign(el('option', undefined, p.title), { value: p.id, title: p.description })));
    const active = query.get('demo');
    const preset = presets.find((p) => p.id === active);
    presetSelect.value = preset ? preset.id : '';
    description.textContent = preset ? `${preset.title}: ${preset.description}` : page.description;
  };

  const mount = () => {
    const { id, query } = parseHash();
    const page = pages.find((p) => p.id === id) ?? pages[0];
    if (!page) return;
    unmount?.();
    unmount = null;
    viewportHost.replaceChildren();
    panel.replaceChildren();
    report([]);
    current = page;
    for (const [pid, a] of tabs) a.classList.toggle('active', pid === page.id);
    title.textContent = page.title;
    showPresets(page, query);
    if (id && id !== page.id) report([`No page "${id}"; showing ${page.title}.`]);
    const ctx: PageContext = {
      viewport: viewportHost,
      panel,
      query,
      setQuery(q) {
        q.delete('demo');
        const s = q.toString();
        ownHash = `#/${page.id}${s ? `?${s}` : ''}`;
        history.replaceState(null, '', ownHash);
        presetSelect.value = '';
        description.textContent = page.description;
      },
      report,
    };
    try {
      unmount = page.mount(ctx);
    } catch (e) {
      report([`${page.title} failed to start: ${(e as Error).message}`]);
    }
  };

  presetSelect.addEventListener('change', () => {
    const page = current;
    const preset = page?.presets?.find((p) => p.id === presetSelect.value);
    if (!page || !preset) return;
    const q = new URLSearchParams({ demo: preset.id, ...preset.state });
    location.hash = `#/${page.id}?${q.toString()}`;
  });
  window.addEventListener('hashchange', () => {
    if (location.hash === ownHash) return;
    mount();
  });
  mount();
}
