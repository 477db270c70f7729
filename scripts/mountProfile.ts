// npx tsx scripts/mountProfile.ts <page> [first|remount|leave]: where a lab page's mount spends its long
// tasks (leave: what going from it to the Teacher page costs). A CPU profile (1 ms samples) from the navigation to 1 s after the rendered signal, cut
// into runs of busy samples (a run ≈ a task); for each run over 50 ms, the functions that take
// most of it (inclusive). For finding what to split, not a measure: the bench is that.
import { chromium } from 'playwright-core';
import { startBrowserServer, startViteServer } from '../tools/browser/server';

interface Node { id: number; callFrame: { functionName: string; url: string; lineNumber: number }; children?: number[] }
interface Profile { nodes: Node[]; samples: number[]; timeDeltas: number[] }

const [id = 'scene', mode = 'first'] = process.argv.slice(2);
const { server, url } = await startViteServer();
const bs = await startBrowserServer();
const browser = await chromium.connect(bs.wsEndpoint());
try {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const tab = await context.newPage();
  // Vite's first transform of every module: one untimed load.
  await tab.goto(`${url}/src/lab/index.html#/${id}`, { waitUntil: 'commit', timeout: 180_000 });
  await tab.waitForFunction((pid) => document.body?.dataset.rendered === pid, id, { timeout: 180_000 });
  const cdp = await context.newCDPSession(tab);
  await cdp.send('Profiler.enable');
  await cdp.send('Profiler.setSamplingInterval', { interval: 1000 });
  if (mode === 'leave') {
    // from this page to the Teacher page (no WebGL of its own): what leaving the page costs
    await cdp.send('Profiler.start');
    await tab.evaluate(() => (delete document.body.dataset.rendered, (location.hash = '#/teacher')));
  } else if (mode === 'remount') {
    await tab.evaluate(() => (location.hash = '#/teacher'));
    await tab.waitForFunction(() => document.body?.dataset.rendered === 'teacher', null, { timeout: 180_000 });
    await cdp.send('Profiler.start');
    await tab.evaluate((pid) => (delete document.body.dataset.rendered, (location.hash = `#/${pid}`)), id);
  } else {
    await cdp.send('Profiler.start');
    await tab.goto(`${url}/src/lab/index.html?x=${Date.now()}#/${id}`, { waitUntil: 'commit', timeout: 180_000 });
  }
  await tab.waitForFunction((pid) => document.body?.dataset.rendered === pid, mode === 'leave' ? 'teacher' : id, { timeout: 180_000 });
  await tab.waitForTimeout(1000);
  const { profile } = (await cdp.send('Profiler.stop')) as unknown as { profile: Profile };
  const byId = new Map(profile.nodes.map((n) => [n.id, n]));
  const parent = new Map<number, number>();
  for (const n of profile.nodes) for (const c of n.children ?? []) parent.set(c, n.id);
  const name = (n: Node) => `${n.callFrame.functionName || '(anon)'} ${n.callFrame.url.replace(/^.*\/(src|node_modules)\//, '$1/').replace(/\?.*$/, '')}:${n.callFrame.lineNumber + 1}`;
  const idle = (n: Node) => ['(idle)', '(program)', '(root)'].includes(n.callFrame.functionName);
  let t = 0;
  interface Run { start: number; ms: number; incl: Map<string, number>; self: Map<string, number> }
  let run = null as Run | null;
  const runs: Run[] = [];
  for (let i = 0; i < profile.samples.length; i++) {
    const dt = (profile.timeDeltas[i + 1] ?? 0) / 1000;
    const node = byId.get(profile.samples[i])!;
    if (idle(node)) {
      if (run) runs.push(run);
      run = null;
    } else {
      run ??= { start: t, ms: 0, incl: new Map(), self: new Map() };
      run.ms += dt;
      run.self.set(name(node), (run.self.get(name(node)) ?? 0) + dt);
      const seen = new Set<string>();
      for (let n: Node | undefined = node; n; n = byId.get(parent.get(n.id) ?? -1)) {
        const k = name(n);
        if (!seen.has(k)) run.incl.set(k, (run.incl.get(k) ?? 0) + dt);
        seen.add(k);
      }
    }
    t += dt;
  }
  if (run) runs.push(run);
  const top = (m: Map<string, number>, n: number) => [...m].sort((a, b) => b[1] - a[1]).slice(0, n).map(([k, v]) => `    ${v.toFixed(0).padStart(5)} ms  ${k}`).join('\n');
  for (const r of runs.filter((x) => x.ms > 50)) console.log(`run at ${r.start.toFixed(0)} ms: ${r.ms.toFixed(0)} ms\n  inclusive:\n${top(r.incl, 25)}\n  self:\n${top(r.self, 8)}`);
} finally {
  await browser.close();
  await bs.close();
  await server.close();
}
