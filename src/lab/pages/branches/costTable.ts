import { verdictOf, type CostTable, type Spread } from './timing';

const x = (s: Spread) => `${s.median.toFixed(2)}× (${s.low.toFixed(2)}–${s.high.toFixed(2)})`;
const ms = (s: Spread) => `${s.median.toFixed(3)} (${s.low.toFixed(3)}–${s.high.toFixed(3)})`;

/**
 * The measured costs as a table beside the picture (text only): per way, the median over the
 * interleaved rounds with its interquartile range, and its cost relative to the big path
 * everywhere paired round by round, then the lecture's orderings, held or not.
 */
export function costTableView(host: HTMLElement) {
  const box = document.createElement('section');
  box.className = 'branches-costs';
  box.setAttribute('aria-label', 'Measured cost of each way');
  const caption = document.createElement('p');
  const table = document.createElement('table');
  const verdict = document.createElement('ul');
  verdict.className = 'branches-verdict';
  const button = document.createElement('button');
  button.type = 'button';
  button.textContent = 'Measure again';
  box.append(caption, table, verdict, button);
  host.append(box);
  const cell = (tag: 'td' | 'th', text: string) => Object.assign(document.createElement(tag), { textContent: text });
  return {
    box,
    button,
    measuring() {
      caption.textContent = 'Measuring… (each way drawn over and over, interleaved)';
      button.disabled = true;
    },
    /** The measurement did not finish (the context was lost): why, in words. */
    stopped(why: string) {
      caption.textContent = `Measuring stopped: ${why}. It starts again once the view is back.`;
      table.replaceChildren();
      verdict.replaceChildren();
      button.disabled = false;
    },
    show(t: CostTable) {
      const rounds = t.rows[0]?.samples.length ?? 0;
      caption.textContent = `Cost per ${t.size}×${t.size} draw (${t.source === 'timer query' ? 'GPU time, EXT_disjoint_timer_query_webgl2' : 'wall time to a finished frame: no GPU timer here'}): medians of ${rounds} interleaved rounds, the middle half of the rounds in brackets.`;
      const head = document.createElement('tr');
      head.append(cell('th', 'how the path is chosen'), cell('th', 'ms / draw'), cell('th', '× big path only'));
      table.replaceChildren(head, ...t.rows.map((r) => {
        const tr = document.createElement('tr');
        tr.dataset.ratio = String(r.ratio.median);
        tr.append(cell('td', r.name), cell('td', ms(r.ms)), cell('td', x(r.ratio)));
        return tr;
      }));
      verdict.replaceChildren(...verdictOf(t).map((v) => {
        const li = document.createElement('li');
        li.dataset.holds = String(v.holds);
        li.textContent = `${v.holds ? '✓' : '✗ not here:'} ${v.why}`;
        return li;
      }));
      button.disabled = false;
    },
    dispose: () => box.remove(),
  };
}
