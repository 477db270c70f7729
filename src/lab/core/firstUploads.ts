import type { Material, Texture, WebGLRenderer } from 'three';
import { materialsOf, nextTask, type Draw, type PassState } from './passDraws';

/** The textures a material draws with: its own texture properties and its uniforms' (a ShaderMaterial's). */
function texturesOf(m: Material, into: Set<Texture>): void {
  const found = (v: unknown) => {
    if ((v as Texture | null)?.isTexture) into.add(v as Texture);
  };
  for (const v of Object.values(m)) found(v);
  const uniforms = (m as Material & { uniforms?: Record<string, { value?: unknown }> }).uniforms;
  for (const u of Object.values(uniforms ?? {})) (Array.isArray(u?.value) ? u.value : [u?.value]).forEach(found);
}

/**
 * Each texture's first upload in its own task (initTexture, then finish): a big image, or one
 * that makes mipmaps, is paid alone and not inside a draw.
 */
export async function uploadEach(renderer: WebGLRenderer, draws: Draw[], state: PassState): Promise<void> {
  const textures = new Set<Texture>();
  for (const d of draws) for (const [o, m] of d.items) if (d.shown.has(o)) for (const x of materialsOf(m)) texturesOf(x, textures);
  // What three uploads at the next use: a version the GPU does not have yet (three's own test).
  const fresh = [...textures].filter((t) => !t.isRenderTargetTexture && t.version > 0 && (renderer.properties.get(t) as { __version?: number }).__version !== t.version);
  Object.assign(state, { phase: 'textures', ready: 0, total: fresh.length });
  for (const t of fresh) {
    if (state.cancelled) return;
    renderer.initTexture(t);
    renderer.getContext().finish();
    state.ready++;
    await nextTask();
  }
}

