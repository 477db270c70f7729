// The anti-aliasing primitives of src/glsl/aa as TSL functions (same names, same twins).
export { slPulse, slPulseCentre } from './pulse';
export { slPulseSmooth } from './pulseSmooth';
export { slFwidthEdge } from './fwidthEdge';
export { slTrapezoidCdf } from './trapezoidCdf';
export { slPulseIntegral1, slPulseIntegral2 } from './pulseIntegral';
export { slPulseBox } from './pulseBox';
export { slPulseBoxHalfWidth } from './pulseBoxHalfWidth';
export { slAsinPositive, slDiscSegment, slDiscQuadrant, slDiscBox } from './discBox';
export { slSupersampleOffset } from './supersample';
export { slPlaneUv } from './planeUv';
export { slColorError } from './colorError';
export { dFdxFine, dFdyFine } from './fineDerivatives';
