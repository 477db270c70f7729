import { defineConfig } from 'vite';

// The library: one ES module, three left as a bare import for the user's bundler.
export default defineConfig({
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    lib: { entry: 'src/index.ts', formats: ['es'], fileName: () => 'index.js' },
    rollupOptions: { external: (id) => id === 'three' || id.startsWith('three/') },
    sourcemap: true,
    minify: false,
  },
});
