// The patterns of src/glsl/pattern as TSL functions (same names, same twins): every pattern in
// four variants, point / Blur / Fwidth / Box, with one signature per variant.
export { slStripes, slStripesBlur, slStripesFwidth, slStripesBox } from './stripes';
export { slCheckerCombine, slChecker, slCheckerBlur, slCheckerFwidth, slCheckerBox } from './checker';
export { slGridCombine, slGrid, slGridBlur, slGridFwidth, slGridBox } from './grid';
export { slDiscSmooth, slDots, slDotsBlur, slDotsFwidth, slDotsBox } from './dots';
export { slRingsCoord, slRings, slRingsBlur, slRingsFwidth, slRingsBox } from './rings';
export { slRadialDirection } from './radialDirection';
