// The parameter and return types of the TSL functions under test, in order (as their layouts
// and GLSL siblings declare them): what the page unpacks per pixel and the test packs. Data only.
export type ArgType = 'float' | 'int' | 'vec2' | 'vec3' | 'mat4';
export interface Signature {
  inputs: ArgType[];
  output: 'float' | 'vec2' | 'vec3';
}

const P: Signature = { inputs: ['vec2', 'float', 'float'], output: 'float' };
const B: Signature = { inputs: ['vec2', 'float', 'float', 'float'], output: 'float' };
const FB: Signature = { inputs: ['vec2', 'vec2', 'vec2', 'float', 'float'], output: 'float' };
const f = (n: number): Signature => ({ inputs: Array<ArgType>(n).fill('float'), output: 'float' });
const family = (name: string) => ({ [`sl${name}`]: P, [`sl${name}Blur`]: B, [`sl${name}Fwidth`]: FB, [`sl${name}Box`]: FB });

export const SIGNATURES: Record<string, Signature> = {
  slPulse: f(2),
  slPulseCentre: f(2),
  slPulseSmooth: f(3),
  slFwidthEdge: f(2),
  slTrapezoidCdf: f(3),
  slPulseIntegral1: f(2),
  slPulseIntegral2: f(2),
  slPulseBox: f(4),
  slPulseBoxHalfWidth: f(3),
  slAsinPositive: f(1),
  slDiscSegment: f(2),
  slDiscQuadrant: f(5),
  slDiscBox: { inputs: ['vec2', 'vec2', 'float'], output: 'float' },
  slSupersampleOffset: { inputs: ['vec2', 'vec2', 'int', 'int', 'int'], output: 'vec2' },
  slPlaneUv: { inputs: ['vec2', 'vec2', 'mat4', 'vec2'], output: 'vec2' },
  slColorError: { inputs: ['vec3', 'vec3'], output: 'float' },
  ...family('Stripes'),
  ...family('Checker'),
  ...family('Grid'),
  ...family('Dots'),
  ...family('Rings'),
  slCheckerCombine: f(2),
  slGridCombine: f(2),
  slDiscSmooth: f(3),
  slRingsCoord: { inputs: ['vec2', 'float'], output: 'float' },
  slRadialDirection: { inputs: ['vec2'], output: 'vec2' },
  slMipLevelFromGradients: { inputs: ['vec2', 'vec2', 'vec2'], output: 'float' },
  slLevelColor: { inputs: ['float'], output: 'vec3' },
  slDisplaceByHeight: { inputs: ['vec3', 'vec3', 'float', 'float'], output: 'vec3' },
};

/** Scalars a type takes per pixel (a mat4 is one matrix for the whole grid, not per pixel). */
export const scalarsOf = (t: ArgType): number => ({ float: 1, int: 1, vec2: 2, vec3: 3, mat4: 0 })[t];
