// The node types the library's functions take, as three's TSL typings name them.
import type { Node } from 'three/webgpu';

export type Float = Node<'float'>;
export type Vec3 = Node<'vec3'>;
export type Vec4 = Node<'vec4'>;
export type Mat3 = Node<'mat3'>;
export type Mat4 = Node<'mat4'>;
/** A float input: a node or a number. */
export type FloatIn = Float | number;
