import type { PageMeta } from '../../core/page';

/** What the navigation shows of this page before its code (index.ts, a chunk of its own) is loaded. */
export const meta: PageMeta = {
  id: 'editor',
  title: 'Shader editor',
  order: 9,
  description: 'Edit the library’s GLSL live, or write your own THREE.ShaderMaterial from the lecture’s template: errors show at their line, uniforms become controls, and the result exports as a module.',
};
