// Screen derivatives per pixel on both backends. WGSL's dpdx/dpdy (what TSL's dFdx/dFdy become
// there) may be coarse: one value per 2×2 quad, and SwiftShader's are; so is GLSL's dFdx on
// SwiftShader, taken from the quad's other row. dpdxFine/dpdyFine are per pixel, as the filters'
// twins assume; on the WebGL backend GLSL ES has only dFdx.
import { dFdx, dFdy, nodeObject } from 'three/tsl';
import { TempNode, type Node, type NodeBuilder } from 'three/webgpu';

class FineDerivativeNode extends TempNode {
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
    // NodeBuilder.format (the cast to the type asked for) is missing from three's typings.
    const format = (builder as unknown as { format(s: string, from: string, to: string): string }).format.bind(builder);
    return format(`${this.axis === 'x' ? 'dpdxFine' : 'dpdyFine'}( ${arg} )`, type, output ?? type);
  }
}

/** dFdx per pixel (fine) on both backends. Fragment stage only. */
export const dFdxFine = <T extends Node>(value: T): T => nodeObject(new FineDerivativeNode('x', value)) as unknown as T;
/** dFdy per pixel (fine) on both backends. Fragment stage only. */
export const dFdyFine = <T extends Node>(value: T): T => nodeObject(new FineDerivativeNode('y', value)) as unknown as T;
