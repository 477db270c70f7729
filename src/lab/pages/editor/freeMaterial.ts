import { ShaderMaterial, UniformsLib, UniformsUtils, type IUniform } from 'three';
import { GUARD_CHECK, guardedText } from './guardCheck';
import type { Stage } from './state';

/** Names of the uniforms three fills when `lights` is true (UniformsLib.lights). */
export const THREE_LIGHT_UNIFORMS: ReadonlySet<string> = new Set(Object.keys(UniformsLib.lights));

export interface FreeMaterial {
  material: ShaderMaterial;
  /** The user's text of each stage (what the editor holds, without the #line numbering). */
  text: Record<Stage, string>;
  setText(stage: Stage, text: string): void;
  /** lights: true with UniformsLib.lights merged in, or neither. A program change. */
  setLights(on: boolean): void;
}

/**
 * The user's own THREE.ShaderMaterial. Its uniforms object stays the same object for the
 * material's life: three reads the uniforms through it, so a control that writes a value
 * in it updates the picture without a new program.
 */
export function createFreeMaterial(vertex: string, fragment: string, lights: boolean): FreeMaterial {
  const material = new ShaderMaterial({ uniforms: { slGuardCheck: GUARD_CHECK } });
  material.name = 'Your ShaderMaterial';
  const text: Record<Stage, string> = { vertex: '', fragment: '' };
  const free: FreeMaterial = {
    material,
    text,
    setText(stage, value) {
      text[stage] = value;
      // Guarded, and numbered so that the driver counts the user's lines (three prepends its prefix).
      if (stage === 'vertex') material.vertexShader = guardedText(value, 'vertex');
      else material.fragmentShader = guardedText(value, 'fragment');
      material.needsUpdate = true;
    },
    setLights(on) {
      const u: Record<string, IUniform> = material.uniforms;
      if (on) {
        const lit: Record<string, IUniform> = UniformsUtils.clone(UniformsLib.lights);
        for (const k of Object.keys(lit)) if (!(k in u)) u[k] = lit[k];
      } else for (const k of THREE_LIGHT_UNIFORMS) delete u[k];
      material.lights = on;
      material.needsUpdate = true;
    },
  };
  free.setText('vertex', vertex);
  free.setText('fragment', fragment);
  free.setLights(lights);
  return free;
}
