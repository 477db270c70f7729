import type { PageMeta } from '../../core/page';

/** What the navigation shows of this page before its code (index.ts, a chunk of its own) is loaded. */
export const meta: PageMeta = {
  id: 'branches',
  title: 'Branches',
  order: 7,
  description: "Thinking about shaders: the same little program runs over many pixels in lock-step, so where neighbours disagree about an if, they run both paths. if (x > .5) { big } else { small } against the same picture from built-ins (step, mix), and against a condition on a uniform, with each way's measured cost. On SwiftShader, a CPU that runs pixels in groups, both paths cost wherever a group disagrees.",
};
