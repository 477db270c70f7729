import pulse from '../../glsl/aa/pulse.glsl?raw';
import pulseSmooth from '../../glsl/aa/pulseSmooth.glsl?raw';
import fwidthEdge from '../../glsl/aa/fwidthEdge.glsl?raw';
import trapezoidCdf from '../../glsl/aa/trapezoidCdf.glsl?raw';
import pulseIntegral from '../../glsl/aa/pulseIntegral.glsl?raw';
import pulseBox from '../../glsl/aa/pulseBox.glsl?raw';
import pulseBoxRms from '../../glsl/aa/pulseBoxRms.glsl?raw';
import discBox from '../../glsl/aa/discBox.glsl?raw';
import supersample from '../../glsl/aa/supersample.glsl?raw';
import planeUv from '../../glsl/aa/planeUv.glsl?raw';
import colorError from '../../glsl/aa/colorError.glsl?raw';
import stripes from '../../glsl/pattern/stripes.glsl?raw';
import checker from '../../glsl/pattern/checker.glsl?raw';
import grid from '../../glsl/pattern/grid.glsl?raw';
import dots from '../../glsl/pattern/dots.glsl?raw';
import rings from '../../glsl/pattern/rings.glsl?raw';

/** Each GLSL function file by name, for users who compose their own shaders. */
export const AA_SOURCES = { pulse, pulseSmooth, fwidthEdge, trapezoidCdf, pulseIntegral, pulseBox, pulseBoxRms, discBox, supersample, planeUv, colorError } as const;
export const PATTERN_SOURCES = { stripes, checker, grid, dots, rings } as const;

/** The anti-aliasing primitives, in dependency order (patterns need them first). */
export const AA_GLSL = [pulse, pulseSmooth, fwidthEdge, trapezoidCdf, pulseIntegral, pulseBox, pulseBoxRms, discBox, supersample].join('\n');
/** Everything a pattern shader needs: AA_GLSL then every pattern in every mode. */
export const PATTERN_GLSL = [AA_GLSL, stripes, checker, grid, dots, rings].join('\n');
/** The ground truth's and the error overlay's helpers (exact plane footprint, colour error). */
export const GROUND_TRUTH_GLSL = [planeUv, colorError].join('\n');
