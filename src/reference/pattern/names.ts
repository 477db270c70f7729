// The one list of patterns and anti-aliasing modes: the twins cover each (coverage.ts), the
// schema offers them (src/params/pattern.ts), the shaders are generated from them
// (src/materials/pattern/patternChunk.ts), and pattern `p` is the GLSL family slP, slPBlur,
// slPFwidth, slPBox (src/glsl/pattern, checked by test/unit/glslLibrary.test.ts).
export const PATTERN_NAMES = ['stripes', 'checker', 'grid', 'dots', 'rings'] as const;
export const ANTIALIAS_MODES = ['none', 'blur', 'fwidth', 'box', 'supersample'] as const;

export type PatternName = (typeof PATTERN_NAMES)[number];
export type AntialiasMode = (typeof ANTIALIAS_MODES)[number];
