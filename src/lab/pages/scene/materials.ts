import { MeshPhongMaterial, type Material, type Mesh, type Object3D } from 'three';
import { convertToPhongModel, PhongModelMaterial, toPhongModel } from '../../../index';

/** Which material every mesh wears: three's (left of the divider) or ours (right). */
export type Side = 'three' | 'ours';
/** three's side: MeshPhongMaterial with the parameters ours was given, or the loader's own. */
export type ThreeKind = 'MeshPhongMaterial' | 'as loaded';

type Slot = Material | Material[];
interface Entry {
  mesh: Mesh;
  loaded: Slot;
  phong: Slot;
  ours: Slot;
}

const each = (slot: Slot, f: (m: Material, i: number) => Material): Slot => (Array.isArray(slot) ? slot.map(f) : f(slot, 0));
const flat = (slot: Slot): Material[] => (Array.isArray(slot) ? slot : [slot]);
const named = (m: Material) => `${m.type}${m.name ? ` "${m.name}"` : ''}`;

/**
 * The page's one switch: every mesh of the scene carries three's material and ours, and
 * `use` puts one or the other on all of them. Ours comes from convertToPhongModel — the
 * drop-in a user writes — with brdf 'three'; where that throws, each material is converted
 * on its own and one that still fails keeps the loader's (and is reported). three's
 * MeshPhongMaterial is made from ours by three's own MeshPhongMaterial.copy: ours carries
 * every MeshPhongMaterial parameter under three's name, so copy reads them all.
 */
export class MaterialSwitch {
  private readonly entries: Entry[] = [];
  private readonly made = new Set<Material>();
  /** What went wrong, message → the materials it happened to (one status line per message). */
  private readonly failures = new Map<string, string[]>();
  three: ThreeKind = 'MeshPhongMaterial';

  /** Takes in every mesh under `root`, converting its materials. */
  add(root: Object3D): void {
    const meshes: Mesh[] = [];
    root.traverse((o) => void ((o as Mesh).isMesh && meshes.push(o as Mesh)));
    const loaded = meshes.map((m) => m.material as Slot);
    const ours = this.convert(root, meshes, loaded);
    const phongs = new Map<Material, Material>();
    const phong = ours.map((slot, i) => each(slot, (m, k) => this.phongOf(m, flat(loaded[i])[k], phongs)));
    meshes.forEach((mesh, i) => {
      this.entries.push({ mesh, loaded: loaded[i], phong: phong[i], ours: ours[i] });
      mesh.material = phong[i];
    });
  }

  /** convertToPhongModel on the tree; if it throws, material by material, keeping the loader's for those that fail. */
  private convert(root: Object3D, meshes: Mesh[], loaded: Slot[]): Slot[] {
    try {
      convertToPhongModel(root, { brdf: 'three' });
      const ours = meshes.map((m) => m.material as Slot);
      for (const s of ours) for (const m of flat(s)) this.made.add(m);
      return ours;
    } catch (e) {
      const before = this.failures.size;
      const done = new Map<Material, Material>();
      const ours = loaded.map((slot) => each(slot, (m) => this.convertOne(m, done)));
      if (this.failures.size === before) this.fail(`convertToPhongModel threw: ${(e as Error).message}`, root.name || root.type);
      return ours;
    }
  }

  private convertOne(m: Material, done: Map<Material, Material>): Material {
    let c = done.get(m);
    if (c) return c;
    try {
      c = toPhongModel(m, { brdf: 'three' });
      this.made.add(c);
    } catch (e) {
      this.fail(`toPhongModel threw: ${(e as Error).message}`, named(m));
      c = m;
    }
    done.set(m, c);
    return c;
  }

  private fail(message: string, who: string): void {
    this.failures.set(message, [...(this.failures.get(message) ?? []), who]);
  }

  /** One line per distinct failure, naming the materials it hit. */
  get problems(): string[] {
    return [...this.failures].map(([message, who]) => {
      const counts = new Map<string, number>();
      for (const w of who) counts.set(w, (counts.get(w) ?? 0) + 1);
      const names = [...counts].map(([w, n]) => (n > 1 ? `${w} ×${n}` : w));
      return `${message} — for ${names.join(', ')}; those meshes keep the loader's material.`;
    });
  }

  /** three's MeshPhongMaterial with the parameters ours was given: the loader's own if it is one, else copied from ours. */
  private phongOf(ours: Material, loaded: Material, done: Map<Material, Material>): Material {
    let p = done.get(ours);
    if (p) return p;
    if ((loaded as MeshPhongMaterial).isMeshPhongMaterial) p = loaded;
    else if (ours instanceof PhongModelMaterial) {
      p = new MeshPhongMaterial().copy(ours as unknown as MeshPhongMaterial);
      this.made.add(p);
    } else {
      this.fail('No MeshPhongMaterial could be made (ours did not convert)', named(loaded));
      p = loaded;
    }
    done.set(ours, p);
    return p;
  }

  /** Puts three's or our material on every mesh. */
  use(side: Side): void {
    for (const e of this.entries) e.mesh.material = side === 'ours' ? e.ours : this.three === 'as loaded' ? e.loaded : e.phong;
  }

  /** The materials a side draws with now (for counting their programs). */
  materials(side: Side): Set<Material> {
    const out = new Set<Material>();
    for (const e of this.entries) for (const m of flat(side === 'ours' ? e.ours : this.three === 'as loaded' ? e.loaded : e.phong)) out.add(m);
    return out;
  }

  /** Disposes the materials made here; the loader's (shared by every mount) are kept. */
  dispose(): void {
    for (const m of this.made) m.dispose();
    this.made.clear();
  }
}
