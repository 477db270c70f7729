import type { ShaderMaterial } from 'three';
import type { Sources } from './compiler';
import { createFreeMaterial, THREE_LIGHT_UNIFORMS, type FreeMaterial } from './freeMaterial';
import { attachShaderOverride } from './shaderHook';
import { LIBRARY } from './sources';
import { LIBRARY_MATERIALS } from './state';
import { freeTemplate } from './template';

/** What the page's shaders are edited into: a library material (through its hook) or the user's own. */
export interface ShaderTarget {
  material: ShaderMaterial;
  /** Where editing starts, what Reset goes back to and what URL edits are made against. */
  originals(): Sources;
  apply(s: Sources): void;
  /** Uniforms the user's controls must leave alone: the material's own and three's. */
  reserved: ReadonlySet<string>;
  /** Free mode only: the material's lights switch. */
  free: FreeMaterial | null;
  dispose(): void;
}

// Uniforms three declares in every ShaderMaterial's prefix.
const THREE_BUILTINS = ['modelMatrix', 'modelViewMatrix', 'projectionMatrix', 'viewMatrix', 'normalMatrix', 'cameraPosition', 'isOrthographic'];

export function libraryTarget(name: (typeof LIBRARY_MATERIALS)[number]): ShaderTarget {
  const material = LIBRARY[name]();
  const hook = attachShaderOverride(material);
  return {
    material,
    originals: () => ({ vertex: hook.base('vertex'), fragment: hook.base('fragment') }),
    apply(s) {
      hook.set('vertex', s.vertex);
      hook.set('fragment', s.fragment);
    },
    reserved: new Set([...Object.keys(material.uniforms), ...THREE_BUILTINS]),
    free: null,
    dispose() {
      hook.detach();
      material.dispose();
    },
  };
}

export function freeTarget(lights: boolean): ShaderTarget {
  const start = freeTemplate(lights);
  const free = createFreeMaterial(start.vertex, start.fragment, lights);
  return {
    material: free.material,
    originals: () => freeTemplate(free.material.lights),
    apply(s) {
      if (s.vertex !== free.text.vertex) free.setText('vertex', s.vertex);
      if (s.fragment !== free.text.fragment) free.setText('fragment', s.fragment);
    },
    reserved: new Set([...THREE_LIGHT_UNIFORMS, ...THREE_BUILTINS]),
    free,
    dispose: () => free.material.dispose(),
  };
}
