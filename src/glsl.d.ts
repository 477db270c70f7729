// GLSL sources are plain files imported as strings; Vite inlines them at build time.
declare module '*.glsl?raw' {
  const source: string;
  export default source;
}
