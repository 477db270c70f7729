/**
 * A page of the lab. Pages are discovered from src/lab/pages/<id>/index.ts (its
 * `page` export), so adding one touches no shared file.
 */
export interface LabPage {
  /** Route: #/<id>?<state>. */
  id: string;
  title: string;
  /** Position in the navigation bar. */
  order: number;
  /** One or two sentences shown under the title. */
  description: string;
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
}

export interface PageContext {
  /** Fills the space left of the panel; put canvases here. Resizes with the window (observe it). */
  viewport: HTMLElement;
  /** Host for the controls (lil-gui's container). */
  panel: HTMLElement;
  /** The page's state when it was mounted (URL or preset). */
  query: URLSearchParams;
  /** Writes the page's state back to the URL, without remounting. */
  setQuery(query: URLSearchParams): void;
  /** Shows problems (bad URL values, bad files…) as text; an empty list clears them. The page keeps its last good state. */
  report(messages: string[]): void;
}
