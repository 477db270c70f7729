/**
 * The light-count debug view's colours (debugView 'lightCount'), in display (sRGB) values:
 * a stop per light count, blended linearly between stops, white past the last one. The lab's
 * legend is drawn from the same list.
 */
export const LIGHT_COUNT_RAMP: readonly { count: number; color: readonly [number, number, number] }[] = [
  { count: 0, color: [0, 0, 0] },
  { count: 1, color: [0.1, 0.14, 0.5] },
  { count: 4, color: [0.12, 0.53, 0.9] },
  { count: 8, color: [0.0, 0.74, 0.6] },
  { count: 16, color: [0.55, 0.85, 0.2] },
  { count: 32, color: [1.0, 0.76, 0.03] },
  { count: 64, color: [0.9, 0.1, 0.1] },
];

const vec3 = (c: readonly number[]) => `vec3(${c.map((x) => x.toFixed(3)).join(', ')})`;

/** `vec3 slLightCountColor(float count)`: the ramp above, as the shader paints it. */
export const LIGHT_COUNT_COLOR = /* glsl */ `
vec3 slLightCountColor(float count) {
  vec3 c = ${vec3(LIGHT_COUNT_RAMP[0].color)};
${LIGHT_COUNT_RAMP.slice(1)
  .map((s, i) => {
    const a = LIGHT_COUNT_RAMP[i];
    return `  c = mix(c, ${vec3(s.color)}, clamp((count - ${a.count.toFixed(1)}) / ${(s.count - a.count).toFixed(1)}, 0.0, 1.0));`;
  })
  .join('\n')}
  return mix(c, vec3(1.0), step(${(LIGHT_COUNT_RAMP[LIGHT_COUNT_RAMP.length - 1].count + 0.5).toFixed(1)}, count));
}
`;
