import type { ClaimRect, Preset } from '../../core/page';

const WHOLE: ClaimRect = [0, 0, 1, 1];
const LEFT: ClaimRect = [0, 0, 0.45, 1];
const RIGHT: ClaimRect = [0.55, 0, 1, 1];

/** The lecture's "Thinking About Shaders", "Use Built-Ins, not Conditionals" and "…not Expressions". */
export const presets: Preset[] = [
  {
    id: 'if-else',
    title: 'if (x > .5) { big } else { small }',
    description:
      "Left of the middle the small path, right of it the big one. Pixels run in lock-step groups: where a group straddles the edge it runs both. The table beside the picture measures what each way costs.",
    state: { variant: 'if on a pixel value', condition: 'halves' },
    // The two halves are the two paths: they must look different.
    claim: { kind: 'regionsDiffer', a: LEFT, b: { rect: RIGHT, mirror: true }, rmse: 30 },
  },
  {
    id: 'built-ins',
    title: 'Use built-ins, not conditionals',
    description: 'mix(small, big, step(.5, x)) draws the same picture as the if, with no branch: both paths are computed for every pixel, which is what a lock-step group pays anyway where its pixels disagree.',
    state: { variant: 'built-ins (step, mix)', condition: 'halves' },
    // The same picture as the if/else, pixel for pixel (compared within this demo, so the canvas is the same size).
    claim: { kind: 'regionsMatch', a: WHOLE, b: { rect: WHOLE, with: { variant: 'if on a pixel value' } }, rmse: 0 },
  },
  {
    id: 'divergent',
    title: 'A branch every pixel disagrees on',
    description: 'x alternates from one pixel to the next, so every group of pixels run together holds both cases and runs both paths: compare its cost with the halves in the table.',
    state: { variant: 'if on a pixel value', condition: 'every other pixel' },
    // Half the pixels are the big path, half the small: the same mean as the halves version, finely mixed.
    claim: { kind: 'regionsDiffer', a: WHOLE, b: { rect: WHOLE, with: { condition: 'halves' } }, rmse: 20 },
  },
  {
    id: 'uniform',
    title: 'A branch on a uniform',
    description: "The condition is a uniform, the same for every pixel: every group agrees and runs one path only. Big everywhere costs what the big path costs — not both.",
    state: { variant: 'if on a uniform', big: 'true' },
    // Every pixel took the big path: the right half is the if/else's right half, the left half is not its small path.
    claim: {
      kind: 'all',
      of: [
        { kind: 'regionsMatch', a: RIGHT, b: { rect: RIGHT, with: { variant: 'if on a pixel value' } }, rmse: 0 },
        { kind: 'regionsDiffer', a: LEFT, b: { rect: LEFT, with: { variant: 'if on a pixel value' } }, rmse: 30 },
      ],
    },
  },
];
