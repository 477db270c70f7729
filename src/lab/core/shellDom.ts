import { button, el } from './dom';

export interface ShellDom {
  nav: HTMLElement;
  presetSelect: HTMLSelectElement;
  title: HTMLHeadingElement;
  /** The demo's title (or nothing) and its text, in one paragraph; the "(modified)" mark on the title's line. */
  description: { demo: HTMLElement; modified: HTMLElement; text: HTMLElement };
  backToDemo: HTMLButtonElement;
  /** The link to the course's notes on the page (hidden when it has none). */
  notes: HTMLAnchorElement;
  viewport: HTMLElement;
  panel: HTMLElement;
  status: HTMLElement;
}

/** The descriptions clamped on narrow screens get a "more" button, shown only while text is cut off. */
function expandableIntro(intro: HTMLElement, paragraph: HTMLElement): HTMLButtonElement {
  const more = button('lab-more', 'more', () => {
    const open = intro.classList.toggle('expanded');
    more.textContent = open ? 'less' : 'more';
    more.setAttribute('aria-expanded', String(open));
  });
  more.setAttribute('aria-expanded', 'false');
  const check = () => {
    const clamped = !intro.classList.contains('expanded') && paragraph.scrollHeight > paragraph.clientHeight + 1;
    more.hidden = !clamped && !intro.classList.contains('expanded');
  };
  new ResizeObserver(check).observe(paragraph);
  new MutationObserver(check).observe(paragraph, { childList: true, subtree: true, characterData: true });
  return more;
}

/** A horizontally scrolling nav says so: a fade and an arrow on the side where tabs are hidden. */
function scrollHints(wrap: HTMLElement, nav: HTMLElement): void {
  const update = () => {
    wrap.classList.toggle('more-left', nav.scrollLeft > 1);
    wrap.classList.toggle('more-right', nav.scrollLeft + nav.clientWidth < nav.scrollWidth - 1);
  };
  nav.addEventListener('scroll', update, { passive: true });
  new ResizeObserver(update).observe(nav);
  new MutationObserver(update).observe(nav, { childList: true });
}

/** The panel folds away on narrow screens (a button above it); on wide ones it is always shown. */
function panelToggle(root: HTMLElement, panel: HTMLElement): HTMLButtonElement {
  const toggle = button('lab-panel-toggle', '', () => set(!root.classList.contains('panel-collapsed')));
  toggle.setAttribute('aria-controls', panel.id);
  const set = (collapsed: boolean) => {
    root.classList.toggle('panel-collapsed', collapsed);
    toggle.setAttribute('aria-expanded', String(!collapsed));
    toggle.textContent = collapsed ? 'Show controls ▴' : 'Hide controls ▾';
  };
  set(true);
  return toggle;
}

/**
 * The lab's frame: a skip link, the navigation between pages, the demo menu, the page's
 * title and description (with the demo's "(modified)" mark and a way back to it), the stage
 * the page draws in, the control panel and the status line where problems are reported.
 */
export function buildShell(root: HTMLElement, onBackToDemo: () => void): ShellDom {
  root.className = 'lab';
  const skip = el('a', 'lab-skip', 'Skip to controls');
  skip.href = '#lab-panel';
  skip.addEventListener('click', (e) => {
    e.preventDefault(); // the hash is the route: move focus instead of navigating
    panel.querySelector<HTMLElement>('button, input, select, textarea, [tabindex]')?.focus();
  });
  const header = el('header', 'lab-header');
  const brand = el('a', 'lab-brand');
  brand.href = '#/';
  brand.setAttribute('aria-label', 'shading-lab: first page');
  brand.append(el('span', 'lab-logo'), el('span', 'lab-brand-name', 'shading-lab'));
  const navWrap = el('div', 'lab-nav-wrap');
  const nav = el('nav', 'lab-nav');
  nav.setAttribute('aria-label', 'Pages');
  navWrap.append(nav);
  scrollHints(navWrap, nav);
  const presetLabel = el('label', 'lab-preset');
  presetLabel.append(el('span', undefined, 'Demo'));
  const presetSelect = el('select');
  presetLabel.append(presetSelect);
  header.append(brand, navWrap, presetLabel);

  const main = el('div', 'lab-main');
  const stage = el('main', 'lab-stage');
  const intro = el('div', 'lab-intro');
  const title = el('h1');
  const paragraph = el('p');
  const demo = el('strong', 'lab-demo-title');
  const modified = el('span', 'lab-modified');
  const text = el('span');
  paragraph.append(demo, text);
  // The "(modified)" mark and "Back to demo" sit on the title's line: the picture keeps its size when they appear.
  const backToDemo = button('lab-back-to-demo', 'Back to demo', onBackToDemo);
  const notes = el('a', 'lab-notes', 'Notes');
  notes.target = '_blank';
  notes.rel = 'noopener';
  const titleRow = el('div', 'lab-intro-title');
  titleRow.append(title, notes, modified, backToDemo);
  const actions = el('div', 'lab-intro-actions');
  actions.append(expandableIntro(intro, paragraph));
  intro.append(titleRow, paragraph, actions);
  const viewport = el('div', 'lab-viewport');
  stage.append(intro, viewport);
  const panel = el('aside', 'lab-panel');
  panel.id = 'lab-panel';
  panel.setAttribute('aria-label', 'Controls');
  main.append(stage, panelToggle(root, panel), panel);
  const status = el('footer', 'lab-status');
  status.setAttribute('role', 'status');
  root.append(skip, header, main, status);
  return { nav, presetSelect, title, description: { demo, modified, text }, backToDemo, notes, viewport, panel, status };
}
