import type { PageMeta } from '../../core/page';

/** What the navigation shows of this page before its code (index.ts, a chunk of its own) is loaded. */
export const meta: PageMeta = {
  id: 'materials',
  title: 'Materials',
  order: 6,
  description: "What does THREE actually do? One sphere, one light, one colour under a ShaderMaterial (ours), MeshPhongMaterial, MeshStandardMaterial and MeshPhysicalMaterial; the alternative workflow (metalness and roughness against c_s and p); and why normals go through the inverse transpose. three's lights are × π for its materials, which divide by π.",
  view: { antialias: true },
};
