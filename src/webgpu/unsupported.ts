// The options of PhongModelMaterial that PhongModelNodeMaterial accepts (the same schema) but does
// not draw yet; each says so once, in words, rather than drawing something else in silence.
import type { ParamValue } from '../params/schema';

const NOT_YET: Record<string, (v: ParamValue) => boolean> = {
  shading: (v) => v === 'vertex',
  debugView: (v) => v !== 'none',
  fixedLights: (v) => Array.isArray(v) && v.length > 0,
};
const warned = new Set<string>();

export function warnUnsupported(name: string, value: ParamValue): void {
  if (!NOT_YET[name]?.(value) || warned.has(name)) return;
  warned.add(name);
  console.warn(`shading-lab: PhongModelNodeMaterial does not draw ${name}: ${JSON.stringify(value)} yet (docs/webgpu.md); it is kept, and drawn as the default.`);
}
