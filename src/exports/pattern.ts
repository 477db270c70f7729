// Procedural patterns that stay anti-aliased when magnified and when minified (issue 3).
export { PatternMaterial, type PatternOptions, type PatternName, type AntialiasMode } from '../materials/PatternMaterial';
export { PatternGroundTruthMaterial } from '../materials/pattern/PatternGroundTruthMaterial';
export { PATTERN_SCHEMA, GROUND_TRUTH_SCHEMA } from '../params/pattern';
/** GLSL sources: every function file by name (the chunks sl_<name>), and the library written out as strings. */
export { AA_SOURCES, PATTERN_SOURCES } from '../materials/glslSources';
export { PATTERN_GLSL, AA_GLSL, GROUND_TRUTH_GLSL } from '../materials/pattern/patternGlsl';
/** `slPatternCoverage(uv, dx, dy)` for the pattern/mode selected by SL_PATTERN_* / SL_AA_* defines. */
export { PATTERN_COVERAGE_GLSL, patternDefine, modeDefine, PATTERNS, MODES } from '../materials/pattern/patternChunk';
