import { defineConfig } from 'vite';
import { glslWithoutComments } from './tools/build/glslComments';

// The library: ES modules, three left as a bare import for the user's bundler. One output
// module per source module (preserveModules), so that with "sideEffects": false in
// package.json a user's bundler drops whole modules the app does not use (the other
// materials, their GLSL). The entries, as package.json "exports" has them: 'shading-lab'
// (dist/index.js), 'shading-lab/reference' (dist/reference/index.js, the TypeScript twins
// of the GLSL), 'shading-lab/tsl' (dist/tsl.js, the GLSL library as TSL) and
// 'shading-lab/webgpu' (dist/webgpu.js, node materials for WebGPURenderer); 'three/webgpu' and
// 'three/tsl' stay bare imports like 'three'. Types: tsconfig.build.json, then
// scripts/fixDeclarations.mjs. The GLSL files ship without their comments (glslWithoutComments).
export default defineConfig({
  plugins: [glslWithoutComments()],
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    lib: {
      entry: { index: 'src/index.ts', 'reference/index': 'src/reference/index.ts', tsl: 'src/tsl/index.ts', webgpu: 'src/webgpu/index.ts' },
      formats: ['es'],
    },
    rollupOptions: {
      external: (id) => id === 'three' || id.startsWith('three/'),
      output: { preserveModules: true, preserveModulesRoot: 'src', entryFileNames: '[name].js' },
    },
    sourcemap: true,
    minify: false,
  },
});
