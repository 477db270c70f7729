// The lighting bench's variants, shared by the bench (Node) and its page: no imports, so that Node need not load the library.
/** The variants the lighting bench draws: ours by options, and three's. */
export const LIGHTING_VARIANTS = {
  fragment: {},
  "fragment, brdf 'three'": { brdf: 'three' },
  'fragment, general program': { lightLoop: 'uniform' },
  'fragment, unrolled': { lightLoop: 'unrolled' },
  vertex: { shading: 'vertex' },
  MeshPhongMaterial: null,
} as const;

