// The coverage of color1 for a pattern in an anti-aliasing mode, composed from src/tsl (the
// TSL siblings of the GLSL library): PatternMaterial's slPatternCoverage, as a node. Every
// pattern has the same four signatures, so selecting one is only naming it.
import { float, int, Loop } from 'three/tsl';
import { dFdxFine, dFdyFine } from '../../tsl/aa/fineDerivatives';
import type { Node } from 'three/webgpu';
import { slSupersampleOffset } from '../../tsl/aa/supersample';
import * as tsl from '../../tsl/pattern/index';
import type { AntialiasMode, PatternName } from '../../reference/pattern/names';

type F = Node<'float'>;
type V2 = Node<'vec2'>;
type Point = (uv: V2, f: F, w: F) => F;
type Blur = (uv: V2, f: F, w: F, blur: F) => F;
type Filtered = (uv: V2, dx: V2, dy: V2, f: F, w: F) => F;

/** The uniforms the coverage reads (the material's options). */
export interface PatternUniforms {
  frequency: F;
  width: F;
  blur: F;
  samples: Node<'int'>;
}

const fnName = (p: string, suffix: string) => `sl${p[0].toUpperCase()}${p.slice(1)}${suffix}`;
const variant = <T>(p: PatternName, suffix: string) => (tsl as unknown as Record<string, T>)[fnName(p, suffix)];

/** The coverage node for `pattern` in `mode` at uv; derivatives taken here, in uniform control flow. */
export function patternCoverage(pattern: PatternName, mode: AntialiasMode, uv: V2, u: PatternUniforms): F {
  const { frequency: f, width: w } = u;
  const point = variant<Point>(pattern, '');
  if (mode === 'none') return point(uv, f, w);
  if (mode === 'blur') return variant<Blur>(pattern, 'Blur')(uv, f, w, u.blur);
  const dx = dFdxFine(uv).toVar('slDx');
  const dy = dFdyFine(uv).toVar('slDy');
  if (mode === 'fwidth') return variant<Filtered>(pattern, 'Fwidth')(uv, dx, dy, f, w);
  if (mode === 'box') return variant<Filtered>(pattern, 'Box')(uv, dx, dy, f, w);
  // 'supersample': N×N point samples over the footprint; the bound is a uniform, not a per-pixel value.
  const sum = float(0).toVar('slSum');
  const n = u.samples;
  // TSL names the outer index i and the inner j; the GLSL's outer one is the row j, so they swap here.
  const range = { start: int(0), end: n, type: 'int' as const, condition: '<' };
  Loop(range, range, ({ i: row, j: column }) => {
    sum.addAssign(point(uv.add(slSupersampleOffset(dx, dy, column, row, n)), f, w));
  });
  return sum.div(float(n.mul(n)));
}
