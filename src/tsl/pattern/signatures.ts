import type { SlType } from '../aa/fnLayout';

// Every pattern has the same four signatures (so selecting one is only naming it), as in src/glsl/pattern.
export const POINT_INPUTS: Record<string, SlType> = { uv: 'vec2', f: 'float', w: 'float' };
export const BLUR_INPUTS: Record<string, SlType> = { uv: 'vec2', f: 'float', w: 'float', blur: 'float' };
export const FILTERED_INPUTS: Record<string, SlType> = { uv: 'vec2', dx: 'vec2', dy: 'vec2', f: 'float', w: 'float' };
