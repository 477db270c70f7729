// The node material each of the lab's WebGL materials is drawn with under WebGPURenderer: our
// GLSL classes become their node classes (the same schema, the same options), three's
// MeshPhongMaterial a MeshPhongNodeMaterial whose fog is mixed as WebGL mixes it. A twin is made
// once per material and brought up to date before every draw, so a control that changed the
// WebGL material (its options, or three's own fields) changes what WebGPU draws.
import { Color, type Material, type MeshPhongMaterial } from 'three';
import { MeshPhongNodeMaterial, type Node, type NodeBuilder, type NodeMaterial } from 'three/webgpu';
import { PatternMaterial, PhongModelMaterial, TextureMaterial, type ParamValue } from '../../index';
import { PatternNodeMaterial, PhongModelNodeMaterial, TextureNodeMaterial } from '../../webgpu/index';
import { srgbFog } from '../../webgpu/srgbFog';
import { MATERIAL_PARAMETERS, PHONG_PARAMETERS } from '../../params/threeParameters';

interface SchemaHost {
  getOptions(): Record<string, ParamValue>;
  setOptions(options: Record<string, unknown>): unknown;
  getParam(name: string): ParamValue;
}

/** three's MeshPhongNodeMaterial, fog mixed in the output's sRGB as WebGL's MeshPhongMaterial mixes it. */
class PhongAsWebGL extends MeshPhongNodeMaterial {
  override setupFog(builder: NodeBuilder, outputNode: Node): Node {
    return (srgbFog(builder, outputNode as Node<'vec4'>) as Node | null) ?? super.setupFog(builder, outputNode);
  }
}

// three's fields a twin follows beside our options (a loader's maps, side, transparency…), and
// MeshPhongMaterial's own. Numbers and colours are uniforms; these numbers choose the shader.
const FIELDS = [...Object.keys(MATERIAL_PARAMETERS).filter((k) => k !== 'userData'), ...Object.keys(PHONG_PARAMETERS), 'vertexColors'];
const PHONG_FIELDS = [...FIELDS, 'color', 'emissive', 'specular', 'shininess', 'map'];
const SHADER_NUMBERS = new Set(['side', 'shadowSide', 'blending', 'combine', 'normalMapType', 'alphaTest']);
const choosesShader = (key: string, value: unknown) => SHADER_NUMBERS.has(key) || !(typeof value === 'number' || value instanceof Color);

const same = (a: unknown, b: unknown): boolean => {
  if (a === b) return true;
  if (a instanceof Color && b instanceof Color) return a.equals(b);
  // fixed lights and other arrays of plain data
  if (Array.isArray(a) && Array.isArray(b)) return JSON.stringify(a) === JSON.stringify(b);
  return false;
};

/** Copies `fields` from `from` to `to` where they differ; marks the twin for a rebuild when a shader-changing one did. */
function follow(from: object, to: NodeMaterial, fields: readonly string[]): void {
  const src = from as Record<string, unknown>;
  const dst = to as unknown as Record<string, unknown>;
  for (const key of fields) {
    const value = src[key];
    if (value === undefined || same(value, dst[key])) continue;
    if (value instanceof Color && dst[key] instanceof Color) (dst[key] as Color).copy(value);
    else dst[key] = value;
    if (choosesShader(key, value)) to.needsUpdate = true;
  }
}

/** Our options that differ between the WebGL material and its twin, set on the twin in one call. */
function followOptions(from: SchemaHost, to: SchemaHost): void {
  const changed: Record<string, unknown> = {};
  for (const [key, value] of Object.entries(from.getOptions())) if (!same(value, to.getParam(key))) changed[key] = value;
  if (Object.keys(changed).length) to.setOptions(changed);
}

type Maker = (m: Material) => NodeMaterial;
const MAKERS: [(m: Material) => boolean, Maker][] = [
  [(m) => m instanceof PhongModelMaterial, (m) => new PhongModelNodeMaterial((m as PhongModelMaterial).getOptions() as never)],
  [(m) => m instanceof PatternMaterial, (m) => new PatternNodeMaterial((m as PatternMaterial).getOptions() as never)],
  [(m) => m instanceof TextureMaterial, (m) => new TextureNodeMaterial((m as TextureMaterial).getOptions() as never)],
  [(m) => (m as MeshPhongMaterial).isMeshPhongMaterial === true, () => new PhongAsWebGL()],
];

/** Whether three's WebGPURenderer draws this material itself (a node material, or a built-in it converts). */
const drawnByThree = (m: Material) => (m as { isNodeMaterial?: boolean }).isNodeMaterial === true || !(m as { isShaderMaterial?: boolean }).isShaderMaterial;

/** What a node twin does not draw of the options it was given (they warn once in the console; the page says so in words). */
function lacks(o: Record<string, ParamValue>): string[] {
  const out: string[] = [];
  if (o.debugView === 'lightCount') out.push("The light-count view (debugView 'lightCount') has no WebGPU version yet: PhongModelNodeMaterial draws the lit picture instead.");
  if (o.shading === 'vertex' && o.brdf === 'three') out.push("Per-vertex shading with brdf 'three' has no WebGPU version yet: PhongModelNodeMaterial draws it per fragment.");
  return out;
}

export class NodeTwins {
  private readonly twins = new Map<Material, NodeMaterial>();
  /** What the draws since the last `take` could not draw as WebGL does, in words. */
  private notes = new Set<string>();

  /** The node material to draw in place of `m` (up to date), `m` itself where three draws it, or null (none exists). */
  twinOf(m: Material): Material | null {
    let twin = this.twins.get(m);
    if (!twin) {
      const make = MAKERS.find(([is]) => is(m))?.[1];
      if (!make) {
        if (drawnByThree(m)) return m;
        this.notes.add(`${m.name || m.type} has no node material yet: what wears it is left out of the WebGPU picture.`);
        return null;
      }
      twin = make(m);
      this.twins.set(m, twin);
    }
    if ('getOptions' in m) {
      followOptions(m as unknown as SchemaHost, twin as unknown as SchemaHost);
      follow(m, twin, FIELDS);
      for (const note of lacks((twin as unknown as SchemaHost).getOptions())) this.notes.add(note);
    } else follow(m, twin, PHONG_FIELDS);
    return twin;
  }

  /** What was not drawn as WebGL draws it since the last call. */
  take(): string[] {
    const notes = [...this.notes];
    this.notes = new Set();
    return notes;
  }

  dispose(): void {
    for (const t of this.twins.values()) t.dispose();
    this.twins.clear();
  }
}
