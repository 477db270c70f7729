// slGridCombine — the grid from the 1-D line coverages a, b of its two axes: 1 - (1-a)(1-b).
// Twin: gridCombine in src/reference/pattern/grid.ts
#ifndef SL_FNC_GRIDCOMBINE
#define SL_FNC_GRIDCOMBINE
float slGridCombine(float a, float b) {
  return 1.0 - (1.0 - a) * (1.0 - b);
}
#endif
