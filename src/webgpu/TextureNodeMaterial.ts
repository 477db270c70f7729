// TextureMaterial for three's WebGPURenderer: the same options, defaults, validation, errors and
// JSON (TEXTURE_SCHEMA, src/params/texture.ts), as a MeshBasicNodeMaterial that samples the map
// with the lecture's level controls (src/tsl/texture). The sampler options and the coloured mip
// chain go through TextureMaterial's own SampledMap: the texture you pass is never modified.
import { Matrix3, Texture } from 'three';
import { normalLocal, positionLocal, texture, uniform, uv, vec3, vec4 } from 'three/tsl';
import type { Node, NodeBuilder, TextureNode, UniformNode } from 'three/webgpu';
import { TEXTURE_SCHEMA } from '../params/texture';
import type { ParamValue } from '../params/schema';
import type { ValuesOf } from '../params/types';
import type { TextureMaterialOptions } from '../materials/TextureMaterial';
import { SampledMap } from '../materials/texture/SampledMap';
import { lastMipLevel, type SamplerOverrides } from '../materials/texture/samplerSettings';
import { slDisplaceByHeight, slSampleLevel } from '../tsl/texture/index';
import { SchemaBasicNodeMaterial } from './pattern/SchemaBasicNodeMaterial';
import { textureSurface, type TextureNodes } from './pattern/textureSurface';

const OWNER = 'TextureNodeMaterial';
const NUMBERS = ['bias', 'level', 'gradScale', 'displacementScale', 'displacementLevel'] as const;
const SAMPLER_OPTIONS = ['map', 'display', 'magFilter', 'minFilter', 'wrap', 'anisotropy'];
const IDENTITY = new Matrix3();

export type { TextureMaterialOptions };

type Nodes = TextureNodes & {
  displacementMap: TextureNode;
  displacementTransform: UniformNode<'mat3', Matrix3>;
  displacementScale: UniformNode<'float', number>;
  displacementLevel: UniformNode<'float', number>;
};

// The options as properties, typed from the schema.
export interface TextureNodeMaterial extends ValuesOf<typeof TEXTURE_SCHEMA> {}

/**
 * An image texture the way the lecture explains it, for WebGPURenderer: `lod` 'auto' (the
 * hardware's level + bias), 'level' (given) or 'grad' (derivatives × gradScale); sampler
 * options; `display` 'mipColors' (which level the hardware reads) or 'level' (the level
 * estimated from the derivatives); a height map read in the vertex stage. With `lit: true` the
 * texture colour is lit by PhongModelNodeMaterial's lighting model, as TextureMaterial lights it.
 */
export class TextureNodeMaterial extends SchemaBasicNodeMaterial<TextureMaterialOptions> {
  declare readonly isTextureNodeMaterial: true;
  declare private readonly slNodes: Nodes;
  declare private readonly sampled: SampledMap;

  static readonly schema = TEXTURE_SCHEMA;

  // A node material's `type` is its class's (NodeMaterial's getter): what toJSON writes and MaterialLoader reads.
  static override get type(): string {
    return OWNER;
  }

  constructor(options: TextureMaterialOptions | null = {}) {
    super(OWNER, TEXTURE_SCHEMA, options);
    Object.defineProperty(this, 'isTextureNodeMaterial', { value: true });
  }

  protected initNodes(): void {
    Object.defineProperty(this, 'sampled', { value: new SampledMap() });
    // The map's transform is read before each draw (texture.matrix, updated when matrixAutoUpdate,
    // as three's materials do), and the sampled texture resolved then too: a map whose image or
    // version changes later is picked up.
    const mapTransform = uniform(new Matrix3()).onObjectUpdate(() => this.syncMap());
    const displacementTransform = uniform(new Matrix3()).onObjectUpdate(() => transformOf(this.params.displacementMap as Texture | null));
    const nodes: Nodes = {
      map: texture(new Texture()),
      mapTransform: mapTransform as unknown as UniformNode<'mat3', Matrix3>,
      bias: uniform(0),
      level: uniform(0),
      gradScale: uniform(1),
      maxLevel: uniform(0),
      displacementMap: texture(new Texture()),
      displacementTransform: displacementTransform as unknown as UniformNode<'mat3', Matrix3>,
      displacementScale: uniform(1),
      displacementLevel: uniform(0),
    };
    Object.defineProperty(this, 'slNodes', { value: nodes });
  }

  protected applyParam(name: string, value: ParamValue): void {
    const n = this.slNodes;
    if ((NUMBERS as readonly string[]).includes(name)) n[name as (typeof NUMBERS)[number]].value = value as number;
    else if (SAMPLER_OPTIONS.includes(name)) this.syncMap();
    else if (name === 'displacementMap' && value) n.displacementMap.value = value as Texture;
  }

  /** The texture the shader really samples (the map, a re-configured copy, or the mip colours). */
  get sampledTexture(): Texture | null {
    return this.params.map ? this.slNodes.map.value : null;
  }

  // Points the texture node at the texture to read; returns the map's transform for its uniform.
  private syncMap(): Matrix3 {
    if (!this.params || !this.slNodes) return IDENTITY;
    const map = (this.params.map as Texture | null) ?? null;
    const o = this.params as unknown as SamplerOverrides;
    const tex = this.sampled.resolve(map, { magFilter: o.magFilter, minFilter: o.minFilter, wrap: o.wrap, anisotropy: o.anisotropy }, this.params.display === 'mipColors');
    if (tex) this.slNodes.map.value = tex;
    this.slNodes.maxLevel.value = tex ? lastMipLevel(tex) : 0;
    return transformOf(map);
  }

  override setupDiffuseColor(builder: NodeBuilder): void {
    const p = this.params;
    // Without a map, white (TextureMaterial's slSurfaceColor); TextureMaterial's unlit surface replaces diffuseColor.rgb.
    const surface = p.map ? textureSurface(this.slNodes, p.lod as string, p.display as string) : vec4(1);
    this.colorNode = vec4(surface.rgb, surface.a) as unknown as Node<'vec4'>;
    try {
      super.setupDiffuseColor(builder);
    } finally {
      this.colorNode = null;
    }
  }

  // The height map, read in the vertex stage at an explicit level (no derivatives there).
  override setupPosition(builder: NodeBuilder): Node {
    if (!this.params.displacementMap) return super.setupPosition(builder);
    const n = this.slNodes;
    const heightUv = n.displacementTransform.mul(vec3(uv(), 1)).xy as unknown as Node<'vec2'>;
    const height = slSampleLevel(n.displacementMap, heightUv, n.displacementLevel).r as unknown as Node<'float'>;
    this.positionNode = slDisplaceByHeight(positionLocal, normalLocal, height, n.displacementScale) as unknown as Node<'vec3'>;
    // three's NodeMaterial displaces by `material.displacementMap` itself (at the automatic level,
    // plus a displacementBias we do not have: NaN, nothing drawn). Ours replaces it, so the
    // option is hidden from three while it builds the position.
    const map = this.params.displacementMap;
    this.params.displacementMap = null;
    try {
      return super.setupPosition(builder);
    } finally {
      this.params.displacementMap = map;
      this.positionNode = null;
    }
  }

  override dispose(): void {
    this.sampled?.dispose();
    super.dispose();
  }
}

function transformOf(map: Texture | null): Matrix3 {
  if (!map) return IDENTITY;
  if (map.matrixAutoUpdate) map.updateMatrix();
  return map.matrix;
}
