import type { Schema } from './schema';

/** One light owned by a material rather than the scene (the lecture's `const vec3 lightDir`). */
export const FIXED_LIGHT_SCHEMA = {
  type: { type: 'enum', values: ['directional', 'point'], default: 'directional', label: 'light type', doc: 'Directional (from a direction) or point (from a position).' },
  frame: {
    type: 'enum',
    label: 'coordinates',
    values: ['view', 'world'],
    default: 'view',
    doc: "Coordinates the light is given in: 'view' moves with the camera, 'world' stays put in the scene.",
  },
  direction: { type: 'vector3', default: [0, 0, 1], label: 'direction to the light', symbol: 'l', doc: 'Directional: the direction towards the light (normalised for you).' },
  position: { type: 'vector3', default: [0, 0, 5], label: 'light position', doc: 'Point: the light position.' },
  color: { type: 'color', default: '#ffffff', label: 'light colour', symbol: 'c_light', doc: 'Light colour.' },
  intensity: { type: 'number', default: 1, min: 0, ui: { min: 0, max: 4, step: 0.01 }, label: 'intensity', doc: 'Multiplies the colour.' },
  distance: { type: 'number', default: 0, min: 0, label: 'cut-off distance', doc: 'Point: cut-off distance (0 = none), as three.js PointLight.distance.' },
  decay: { type: 'number', default: 2, min: 0, ui: { min: 0, max: 3, step: 0.01 }, label: 'decay', doc: 'Point: falloff exponent, as three.js PointLight.decay.' },
} as const satisfies Schema;

/**
 * Lights a specialised program reads from its uniform block, unrolled, as three does (lightLoop
 * 'auto'): up to this many directional + point + spot lights; more go through the light texture.
 * There is no cap on lights: the texture holds 256 a row, up to the GPU's texture height.
 */
export const INLINE_LIGHTS = 16;

/**
 * Lights of finite range (`distance` > 0) from which lightCulling 'auto' bins them into screen
 * tiles × depth slices: below it a pixel loops over every light. Measured (npm run bench --
 * lights, SwiftShader): 8 lights of range 2 over a floor cost 0.46× clustered what they cost
 * looped over; at 4 the cluster lookup is about what it saves.
 */
export const CLUSTER_THRESHOLD = 8;

/**
 * Shadow-casting lights a lit material receives shadows from without a new program: this
 * many directional + spot lights together, and this many point lights. Shadows of further
 * casters are not received (a warning names them once).
 */
export const SHADOW_BUDGET = { directionalAndSpot: 4, point: 2 } as const;

/** The classic local lighting model's options, shared by every lit material. */
export const LIGHTING_SCHEMA = {
  emissive: { type: 'color', default: '#000000', group: 'Material', label: 'emissive colour', symbol: 'c_e', doc: 'c_e: light the surface gives off.' },
  ambient: {
    type: 'color',
    default: null,
    nullable: true,
    program: true,
    group: 'Material',
    label: 'ambient colour',
    symbol: 'c_a',
    doc: "c_a: the material's ambient reflectance. null (the default) means the diffuse colour, as three.js's materials have it; a colour makes it the material's own.",
  },
  diffuse: { type: 'color', default: '#ffffff', group: 'Material', label: 'diffuse colour', symbol: 'c_d', doc: 'c_d: diffuse reflectance (three.js calls it `color`; both names work).' },
  specular: { type: 'color', default: '#111111', group: 'Material', label: 'specular colour', symbol: 'c_s', doc: 'c_s: specular reflectance.' },
  shininess: {
    type: 'number',
    default: 30,
    min: 0,
    ui: { min: 0, max: 256, step: 0.5 },
    group: 'Material',
    label: 'shininess',
    symbol: 'p',
    doc: 'p: the specular exponent; higher is a smaller, sharper highlight.',
  },
  brdf: {
    type: 'enum',
    values: ['classic', 'three'],
    default: 'classic',
    program: true,
    group: 'Model',
    label: 'reflection model (BRDF)',
    doc: "'classic': the lecture's model, no 1/π (c_light × max(n·l,0) × c_d, and s × c_light × c_s); 'three': MeshPhongMaterial's exact maths (Lambert with 1/π, normalised Blinn-Phong with Schlick Fresnel), so objects of both materials look alike in one scene.",
  },
  specularModel: {
    type: 'enum',
    values: ['blinn', 'phong'],
    default: 'blinn',
    program: true,
    group: 'Model',
    label: 'specular model',
    doc: "'blinn': (n·h)^p with the half vector; 'phong': (e·r)^p with the reflection vector.",
  },
  shading: {
    type: 'enum',
    values: ['fragment', 'vertex'],
    default: 'fragment',
    program: true,
    group: 'Model',
    label: 'shading (where lit)',
    doc: "'fragment': the model per pixel; 'vertex': per vertex, colour interpolated (Gouraud).",
  },
  space: {
    type: 'enum',
    values: ['view', 'world'],
    default: 'view',
    program: true,
    group: 'Model',
    label: 'lighting coordinates',
    doc: 'Coordinate system the lighting is computed in; both give the same image.',
  },
  twoSided: {
    type: 'boolean',
    default: false,
    program: true,
    group: 'Model',
    label: 'two-sided lighting |n·l|',
    doc: "The lecture's two-sided lighting: |n·l|, the normal turned towards each light. Setting it sets side to DoubleSide (three's side alone flips the normal of back faces instead).",
  },
  lightLoop: {
    type: 'enum',
    values: ['auto', 'uniform', 'unrolled'],
    default: 'auto',
    program: true,
    group: 'Model',
    label: 'light loop',
    doc: "'auto': a program made for what the scene holds (which light kinds, up to 16 lights unrolled, the shadows in use, clusters), compiled in the background while the general program draws the same picture, so no frame waits for a compile; 'uniform': the general program only, one program for every light set; 'unrolled': the count compiled in, as three does — one program per light count, compiled when it is first drawn.",
  },
  lightCulling: {
    type: 'enum',
    values: ['auto', 'clustered', 'off'],
    default: 'auto',
    program: true,
    group: 'Model',
    label: 'light culling',
    doc: "'clustered': lights of finite range (distance > 0) are binned on the CPU into screen tiles × depth slices, so a pixel pays only for the lights that reach it; 'off': every pixel loops over every light; 'auto': clustered from 32 lights of finite range (lightLoop 'auto' only).",
  },
  debugView: {
    type: 'enum',
    values: ['none', 'lightCount'],
    default: 'none',
    program: true,
    group: 'Model',
    label: 'debug view',
    doc: "'lightCount': paints each pixel by how many lights it evaluated (black 0, blue few, through green and yellow, to red at 32 or more; white past 64), to find out why a frame is slow.",
  },
  fixedLights: {
    type: 'list',
    item: FIXED_LIGHT_SCHEMA,
    max: 8,
    default: [],
    group: 'Lights',
    label: 'fixed lights',
    doc: "Lights that belong to the material, in 'view' or 'world' coordinates, added to the scene's lights.",
  },
} as const satisfies Schema;

export const PHONG_MODEL_SCHEMA = {
  ...LIGHTING_SCHEMA,
  vertexColors: {
    type: 'boolean',
    default: false,
    program: true,
    group: 'Colour source',
    label: 'vertex colours',
    doc: "Multiply c_d and c_a by the geometry's colour attribute.",
  },
  map: {
    type: 'texture',
    default: null,
    program: true,
    group: 'Colour source',
    label: 'colour map',
    doc: 'A texture that multiplies c_d and c_a (sRGB textures are decoded as three decodes colour maps).',
  },
} as const satisfies Schema;
