// Exposes every function exported by the given scene modules as window.sl.scenes[name],
// for the Node side to call through page.evaluate (tests and benchmarks alike).
type Scene = (args: unknown) => unknown;

export function registerScenes(modules: Record<string, Record<string, unknown>>): void {
  const scenes: Record<string, Scene> = {};
  for (const [file, mod] of Object.entries(modules)) {
    for (const [name, fn] of Object.entries(mod)) {
      if (typeof fn !== 'function') continue;
      if (scenes[name]) throw new Error(`scene ${name} is exported twice (${file})`);
      scenes[name] = fn as Scene;
    }
  }
  (window as unknown as { sl: unknown }).sl = { ready: true, scenes };
}
