import type { ExerciseView, TargetSpec, TextureName, Triple, UniformValue } from './format';
import { reference } from './validateTarget';

/** A target for one view: every `{"uniform": name}` replaced by that uniform's value there. */
export interface ResolvedTarget {
  material: TargetSpec['material'];
  /** The material's options; a texture is still `{texture: name}` (the grader has the textures). */
  options: Record<string, unknown>;
  ambientLight?: Triple;
}

function resolveValue(v: unknown, view: ExerciseView): unknown {
  const ref = reference(v);
  if (ref && 'uniform' in ref) return copy(view.uniforms[ref.uniform]);
  if (Array.isArray(v)) return v.map((x) => resolveValue(x, view));
  if (typeof v === 'object' && v !== null && !ref) return Object.fromEntries(Object.entries(v).map(([k, x]) => [k, resolveValue(x, view)]));
  return v;
}

const copy = (u: UniformValue): unknown => (typeof u === 'number' ? u : Array.isArray(u) ? [...u] : { texture: (u as { texture: TextureName }).texture });

export function resolveTarget(spec: TargetSpec, view: ExerciseView): ResolvedTarget {
  const out: ResolvedTarget = { material: spec.material, options: resolveValue(spec.options, view) as Record<string, unknown> };
  if (spec.ambientLight) out.ambientLight = resolveValue(spec.ambientLight, view) as Triple;
  return out;
}
