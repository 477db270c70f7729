// Screen derivatives as WebGLRenderer takes them on the same rasteriser, for the node materials'
// filters and level controls. SwiftShader's dFdx (GLSL) and dpdx (WGSL) are both coarse: one
// value per 2×2 quad, dFdx from the quad's first row in memory, dFdy from its first column. A
// WebGL framebuffer's first row is the picture's bottom, a WebGPU one's its top, so WebGL's dFdx
// is the difference along the quad's lower row, WGSL's coarse one along the upper row (and
// dpdxFine along each pixel's own row). Where the rows' footprints differ (a silhouette, where
// the quad's other row extrapolates the triangle far past its edge; a grazing plane) the filtered
// colour differed by up to 27/255 (measured: fwidth stripes at a sphere's rim; 1/255 with these).
// On WGSL the lower row's difference is dpdxCoarse + dpdyCoarse(dpdxFine): the upper row's plus
// its change from the upper row to the lower. dFdy is the left column on both (its sign is
// WebGPU's, downwards: the filters read only footprint extents). On the WebGL backend, GLSL's own.
// Measured on SwiftShader only (no GPU run yet): where both APIs give per-pixel derivatives, this
// is a per-quad one, off by what the two differ by (here: 8/255 on a grazing plane, 27/255 at a rim).
import { dFdx, dFdy, nodeObject } from 'three/tsl';
import { TempNode, type Node, type NodeBuilder } from 'three/webgpu';

class WebGLDerivativeNode extends TempNode {
  constructor(
    private readonly axis: 'x' | 'y',
    private readonly value: Node,
  ) {
    super();
  }

  override generateNodeType(builder: NodeBuilder): string {
    return this.value.getNodeType(builder);
  }

  override generate(builder: NodeBuilder, output?: string | null): string {
    const wgsl = (builder as unknown as { renderer: { backend: { isWebGPUBackend?: boolean } } }).renderer.backend.isWebGPUBackend === true;
    const v = this.value as Node<'vec4'>; // any float vector: the cast only picks one of the typings' overloads
    if (!wgsl) return (this.axis === 'x' ? dFdx(v) : dFdy(v)).build(builder, output) as string;
    const type = this.getNodeType(builder);
    const arg = this.value.build(builder, type) as string;
    const code = this.axis === 'x' ? `( dpdxCoarse( ${arg} ) + dpdyCoarse( dpdxFine( ${arg} ) ) )` : `dpdyCoarse( ${arg} )`;
    // NodeBuilder.format (the cast to the type asked for) is missing from three's typings.
    const format = (builder as unknown as { format(s: string, from: string, to: string): string }).format.bind(builder);
    return format(code, type, output ?? type);
  }
}

/** dFdx as WebGLRenderer's GLSL takes it (the quad's lower row), on both backends. Fragment stage only. */
export const dFdxWebGL = <T extends Node>(value: T): T => nodeObject(new WebGLDerivativeNode('x', value)) as unknown as T;
/** dFdy as WebGLRenderer's GLSL takes it (the quad's left column), on both backends. Fragment stage only. */
export const dFdyWebGL = <T extends Node>(value: T): T => nodeObject(new WebGLDerivativeNode('y', value)) as unknown as T;
