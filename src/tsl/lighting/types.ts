// The node types the library's functions take, as three's TSL typings name them.
import type { Node } from 'three/webgpu';
import { int } from 'three/tsl';

export type Float = Node<'float'>;
export type Vec3 = Node<'vec3'>;
export type Vec4 = Node<'vec4'>;
export type Mat3 = Node<'mat3'>;
export type Mat4 = Node<'mat4'>;
/** A float input: a node or a number. */
export type FloatIn = Float | number;
export type Int = Node<'int'>;
/** An int input: a node or a number. */
export type IntIn = Int | number;
/** An int input as a node (a number becomes a constant). */
export const intNode = (i: IntIn): Int => (typeof i === 'number' ? int(i) : int(i as never)) as Int;
