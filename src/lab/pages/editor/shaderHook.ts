import type { Material } from 'three';
import { expandShadingLabChunks } from '../../../index';
import { GUARD_CHECK, guardedText } from './guardCheck';
import type { Stage } from './state';

export interface ShaderOverride {
  /** The material's own source of a stage, with the library's chunks written out: what the user edits. */
  base(stage: Stage): string;
  /** Use `text` for that stage from the next compile on; null (or the base itself) goes back to the library's. */
  set(stage: Stage, text: string | null): void;
  detach(): void;
}

/**
 * Edits a library material's shaders through three's supported hooks, never by writing
 * material.fragmentShader (which LitMaterial regenerates): onBeforeCompile swaps the edited
 * text in while three builds the program, and customProgramCacheKey makes each edit its
 * own program, so going back to an edit compiled before costs nothing (the key holds the
 * edited text itself: a hash could make two edits share a program). An edit is applied
 * only to the source it was made from: if the material regenerates its shader (another light
 * count, another option), three compiles the material's own. Whichever it is goes through
 * the loop guard (guardCheck.ts).
 */
export function attachShaderOverride(material: Material & { vertexShader: string; fragmentShader: string }): ShaderOverride {
  const own = { onBeforeCompile: material.onBeforeCompile, customProgramCacheKey: material.customProgramCacheKey };
  const edits: Record<Stage, { from: string; text: string } | null> = { vertex: null, fragment: null };
  const base = (stage: Stage) => expandShadingLabChunks(stage === 'vertex' ? material.vertexShader : material.fragmentShader);
  const key = (stage: Stage) => edits[stage]?.text ?? '';

  material.onBeforeCompile = (shader, renderer) => {
    // Both stages guarded, edited or not: the check reads a flag the vertex stage hands on.
    for (const stage of ['vertex', 'fragment'] as const) {
      const edit = edits[stage];
      const field = stage === 'vertex' ? 'vertexShader' : 'fragmentShader';
      const own = expandShadingLabChunks(shader[field]);
      shader[field] = guardedText(edit && own === edit.from ? edit.text : own, stage);
    }
    shader.uniforms.slGuardCheck = GUARD_CHECK;
    // then the material's own hook, on the text as edited (a lit material writes its sRGB output there)
    own.onBeforeCompile.call(material, shader, renderer);
  };
  material.customProgramCacheKey = () => `${own.customProgramCacheKey.call(material)}|sl-editor|${key('vertex')}|${key('fragment')}`;

  return {
    base,
    set(stage, text) {
      const from = base(stage);
      edits[stage] = text === null || text === from ? null : { from, text };
      material.needsUpdate = true;
    },
    detach() {
      material.onBeforeCompile = own.onBeforeCompile;
      material.customProgramCacheKey = own.customProgramCacheKey;
      material.needsUpdate = true;
    },
  };
}
