import type { Preset } from './page';

export interface DemoLink {
  /** The demo the URL names, if the page has it. */
  preset: Preset | undefined;
  /** What the page mounts with: `demo`, the demo's state, then the URL's own keys over it. */
  query: URLSearchParams;
  /** The URL's own keys, `demo` left out. */
  fromLink: URLSearchParams;
  /** Whether a key of the URL changes a value of the demo (a key that repeats the demo's value does not). */
  modified: boolean;
  problems: string[];
}

/** `#/<page>?demo=<id>&<key>=<value>…`: the demo's state, with the keys given beside it overriding its values. */
export function resolveDemoLink(hashQuery: URLSearchParams, presets: readonly Preset[]): DemoLink {
  const id = hashQuery.get('demo');
  const preset = id === null ? undefined : presets.find((p) => p.id === id);
  const fromLink = new URLSearchParams(hashQuery);
  fromLink.delete('demo');
  const query = new URLSearchParams(preset ? { demo: preset.id, ...preset.state } : {});
  for (const [k, v] of fromLink) query.set(k, v);
  const problems = id !== null && !preset ? [`URL: no demo "${id}" on this page${presets.length ? ` (demos: ${presets.map((p) => p.id).join(', ')})` : ''}; showing the page's own state.`] : [];
  const modified = !!preset && [...fromLink].some(([k, v]) => preset.state[k] !== v);
  return { preset, query, fromLink, modified, problems };
}

/** A demo's URL state is "modified" once it holds anything besides `demo` (PageState writes only what differs from the demo). */
export function isModified(query: URLSearchParams): boolean {
  return [...query.keys()].some((k) => k !== 'demo');
}

/** The same state without the demo: its values written out, so leaving the demo changes nothing on screen. */
export function withoutDemo(query: URLSearchParams, preset: Preset): URLSearchParams {
  const q = new URLSearchParams(preset.state);
  for (const [k, v] of query) if (k !== 'demo') q.set(k, v);
  return q;
}
