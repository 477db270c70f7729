// The course's order: the lecture's sections, as the exercises' `section` names them. The
// built-in course is sorted by this list (stable: within a section, the files' order);
// an exercise whose section is not here comes after all that are.
export const SECTIONS: readonly string[] = [
  'Diffuse Lighting Shader',
  'Diffuse and Ambient',
  'Phong Model',
  'An Alternate Way to Compute',
  'The Phong Lighting Model',
  'Designing Materials',
  'Where do those values come from?',
  'Where to implement lighting?',
  'Light Geometry 2: Point Light',
  'Light Geometry2b: Point Light',
  'What coordinate system?',
  'Transformations of Normals',
  "What if we want to use THREE's lights",
  'Getting the color from a texture',
  'How does it know how to filter?',
  'Adjusting Filtering',
  'Use Built-Ins, not Conditionals',
  'A Shader... Stripes',
  'Step vs. SmoothStep',
  'Too much of a good thing?',
  'fwidth: just right!',
  'Smoothstep handles texture Magnification',
];

/** Stable sort by section; unknown or missing sections last, in their given order. */
export function inLectureOrder<T extends { section?: string }>(exercises: readonly T[]): T[] {
  const rank = (e: T) => {
    const i = e.section === undefined ? -1 : SECTIONS.indexOf(e.section);
    return i < 0 ? SECTIONS.length : i;
  };
  return exercises.map((e, i) => ({ e, i })).sort((a, b) => rank(a.e) - rank(b.e) || a.i - b.i).map((x) => x.e);
}
