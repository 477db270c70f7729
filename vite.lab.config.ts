import { defineConfig } from 'vite';

// The lab: a static site rooted at src/lab.
export default defineConfig({
  root: 'src/lab',
  base: './',
  server: { host: '127.0.0.1', port: 5173, open: false },
  build: { outDir: '../../dist-lab', emptyOutDir: true },
});
