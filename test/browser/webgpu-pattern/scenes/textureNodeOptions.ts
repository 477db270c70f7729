// TextureNodeMaterial's options against TextureMaterial's, in the page: the errors bad options
// give, defaults, JSON (with a map) and clones.
import { TextureMaterial } from '../../../../src/materials/TextureMaterial';
import { TextureNodeMaterial } from '../../../../src/webgpu/TextureNodeMaterial';
import { checkerboardTexture } from '../../../../src/textures/checkerboard';
import type { Texture } from 'three';

const plain = (o: Record<string, unknown>) => JSON.parse(JSON.stringify(o, (_k, v) => (v && typeof v === 'object' && v.isTexture ? `texture ${v.uuid}` : v)));

function attempt(f: () => unknown): string {
  try {
    f();
    return 'no error';
  } catch (e) {
    return (e as Error).message;
  }
}

export function textureNodeErrors(list: Record<string, unknown>[]) {
  return list.map((o) => ({ gl: attempt(() => new TextureMaterial(o as never)), node: attempt(() => new TextureNodeMaterial(o as never)) }));
}

export function textureNodeRoundTrips(options: Record<string, unknown>) {
  const map = checkerboardTexture({ size: 32, checks: 4 });
  const gl = new TextureMaterial({ ...options, map } as never);
  const node = new TextureNodeMaterial({ ...options, map } as never);
  // The meta object three's Object3D.toJSON hands to a material's toJSON (NodeMaterial writes its nodes there too).
  const newMeta = () => ({ textures: {}, images: {}, nodes: {}, materials: {}, geometries: {} });
  const meta = newMeta();
  const json = node.toJSON(meta as never) as unknown as Record<string, unknown>;
  const restored = new TextureNodeMaterial().fromJSON(json as never, { [map.uuid]: map } as Record<string, Texture>);
  const clone = node.clone();
  return {
    defaults: { gl: plain(new TextureMaterial().getOptions()), node: plain(new TextureNodeMaterial().getOptions()) },
    options: { gl: plain(gl.getOptions()), node: plain(node.getOptions()) },
    json: { gl: (gl.toJSON(newMeta() as never) as unknown as Record<string, unknown>).shadingLab, node: json.shadingLab, type: json.type },
    restored: plain(restored.getOptions()),
    clone: { isNode: clone instanceof TextureNodeMaterial, options: plain(clone.getOptions()) },
    mapUntouched: map.minFilter === checkerboardTexture({ size: 32, checks: 4 }).minFilter && map.wrapS === checkerboardTexture({ size: 32, checks: 4 }).wrapS,
    sampledIsCopy: node.sampledTexture !== map && node.sampledTexture !== null,
  };
}
