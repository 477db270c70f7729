// The lighting options of the WebGL classes that our node classes accept (the same schemas) but do
// not draw yet; each says so once, in words, rather than drawing something else in silence.
import type { ParamValue } from '../params/schema';

const NOT_YET: Record<string, (v: ParamValue) => boolean> = {
  debugView: (v) => v !== 'none',
};
const warned = new Set<string>();

export function warnUnsupported(name: string, value: ParamValue, owner = 'PhongModelNodeMaterial'): void {
  const key = `${owner}.${name}`;
  if (!NOT_YET[name]?.(value) || warned.has(key)) return;
  warned.add(key);
  const shown = Array.isArray(value) ? `${value.length} of them` : JSON.stringify(value);
  console.warn(`shading-lab: ${owner} does not draw ${name} (${shown}) yet (docs/webgpu.md); the option is kept, the default is drawn.`);
}

/** Gouraud is the classic model's: brdf 'three' with shading 'vertex' is drawn per fragment. */
export function warnUnsupportedCombination(params: Record<string, ParamValue>): void {
  if (params.shading !== 'vertex' || params.brdf !== 'three' || warned.has('shading+brdf')) return;
  warned.add('shading+brdf');
  console.warn("shading-lab: PhongModelNodeMaterial draws shading 'vertex' with brdf 'classic' only yet (docs/webgpu.md); brdf 'three' is drawn per fragment.");
}
