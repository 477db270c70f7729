import { fract, step } from '../vec3';

/** Twin of slPulse (src/glsl/aa/pulse.glsl): 1 where fract(x) < w (the lecture's stripe test). */
export const pulse = (x: number, w: number): number => 1 - step(w, fract(x));

/** Twin of slPulseCentre (src/glsl/aa/pulseCentre.glsl): offset of x from the centre of its pulse, in [-0.5, 0.5). */
export const pulseCentre = (x: number, w: number): number => fract(x - 0.5 * w + 0.5) - 0.5;
