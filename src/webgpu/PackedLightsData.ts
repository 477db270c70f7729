// The scene's packable lights as uniforms in the render group (re-uploaded by three whenever a
// value changes; a DataTexture is not), written once per render by the shared WebGL layout
// (packLights: ambient and hemisphere lights folded into base + gradient·n, three vec4s per
// directional, point or spot light), and read by one loop that hands each light to the material's
// lighting model. Lights beyond the array, or many of finite range, go through PackedClusters
// (the WebGL classes' light textures and clustered culling) after the loop. Its shader depends on
// the capacity only, never on the lights. A material's fixed lights (PhongModelNodeMaterial's
// fixedLights) use it too, as one of its material lightings, without the clusters.
import { Color, Matrix3, Vector4, type Camera, type Light } from 'three';
import { Loop, int, normalView, positionView, renderGroup, uniform, uniformArray, vec3 } from 'three/tsl';
import { Node, NodeUpdateType, type NodeBuilder, type NodeFrame, type Renderer } from 'three/webgpu';
import type { ClusterLimits } from '../materials/lighting/clusterData';
import { lightSet, type FixedLight } from '../materials/lighting/lightPack';
import { packLights } from '../materials/lighting/packLights';
import { slHemisphereAmbient } from '../tsl/lighting/hemisphereAmbient';
import { slPackedLightIncidence } from '../tsl/lighting/phongPackedLight';
import type { LightCulling, PackedClusters } from './PackedClusters';

type V3 = Node<'vec3'>;
type V4 = Node<'vec4'>;
/** vec4s a light takes in the uniform array: position, colorCutoff, spot (PackedLight's texels 0–2). */
const VEC4S = 3;

export class PackedLightsData extends Node {
  static get type(): string {
    return 'PackedLightsData';
  }
  private lights: readonly Light[] = [];
  private readonly rows: Vector4[];
  private readonly rowsNode;
  // The same rows as a second buffer for the vertex stage (Gouraud): three gives a uniform array
  // buffer the visibility of the stage that first reads it, and the render group's bind group
  // layout is shared by every pipeline of the render, so one buffer cannot serve both stages.
  private readonly vertexRowsNode;
  private readonly countNode = uniform(0, 'int').setGroup(renderGroup);
  private readonly ambientNode = uniform(new Color(0, 0, 0)).setGroup(renderGroup);
  private readonly gradientNode = uniform(new Matrix3().set(0, 0, 0, 0, 0, 0, 0, 0, 0)).setGroup(renderGroup);
  /** Lights the uniform loop read at the last update (the rest, if any, went to the clusters). */
  count = 0;
  private limits: ClusterLimits | null = null;

  /**
   * @param fixed a material's fixed lights (read at each render), for a node that holds those alone:
   *              then it has no ambient or hemisphere light to add.
   * @param clusters where the lights beyond `capacity` go (none for fixed lights: more than `capacity` are left out)
   */
  constructor(
    readonly capacity: number,
    private readonly fixed: (() => readonly FixedLight[]) | null = null,
    private readonly clusters: PackedClusters | null = null,
    private readonly culling: LightCulling = 'auto',
  ) {
    super('void');
    this.rows = Array.from({ length: capacity * VEC4S }, () => new Vector4());
    this.rowsNode = uniformArray(this.rows, 'vec4').setGroup(renderGroup);
    this.vertexRowsNode = uniformArray(this.rows, 'vec4').setGroup(renderGroup);
    this.updateType = NodeUpdateType.RENDER;
  }

  override isCacheable(): boolean {
    return false;
  }

  setLights(lights: readonly Light[]): this {
    this.lights = lights;
    return this;
  }

  /** How many directional, point and spot lights the lights hold (ambient and hemisphere ones are folded). */
  static slotsFor(lights: readonly Light[]): number {
    return lights.filter((l) => !(l as { isAmbientLight?: boolean }).isAmbientLight && !(l as { isHemisphereLight?: boolean }).isHemisphereLight).length;
  }

  override update(frame: NodeFrame): undefined {
    const camera = frame.camera as Camera;
    const packed = packLights(lightSet(this.lights, this.fixed?.() ?? [], camera, 'view'));
    this.ambientNode.value.setRGB(...packed.ambient);
    this.gradientNode.value.fromArray(packed.hemisphereGradient);
    const n = this.clusters
      ? this.clusters.update(packed.lights, packed.global, this.capacity, camera, (this.limits ??= textureLimits(frame.renderer as Renderer)), this.culling)
      : Math.min(packed.lights.length, this.capacity);
    for (let i = 0; i < n; i++) {
      const L = packed.lights[i];
      this.rows[i * VEC4S].fromArray(L.position);
      this.rows[i * VEC4S + 1].fromArray(L.colorCutoff);
      this.rows[i * VEC4S + 2].fromArray(L.spot);
    }
    this.count = this.countNode.value = n;
    return undefined;
  }

  override setup(builder: NodeBuilder): null {
    const context = builder.context as unknown as { lightingModel: { direct(input: object, builder: NodeBuilder): void }; reflectedLight: { directDiffuse: V3; directSpecular: V3 }; irradiance: V3 };
    const { lightingModel, reflectedLight } = context;
    // ambient and every hemisphere light: irradiance, as three's AmbientLightNode and HemisphereLightNode give it
    if (!this.fixed) context.irradiance.addAssign(slHemisphereAmbient(normalView as unknown as V3, this.ambientNode as unknown as V3, this.gradientNode as unknown as Node<'mat3'>));
    const diffuse = vec3(0).toVar('slPackedDiffuse');
    const specular = vec3(0).toVar('slPackedSpecular');
    const p = ((builder.context as { positionView?: V3 }).positionView ?? positionView) as V3;
    const rows = (builder as unknown as { shaderStage: string }).shaderStage === 'vertex' ? this.vertexRowsNode : this.rowsNode;
    const direct = (l: V3, cl: V3) => lightingModel.direct({ lightDirection: l, lightColor: cl, lightNode: { light: {}, shadowNode: null }, reflectedLight: { directDiffuse: diffuse, directSpecular: specular } }, builder);
    Loop(this.countNode, ({ i }: { i: Node<'int'> }) => {
      const row = (k: number) => rows.element(i.mul(int(VEC4S)).add(int(k))) as unknown as V4;
      const { l, cl } = slPackedLightIncidence(row(0), row(1), row(2), 1, p);
      direct(l, cl);
    });
    this.clusters?.setup((builder as unknown as { shaderStage: string }).shaderStage, p, direct);
    reflectedLight.directDiffuse.addAssign(diffuse);
    reflectedLight.directSpecular.addAssign(specular);
    return null;
  }
}

/** The largest texture side of the renderer's backend (WebGPU's device limit, or WebGL2's MAX_TEXTURE_SIZE). */
function textureLimits(renderer: Renderer): ClusterLimits {
  const backend = renderer.backend as unknown as { device?: { limits: { maxTextureDimension2D: number } }; gl?: WebGL2RenderingContext };
  const size = backend.device ? backend.device.limits.maxTextureDimension2D : backend.gl ? (backend.gl.getParameter(backend.gl.MAX_TEXTURE_SIZE) as number) : 2048;
  return { capabilities: { maxTextureSize: size } };
}
