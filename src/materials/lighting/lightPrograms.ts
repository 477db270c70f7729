import type { Camera, Material, Object3D, WebGLRenderer } from 'three';
import { compilesInParallel, compileVariant, isReady, SETTLE_MS, type ProgramLike, type VariantEntry } from './backgroundCompile';
import { generalVariant, specialisedVariant, type LightVariant, type LoopOptions } from './lightFeatures';
import type { LightPack } from './lightPack';

/** What three keeps of a material (renderer.properties): the program it draws with. */
interface DrawnProgram {
  currentProgram?: ProgramLike;
  uniformsList?: unknown;
}
type LitHost = Material & { defines: Record<string, unknown>; disposed: boolean; warming: boolean };

/**
 * A lit material's programs for light sets (lightLoop 'auto'). The one to draw with is the
 * specialised one once it is compiled, else the general one. A switch between two compiled
 * programs hands three the program itself (and the defines that made it), without a new
 * material version: three's key for a program counts the scene's lights even for a material
 * that reads none, so a version change after a light change would compile the general
 * program again, in the frame.
 */
export class LightPrograms {
  drawn: LightVariant | null = null;
  private readonly entries = new Map<string, VariantEntry>();
  private readonly known = new Map<string, LightVariant>();
  private readonly compiled = new Map<string, ProgramLike>();
  private frame = -1;
  private objects: Object3D[] = [];
  private wanted = { key: '', since: 0 };
  private readonly last: { features: LightPack['features'] | null; loop: string; culling: string; variant: LightVariant | null } = { features: null, loop: '', culling: '', variant: null };

  constructor(private readonly material: LitHost) {}

  /** A material option changed the program: what was compiled is for the old one. */
  reset(): void {
    this.entries.clear();
    this.compiled.clear();
  }

  /** The variant to draw this pack's lights with, put on the material. */
  choose(pack: LightPack, o: LoopOptions, renderer: WebGLRenderer, scene: Object3D, camera: Camera, object: Object3D): LightVariant {
    this.remember(renderer);
    // the same features and options as the last draw (most draws): the same variant, no lookup
    const last = this.last;
    const wanted = last.features === pack.features && last.loop === o.lightLoop && last.culling === o.lightCulling ? last.variant! : specialisedVariant(pack.features, o);
    Object.assign(last, { features: pack.features, loop: o.lightLoop, culling: o.lightCulling, variant: wanted });
    // the steady state, most draws: the program made for these lights draws already
    if (wanted.key === this.drawn?.key && this.compiled.has(wanted.key)) {
      this.seen(renderer, object);
      return wanted;
    }
    const general = generalVariant(o);
    const now = performance.now();
    if (this.wanted.key !== wanted.key) this.wanted = { key: wanted.key, since: now };
    this.seen(renderer, object);
    this.known.set(wanted.key, wanted).set(general.key, general);
    let draw = wanted;
    if (wanted.key !== general.key) {
      let entry = this.entries.get(wanted.key);
      const settled = compilesInParallel(renderer) || now - this.wanted.since >= SETTLE_MS;
      if (!entry && settled) {
        entry = compileVariant({ host: this.material, programs: this, key: wanted.key, renderer, scene, camera, objects: [...this.objects], target: renderer.getRenderTarget() });
        this.entries.set(wanted.key, entry);
      }
      if (entry && isReady(entry) && !this.compiled.has(wanted.key)) this.compiled.set(wanted.key, entry.programs[0]);
      if (!this.compiled.has(wanted.key)) draw = general;
    }
    if (draw.key !== this.drawn?.key) this.switchTo(draw.key, renderer);
    return draw;
  }

  // The program three drew the last variant with (its first compile happens in a frame, as for any material).
  private remember(renderer: WebGLRenderer): void {
    const current = (renderer.properties.get(this.material) as DrawnProgram).currentProgram;
    if (!current || !this.drawn) return;
    const known = this.compiled.get(this.drawn.key);
    if (known === current) return;
    // three compiled another program for reasons of its own (fog, maps, another kind of object): start again from it
    if (known) this.reset();
    this.compiled.set(this.drawn.key, current);
  }

  /** Notes a mesh this material draws in the current render() call (a background compile draws up to 8 of them). */
  seen(renderer: WebGLRenderer, object: Object3D): void {
    if (this.frame !== renderer.info.render.frame) {
      this.frame = renderer.info.render.frame;
      this.objects = [];
    }
    if (!this.objects.includes(object) && this.objects.length < 8) this.objects.push(object);
  }

  private switchTo(key: string, renderer: WebGLRenderer): void {
    this.putOn(key);
    const program = this.compiled.get(key);
    const props = renderer.properties.get(this.material) as DrawnProgram;
    if (program && props.currentProgram) {
      props.currentProgram = program;
      props.uniformsList = null; // three reads the program's uniforms again
    } else if (props.currentProgram) this.material.needsUpdate = true; // not compiled yet: three compiles it (a first draw compiles anyway)
  }

  /** Puts a known variant's defines on the material (the last one's off), nothing else; returns the key that was on. */
  putOn(key: string): string {
    const before = this.drawn?.key ?? '';
    const next = this.known.get(key);
    if (!next || key === before) return before;
    for (const name of Object.keys(this.drawn?.defines ?? {})) delete this.material.defines[name];
    Object.assign(this.material.defines, next.defines);
    this.drawn = next;
    return before;
  }
}
