/**
 * What the navigation needs of a page before its code is loaded: src/lab/pages/<id>/meta.ts
 * (its `meta` export), small and loaded with the shell. The page itself (index.ts) is its own
 * chunk, loaded when the page is opened.
 */
export interface PageMeta {
  /** Route: #/<id>?<state>. */
  id: string;
  title: string;
  /** Position in the navigation bar. */
  order: number;
  /** One or two sentences shown under the title. */
  description: string;
  /**
   * The page draws in the lab's viewport itself (createViewport(ctx.viewport)), with this
   * antialias: the shell makes its WebGL context while the page's code loads (spareView.ts).
   */
  view?: { antialias: boolean };
}

/** A page in the router: its meta, and how to load the rest (a dynamic import: the page's own chunk). */
export interface PageEntry extends PageMeta {
  load(): Promise<LabPage>;
}

/**
 * A page of the lab. Pages are discovered from src/lab/pages/<id>/index.ts (its
 * `page` export), so adding one touches no shared file.
 */
export interface LabPage extends PageMeta {
  /**
   * The course's notes on what the page shows (docs/notes/*.md), as a URL: the shell links
   * them beside the title. Imported as '…/docs/notes/x.md?url&no-inline', so that Vite serves
   * the file as it is in dev and copies it into a build (never a data: URL, which a link
   * cannot open).
   */
  notes?: string;
  /** The lecture's demos and other starting points; applying one remounts the page with its state. */
  presets?: Preset[];
  /** The schemas behind the page's URL state, with their key prefixes: the CLI's flags come from these. */
  schemas?: PageSchema[];
  mount(ctx: PageContext): () => void;
}

export interface PageSchema {
  /** Names the options in error messages ('PhongModelMaterial', 'Lighting page'). */
  owner: string;
  /** URL key prefix, e.g. 'm.' for a material's options; '' for the page's own. */
  prefix: string;
  schema: import('../../params/schema').Schema;
}

export interface Preset {
  id: string;
  title: string;
  /** What the preset shows, in a sentence: a student reads this first. */
  description: string;
  /** URL query entries (the schema's text forms). */
  state: Record<string, string>;
  /**
   * What the description says, as a check on the page's own rendering (the canvas pixels):
   * a demo whose claim fails does not ship (test/browser/demoClaims.test.ts).
   */
  claim?: DemoClaim;
  /**
   * How the page shows what this demo compares: 'split' (one picture, a divider), 'side-by-side'
   * (two views, one camera) or 'two-cameras' (the same scene from two viewpoints at once).
   * Pages choose their default when it is absent.
   */
  layout?: DemoLayout;
  /** The demo needs its own viewpoint: applying it resets the camera (otherwise the view survives demo changes). */
  ownCamera?: boolean;
}

export type DemoLayout = 'split' | 'side-by-side' | 'two-cameras';

/** A rectangle of the canvas in fractions of its size: [left, top, right, bottom], top-left origin. */
export type ClaimRect = readonly [number, number, number, number];
export type ClaimRGB = readonly [number, number, number];

/**
 * Where a claim looks: a rectangle of the demo's own picture, or of another picture of the
 * same page — the demo with some URL entries changed (`with`), or another demo (`demo`) —
 * optionally mirrored left to right (to compare the two halves of a symmetric view).
 */
export type ClaimRegion = ClaimRect | { rect: ClaimRect; with?: Record<string, string>; demo?: string; mirror?: boolean };

/**
 * A demo's claim, evaluated on 8-bit sRGB canvas pixels. Luma is Rec. 709 on the bytes
 * (0..255); RMSE is over the RGB bytes; mip levels are read back from the mip-colour /
 * heat-map palette (levelColor).
 */
