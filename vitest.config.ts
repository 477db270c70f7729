import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['test/**/*.test.ts'],
    globalSetup: ['test/browser/harness/globalSetup.ts'],
    testTimeout: 180_000,
    hookTimeout: 180_000,
    // SwiftShader renders on the CPU: two files at a time is what two cores take.
    maxWorkers: 2,
  },
});
