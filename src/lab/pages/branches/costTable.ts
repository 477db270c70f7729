import type { CostTable } from './timing';

/** The measured costs as a table under the picture (text only), relative to the big path everywhere. */
export function costTableView(host: HTMLElement) {
  const box = document.createElement('div');
  box.className = 'branches-costs';
  const caption = document.createElement('p');
  const table = document.createElement('table');
  const button = document.createElement('button');
  button.type = 'button';
  button.textContent = 'Measure again';
  box.append(caption, table, button);
  host.append(box);
  const cell = (tag: 'td' | 'th', text: string) => Object.assign(document.createElement(tag), { textContent: text });
  return {
    button,
    measuring() {
      caption.textContent = 'Measuring… (each way drawn over and over, interleaved)';
      button.disabled = true;
    },
    show(t: CostTable) {
      const big = t.rows[1]?.median ?? 1;
      caption.textContent = `Cost per ${t.size}×${t.size} draw (${t.source === 'timer query' ? 'GPU time, EXT_disjoint_timer_query_webgl2' : 'wall time to a finished frame: no GPU timer here'}; medians of ${t.rows[0]?.samples.length ?? 0} rounds).`;
      const head = document.createElement('tr');
      head.append(cell('th', 'how the path is chosen'), cell('th', 'ms / draw'), cell('th', '× big path only'));
      table.replaceChildren(head, ...t.rows.map((r) => {
        const tr = document.createElement('tr');
        tr.append(cell('td', r.name), cell('td', r.median.toFixed(3)), cell('td', `${(r.median / big).toFixed(2)}×`));
        return tr;
      }));
      button.disabled = false;
    },
    dispose: () => box.remove(),
  };
}