export type DemoClaim =
  /** The pixel at `at` (fractions) is `rgb`, each channel within `tolerance`. */
  | { kind: 'pixelEquals'; at: readonly [number, number]; rgb: ClaimRGB; tolerance: number; formula: string }
  /** The mean luma of `a` is at least `by` below that of `b`. */
  | { kind: 'regionDarker'; a: ClaimRegion; b: ClaimRegion; by: number }
  /** The luma standard deviation of `a` (noise, moiré, shimmer) is at least `by` below that of `b`. */
  | { kind: 'regionCalmer'; a: ClaimRegion; b: ClaimRegion; by: number }
  /** The RGB RMSE between `a` and `b` (same size) is at least `rmse`. */
  | { kind: 'regionsDiffer'; a: ClaimRegion; b: ClaimRegion; rmse: number }
  /** The RGB RMSE between `a` and `b` (same size) is at most `rmse`. */
  | { kind: 'regionsMatch'; a: ClaimRegion; b: ClaimRegion; rmse: number }
  /**
   * Along the rows of `region`, the edges between the two colours are between `min` and
   * `max` pixels wide on average (pixels of neither colour, within `tolerance`, between them).
   */
  | {
      kind: 'edgeWidth';
      region: ClaimRegion;
      colors: readonly [ClaimRGB, ClaimRGB];
      tolerance: number;
      min?: number;
      max?: number;
      /** Only the edges that go, left to right, from colors[from] to the other (absent: both kinds). */
      from?: 0 | 1;
    }
  /** At least `atLeast` of the pixels of `region` are one of `colors` (within `tolerance`). */
  | { kind: 'onlyColors'; region: ClaimRegion; colors: readonly ClaimRGB[]; tolerance: number; atLeast: number }
  /** The mean mip level read in `a` is at least `by` levels finer (lower) than in `b`. */
  | { kind: 'finerLevels'; a: ClaimRegion; b: ClaimRegion; by: number }
  /** The mean mip levels read in `a` and `b` are within `within` levels of each other. */
  | { kind: 'levelsMatch'; a: ClaimRegion; b: ClaimRegion; within: number }
  /** The mean mip level read in `b` is `by` ± `within` levels coarser (higher) than in `a` (e.g. a LOD bias). */
  | { kind: 'levelShift'; a: ClaimRegion; b: ClaimRegion; by: number; within: number }
  /** The mean mip level read in `region` is between `min` and `max`. */
  | { kind: 'meanLevel'; region: ClaimRegion; min: number; max: number }
  /**
   * The brightest spot of `region` (the centroid of its pixels within 3 of its peak luma) is
   * within `within` canvas pixels of `at` (fractions of the canvas), where `formula` puts it.
   */
  /** The mean HSV saturation ((max − min) / max of the bytes) of `region` is between `min` and `max`: a white highlight against a coloured one. */
  | { kind: 'saturation'; region: ClaimRegion; min?: number; max?: number }
  | { kind: 'brightestAt'; region: ClaimRegion; at: readonly [number, number]; within: number; formula: string }
  /** Every one of these. */
  | { kind: 'all'; of: readonly DemoClaim[] };

export interface PageContext {
  /** Fills the space left of the panel; put canvases here. Resizes with the window (observe it). */
  viewport: HTMLElement;
  /** Host for the controls (lil-gui's container). */
  panel: HTMLElement;
  /** The page's state when it was mounted: the demo's state (when the URL names one), overridden by the URL's own keys. */
  query: URLSearchParams;
  /** The keys the URL itself gave (beside `demo`); the rest of `query` came from the demo. */
  fromLink?: URLSearchParams;
  /** The state of the demo the URL names (empty without one): what a key absent from the URL means. */
  demoState?: Readonly<Record<string, string>>;
  /** Writes the page's state back to the URL, without remounting. */
  setQuery(query: URLSearchParams): void;
  /** Shows problems (bad URL values, bad files…) as text; an empty list clears them. The page keeps its last good state. */
  report(messages: string[]): void;
  /**
   * Problems of the link itself (bad or unknown URL entries, found by createPageState): the shell
   * keeps them in the status line beside whatever the page reports later (a compile's report),
   * until the user changes a control or the page remounts.
   */
  linkProblems?(messages: string[]): void;
}
