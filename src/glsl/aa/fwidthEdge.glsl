// slFwidthEdge — the half-width of a transition one pixel wide, from the screen derivatives (dx, dy) of a
// continuous coordinate: 0.5 * (|dx| + |dy|), i.e. fwidth/2 — of the coordinate, not of fract(),
// which jumps. Capped at half a period, the widest transition a period holds. It deliberately
// does nothing more: no fade to the mean under minification ('box' does that).
// Twin: fwidthEdge in src/reference/aa/fwidthEdge.ts
#ifndef SL_FNC_FWIDTHEDGE
#define SL_FNC_FWIDTHEDGE
float slFwidthEdge(float dx, float dy) {
  return min(0.5 * (abs(dx) + abs(dy)), 0.5);
}
#endif
