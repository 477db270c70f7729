import { CLUSTER_THRESHOLD, INLINE_LIGHTS, type ParamValue, type PhongModelMaterial } from '../../../index';

type Values = Record<string, ParamValue>;

/** What differs between the two sides, said on the page (the labels only name them). */
export function explain(compare: string, brdf: string, compensated: boolean, asLecture: boolean): string {
  const lines: string[] = [];
  if (compare === 'MeshPhongMaterial' && brdf === 'classic')
    lines.push(
      `classic ≠ three: three divides the diffuse term by π${compensated ? ' (its lights are × π here)' : ''}, its specular is normalised Blinn-Phong — (p/2 + 1)/(4π) with Schlick's Fresnel — and it has no ambient colour of its own (c_a is always the diffuse colour). Compare 'other brdf': ours with brdf 'three', MeshPhongMaterial's maths.`,
    );
  else if (compare === 'MeshPhongMaterial') lines.push("brdf 'three' is MeshPhongMaterial's maths (diffuse / π, normalised Blinn-Phong with Fresnel): the halves should match.");
  else if (compare === 'other brdf')
    lines.push("Right: brdf '" + (brdf === 'classic' ? 'three' : 'classic') + "'. 'three' divides the diffuse term by π and normalises the specular ((p/2 + 1)/(4π), Schlick's Fresnel), as MeshPhongMaterial; 'classic' is the lecture's model, no π.");
  else if (compare === 'directional vs point')
    lines.push('A directional light has one direction l for every point; a point light has its own l = normalize(lightPos − p) at each point p, and fades with distance: its highlight sits elsewhere and it lights less than half the sphere.');
  else if (compare === 'other frame')
    lines.push("The same numbers, given in view coordinates (they move with the camera) or in world coordinates (they stay in the scene): the same only while the camera sits at the world's origin looking down −z.");
  if (asLecture)
    lines.push(
      "Colours as the lecture's ShaderMaterial: the numbers written are the numbers lit and shown — no colour management. three's colour management instead decodes sRGB colours to linear (gamma ≈ 2.2), lights in linear space and encodes the sum for the screen: other numbers on screen for the same text.",
    );
  return lines.join(' ');
}

const described = (o: PhongModelMaterial, compare: unknown) =>
  `PhongModelMaterial — ${o.shading}, ${o.specularModel}${o.brdf === 'three' ? ", brdf 'three'" : ''}${
    compare === 'other twoSided' || o.twoSided ? (o.twoSided ? ', twoSided |n·l|' : ', max(n·l, 0)') : ''
  }${compare === 'other frame' && o.fixedLights.length ? `, light in ${o.fixedLights[0].frame} coordinates` : ''}`;

/** The two sides' labels. */
export function sideLabels(p: Values, ours: PhongModelMaterial, alt: PhongModelMaterial, compensated: boolean): [string, string] {
  const light = (k: string) => `(${[p[`${k}.x`], p[`${k}.y`], p[`${k}.z`]].join(', ')})`;
  if (p.compare === 'directional vs point') return [`directional light from ${light('dir')}`, `point light at ${light('point')}`];
  const right = p.compare === 'MeshPhongMaterial' ? `MeshPhongMaterial (three.js)${compensated ? ', lights × π' : ''}` : described(alt, p.compare);
  return [described(ours, p.compare), right];
}

/**
 * What a pixel pays for as lights are added, in three paragraphs (the Lighting page's "cost
 * against light count" section; the plot beside it is the lights bench's).
 */
export const LIGHT_COST_TEXT: readonly string[] = [
  "three's MeshPhongMaterial writes the scene's lights into its program and runs the lighting sum once per light at every pixel, near or far: a light that cannot reach a pixel still costs it a loop turn. So a frame's cost climbs in step with the number of lights, and a new number of lights means a new program.",
  "Ours first sorts the lights of finite range (distance > 0) on the CPU into clusters — screen tiles cut into depth slices — each keeping the list of lights whose sphere touches it. A pixel loops over its own cluster's list only, so it pays for the lights that reach it, not for the lights in the scene. Lights without a range and directional lights reach everywhere and stay in one global list.",
  `Which program runs matters too. The general program reads every light from a texture and draws any light set with no new compile. In the background, a program specialised to what the scene holds (its light kinds, its shadows, up to ${INLINE_LIGHTS} lights read directly, clusters when there are many) is compiled; when it is ready it takes over, showing the same picture for less. With few lights, clustering costs more than it saves, so it only starts at ${CLUSTER_THRESHOLD} lights of finite range.`,
];
