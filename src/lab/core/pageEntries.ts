import type { LabPage, PageEntry, PageMeta } from './page';

/**
 * The router's pages: each folder's meta (loaded with the shell) joined to its loader (a
 * dynamic import, so each page is a chunk of its own and a first load fetches only the shell
 * and the page it opens). Keys are the glob's paths, './pages/<id>/meta.ts' and '…/index.ts'.
 */
export function pageEntries(metas: Record<string, PageMeta>, loaders: Record<string, () => Promise<LabPage>>): PageEntry[] {
  const byId = new Map<string, PageMeta>();
  for (const m of Object.values(metas)) byId.set(m.id, m);
  const entries: PageEntry[] = [];
  for (const [path, load] of Object.entries(loaders)) {
    const id = /\/pages\/([^/]+)\/index\.ts$/.exec(path)?.[1];
    const meta = id ? byId.get(id) : undefined;
    // A page folder with no meta cannot be put in the navigation: said where a developer looks.
    if (!meta) console.error(`lab: src/lab/pages/${id}/ has no meta.ts (id, title, order, description): left out of the navigation`);
    else entries.push({ ...meta, load });
  }
  return entries.sort((a, b) => a.order - b.order);
}
