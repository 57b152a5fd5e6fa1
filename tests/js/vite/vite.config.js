// specgen-three is linked from packages/, where its own three.js is a dev
// dependency: one three.js in the bundle, the page's.
import { defineConfig } from 'vite';

export default defineConfig({
  resolve: { dedupe: ['three'] },
  build: { outDir: 'dist', emptyOutDir: true, reportCompressedSize: false },
});
