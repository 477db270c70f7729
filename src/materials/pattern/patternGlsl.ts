import { writtenOut } from '../glslChunks';
import { AA_SOURCES, PATTERN_SOURCES } from '../glslSources';

// The pattern library as plain strings, for a shader that cannot use three's #include: written
// out from the chunks (so in dependency order by construction, each function once). With
// three, `#include <sl_stripesBox>` after registerShadingLabChunks() is all it takes.
// Each is a pure call with no arguments, so that a bundle without it drops the work.

/** The ground truth's and the error overlay's helpers: the exact plane footprint, the colour error. */
const GROUND_TRUTH = ['planeUv', 'colorError'];
const aa = () => Object.keys(AA_SOURCES).filter((n) => !GROUND_TRUTH.includes(n));

/** The anti-aliasing primitives. */
export const AA_GLSL = /* @__PURE__ */ (() => writtenOut(aa()))();
/** Everything a pattern shader needs: every pattern in every mode, and the primitives. */
export const PATTERN_GLSL = /* @__PURE__ */ (() => writtenOut([...aa(), ...Object.keys(PATTERN_SOURCES)]))();
/** slPlaneUv and slColorError. */
export const GROUND_TRUTH_GLSL = /* @__PURE__ */ (() => writtenOut(GROUND_TRUTH))();
