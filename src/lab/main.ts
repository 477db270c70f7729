import './style.css';
import { pageEntries } from './core/pageEntries';
import type { LabPage, PageMeta } from './core/page';
import { mountShell } from './core/shell';

// Pages are discovered, not listed: src/lab/pages/<id>/meta.ts says what the navigation shows
// (loaded now), index.ts exports `page` (loaded when the page is opened: one chunk per page).
const metas = import.meta.glob<PageMeta>('./pages/*/meta.ts', { eager: true, import: 'meta' });
const loaders = import.meta.glob<LabPage>('./pages/*/index.ts', { import: 'page' });

mountShell(document.getElementById('lab')!, pageEntries(metas, loaders));
