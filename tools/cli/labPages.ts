import type { LabPage } from '../../src/lab/core/page';

// The lab's pages, discovered exactly as the lab discovers them (src/lab/main.ts): every
// src/lab/pages/<id>/index.ts that exports `page`. Loaded through Vite (the CLI uses
// ssrLoadModule, the unit tests Vitest), because the pages import GLSL and CSS files.
const modules = import.meta.glob<{ page?: LabPage }>('../../src/lab/pages/*/index.ts', { eager: true });

export const labPages: LabPage[] = Object.values(modules)
  .map((m) => m.page)
  .filter((p): p is LabPage => !!p)
  .sort((a, b) => a.order - b.order);
