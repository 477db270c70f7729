// The layout that makes a TSL Fn a named function in the generated WGSL/GLSL (slLambert, …), as
// its GLSL sibling is one: a shader that calls it twice holds one copy, and a reader of the
// generated code finds the library's names.
type Input = readonly [name: string, type: string];

export const layout = (name: string, type: string, ...inputs: Input[]) => ({ name, type, inputs: inputs.map(([n, t]) => ({ name: n, type: t })) });
