import './style.css';
import { mountShell } from './core/shell';
import type { LabPage } from './core/page';

// Pages are discovered, not listed: src/lab/pages/<id>/index.ts exports `page`.
const modules = import.meta.glob<{ page: LabPage }>('./pages/*/index.ts', { eager: true });
const pages = Object.values(modules)
  .map((m) => m.page)
  .filter(Boolean)
  .sort((a, b) => a.order - b.order);

mountShell(document.getElementById('lab')!, pages);
