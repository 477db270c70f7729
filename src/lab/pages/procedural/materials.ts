import type { Color, Material } from 'three';
import { PatternGroundTruthMaterial, PatternMaterial, type GroundTruthOptions, type PatternOptions, type ValuesOf } from '../../../index';
import { blurFromPixels } from './blurPixels';
import { LectureStripesMaterial } from './lectureStripes';
import type { PROCEDURAL_PAGE_SCHEMA } from './state';

export type PageValues = ValuesOf<typeof PROCEDURAL_PAGE_SCHEMA>;
type MaterialValues = Record<string, unknown> & { antialias: string; frequency: number; samples: number; pattern: string };

/** The lecture's "too much of a good thing?" widths, in pixels. */
export const STRIP_BLURS = [0, 3, 10] as const;
const STRIPS = 'blur 0 | 3 | 10 px';

/** What one part of the view (a split half, a strip) draws, and what its label says. */
export interface Part {
  material: Material;
  label: string;
}

/**
 * The page's materials: the left (PatternMaterial or the lecture's shader), the right, the three
 * strips, and the two ground truths (the plane's exact footprint, the sphere's supersampling).
 */
export class PageMaterials {
  readonly left = new PatternMaterial();
  readonly right = new PatternMaterial();
  readonly strips = STRIP_BLURS.map(() => new PatternMaterial());
  readonly lecture = new LectureStripesMaterial();
  readonly truthPlane = new PatternGroundTruthMaterial({ samples: 16 });
  readonly truthSphere = new PatternMaterial({ antialias: 'supersample', samples: 8 });
  /** The pattern's frequency as drawn (zoomed out: 2^|zoom| times the material's). */
  frequency = 10;
  private values: MaterialValues = {} as MaterialValues;
  private page: PageValues | null = null;

  /** Sets every material from the page's and the material's values; `uvFwidth` converts blur in pixels. */
  apply(m: Record<string, unknown>, p: PageValues, uvFwidth: number | null): void {
    this.values = m as MaterialValues;
    this.page = p;
    // Minification by zooming out: the pattern gets finer by 2^-zoom, the probe keeps its size.
    this.frequency = this.values.frequency * Math.pow(2, Math.max(-p.zoom, 0));
    const frequency = this.frequency;
    const blur = this.blurFor(p.blurPixels, uvFwidth);
    this.left.setOptions({ ...m, frequency, blur } as PatternOptions);
    const rightMode = p.compare === 'off' || p.compare === STRIPS ? this.values.antialias : p.compare;
    this.right.setOptions({ ...m, frequency, blur, antialias: rightMode } as PatternOptions);
    this.strips.forEach((s, i) => s.setOptions({ ...m, frequency, antialias: 'blur', blur: blurFromPixels(STRIP_BLURS[i], (uvFwidth ?? 0) * frequency) } as PatternOptions));
    this.lecture.set({ color1: m.color1 as Color, color2: m.color2 as Color, width: m.width as number, frequency, blur: this.values.antialias === 'blur' ? blur : 0 });
    const shared = { pattern: m.pattern, color1: m.color1, color2: m.color2, frequency, width: m.width };
    this.truthPlane.setOptions(shared as GroundTruthOptions);
    this.truthSphere.setOptions({ ...m, frequency, antialias: 'supersample', samples: 8 } as PatternOptions);
  }

  /** The material's blur, or blur in pixels converted with the pattern's fwidth at the view's centre. */
  private blurFor(pixels: number, uvFwidth: number | null): number {
    const period = this.values.blur as number;
    if (this.page?.blurUnit !== 'pixels' || uvFwidth === null) return period;
    return blurFromPixels(pixels, uvFwidth * this.frequency);
  }

  /** Whether the lecture's shader draws the left (stripes only). */
  get lectureLeft(): boolean {
    return this.page?.shader === 'lecture' && this.values.pattern === 'stripes';
  }

  /** The parts of the view, left to right: one, two (the divider) or the three strips. */
  parts(): Part[] {
    const p = this.page;
    if (!p) return [];
    const label = (mode: string, blur: number) => this.label(mode, blur);
    if (p.compare === STRIPS) return this.strips.map((s, i) => ({ material: s, label: `blur ${STRIP_BLURS[i]} px` }));
    const leftLabel = this.lectureLeft ? `lecture: ${this.values.antialias === 'blur' ? 'smoothstep(sw−blur, sw+blur, su)' : 'step(sw, su)'}` : label(this.values.antialias, this.left.blur);
    const left: Part = { material: this.lectureLeft ? this.lecture : this.left, label: leftLabel };
    if (p.compare === 'off') return [left];
    return [left, { material: this.right, label: label(this.right.antialias, this.right.blur) }];
  }

  /** The ground truth for the probe. */
  truth(probe: string): Material {
    return probe === 'sphere' ? this.truthSphere : this.truthPlane;
  }

  private label(mode: string, blur: number): string {
    if (mode === 'supersample') return `supersample ${this.values.samples}×${this.values.samples}`;
    if (mode !== 'blur') return mode;
    return this.page?.blurUnit === 'pixels' ? `blur ${this.page.blurPixels} px` : `blur ${blur}`;
  }

  dispose(): void {
    for (const m of [this.left, this.right, ...this.strips, this.lecture, this.truthPlane, this.truthSphere]) m.dispose();
  }
}
