import type { Node } from 'three/webgpu';

/** The GLSL types our library's functions take and return. */
export type SlType = 'float' | 'int' | 'vec2' | 'vec3' | 'vec4' | 'mat4';

/** A TSL node of one of those types: what a layout Fn receives for each argument. */
export type F = Node<'float'>;
export type I = Node<'int'>;
export type V2 = Node<'vec2'>;
export type V3 = Node<'vec3'>;
export type M4 = Node<'mat4'>;

/**
 * The layout of one of our TSL functions: its GLSL sibling's name, return type and
 * parameters in order. With a layout, TSL emits one real function in the shader (called,
 * not inlined at every use), named as in src/glsl, so a generated shader reads like ours.
 */
export function fnLayout(name: string, type: SlType, inputs: Record<string, SlType>) {
  return { name, type, inputs: Object.entries(inputs).map(([n, t]) => ({ name: n, type: t })) };
}
