/** Twin of slFwidthEdge (src/glsl/aa/fwidthEdge.glsl): fwidth/2 of the continuous coordinate, capped at half a period. */
export const fwidthEdge = (dx: number, dy: number): number => Math.min(0.5 * (Math.abs(dx) + Math.abs(dy)), 0.5);
