import type { Camera, Light, Object3D, WebGLRenderer } from 'three';
import { gatherLights, LightPack, type FixedLight } from './lightPack';

/** A pack lent to one owner (a scene, or a material with lights of its own) and one camera. */
interface Lease {
  pack: LightPack;
  owner: object;
  camera: Camera;
  space: 'view' | 'world';
  /** The renderer's frame (info.render.frame: one render() call) it was last packed in. */
  frame: number;
}

/**
 * The light packs of one renderer. A uniform block is uploaded at most once per render()
 * call, so every (owner, camera, space) drawn in one call needs a pack of its own; but a
 * pack left unused for a whole call is lent to the next newcomer, so fresh cameras and
 * scenes (a `camera.clone()` a frame) reuse the same few textures and buffers instead of
 * keeping one each until the context dies.
 */
class PackPool {
  private readonly leases: Lease[] = [];
  private readonly byOwner = new WeakMap<object, Map<string, Lease>>();
  private last: Lease | null = null;

  acquire(owner: object, camera: Camera, space: 'view' | 'world', frame: number): { pack: LightPack; fresh: boolean } {
    // the last lease asked for, again: the next mesh of the same scene and camera (no key string made)
    let lease: Lease | undefined = this.last ?? undefined;
    if (!lease || lease.owner !== owner || lease.camera !== camera || lease.space !== space) {
      const key = `${camera.uuid}:${space}`;
      lease = this.byOwner.get(owner)?.get(key);
      if (lease && (lease.owner !== owner || lease.camera !== camera)) lease = undefined;
      lease ??= this.lend(owner, camera, space, key, frame);
      this.last = lease;
    }
    const fresh = lease.frame !== frame;
    lease.frame = frame;
    return { pack: lease.pack, fresh };
  }

  // The longest-idle pack not drawn in this call or the last one, else a new one.
  private lend(owner: object, camera: Camera, space: 'view' | 'world', key: string, frame: number): Lease {
    let idle: Lease | undefined;
    for (const l of this.leases) if (l.frame < frame - 1 && (!idle || l.frame < idle.frame)) idle = l;
    let lease: Lease;
    if (idle) {
      this.byOwner.get(idle.owner)?.delete(`${idle.camera.uuid}:${idle.space}`);
      lease = Object.assign(idle, { owner, camera, space, frame: -1 });
    } else {
      lease = { pack: new LightPack(), owner, camera, space, frame: -1 };
      this.leases.push(lease);
    }
    let mine = this.byOwner.get(owner);
    if (!mine) this.byOwner.set(owner, (mine = new Map()));
    mine.set(key, lease);
    return lease;
  }

  /** Disposes the packs lent to `owner` (a material with lights of its own, being disposed). */
  release(owner: object): void {
    if (this.last?.owner === owner) this.last = null;
    for (let i = this.leases.length - 1; i >= 0; i--) {
      if (this.leases[i].owner !== owner) continue;
      this.leases[i].pack.dispose();
      this.leases.splice(i, 1);
    }
    this.byOwner.delete(owner);
  }

  /** How many packs the renderer holds (for tests of what is given back). */
  get size(): number {
    return this.leases.length;
  }

  dispose(): void {
    this.last = null;
    for (const l of this.leases) l.pack.dispose();
    this.leases.length = 0;
  }
}

const pools = new WeakMap<WebGLRenderer, PackPool>();
/** The pools that lent a pack to an owner, so that its dispose() can give them back. */
const lenders = new WeakMap<object, Set<PackPool>>();
const poolOf = (renderer: WebGLRenderer): PackPool => {
  let pool = pools.get(renderer);
  if (!pool) pools.set(renderer, (pool = new PackPool()));
  return pool;
};

/** Frees the light packs a material's own fixed lights were packed in (its dispose()). */
export function releaseLightPacks(owner: object): void {
  lenders.get(owner)?.forEach((pool) => pool.release(owner));
  lenders.delete(owner);
}

/** How many light packs `renderer` holds (each a light texture, cluster textures and a uniform buffer). */
export const lightPackCount = (renderer: WebGLRenderer): number => pools.get(renderer)?.size ?? 0;

// The scene's lights for a camera, gathered once per render() call.
const gathered = new WeakMap<Object3D, { frame: number; camera: Camera | null; lights: Light[] }>();
function sceneLights(scene: Object3D, camera: Camera, frame: number): Light[] {
  let g = gathered.get(scene);
  if (!g) gathered.set(scene, (g = { frame: -1, camera: null, lights: [] }));
  if (g.frame !== frame || g.camera !== camera) Object.assign(g, { frame, camera, lights: gatherLights(scene, camera) });
  return g.lights;
}

/**
 * The pack a material reads: shared by every material of the scene in this lighting space,
 * or the material's own (`owner`) when it has fixed lights of its own; packed (and uploaded if
 * changed) once per render() call, however many meshes it draws.
 */
export function lightPackFor(scene: Object3D, camera: Camera, renderer: WebGLRenderer, space: 'view' | 'world', fixed: readonly FixedLight[], owner: object): LightPack {
  const frame = renderer.info.render.frame;
  const pool = poolOf(renderer);
  if (fixed.length > 0) {
    let mine = lenders.get(owner);
    if (!mine) lenders.set(owner, (mine = new Set()));
    mine.add(pool);
  }
  const { pack, fresh } = pool.acquire(fixed.length > 0 ? owner : scene, camera, space, frame);
  if (fresh) pack.update(sceneLights(scene, camera, frame), renderer, camera, space, fixed);
  return pack;
}
