// shading-lab — the command line: render a lab page to PNG with options from the same
// schemas as the lab's controls and URL, list those options, serve the lab, run benchmarks.
//   npm run cli -- render lighting --m.shininess 80 --m.specularModel phong --out sphere.png
//   npm run cli -- options lighting
import { spawn } from 'node:child_process';
import { readdirSync } from 'node:fs';
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { findChromium, LAUNCH_ARGS } from '../../scripts/chromium.mjs';
import { REPO_ROOT, startViteServer } from '../browser/server';
import type { LabPage } from '../../src/lab/core/page';
import { describeOptions, flagsToQuery } from './flags';

const USAGE = `usage: shading-lab <command>
  render <page> [--option value …] [--out file.png] [--width 1280] [--height 800]
                        render a lab page (its demo state from the flags) to a PNG
  options [page]        list every page's options (the flags of render)
  serve                 serve the lab (same as npm start)
  bench [name …]        run benchmarks (same as npm run bench)`;

function fail(message: string, code = 2): never {
  console.error(message);
  process.exit(code);
}

function run(cmd: string, args: string[]): Promise<number> {
  return new Promise((resolve) => spawn(cmd, args, { stdio: 'inherit', cwd: REPO_ROOT }).on('exit', (c) => resolve(c ?? 1)));
}

/** The pages, loaded through Vite (their materials import GLSL files, which plain Node cannot). */
async function loadPages(server: Awaited<ReturnType<typeof startViteServer>>['server']): Promise<LabPage[]> {
  const dirs = readdirSync(join(REPO_ROOT, 'src/lab/pages'));
  const pages: LabPage[] = [];
  for (const d of dirs) {
    const mod = (await server.ssrLoadModule(`/src/lab/pages/${d}/index.ts`)) as { page?: LabPage };
    if (mod.page) pages.push(mod.page);
  }
  return pages.sort((a, b) => a.order - b.order);
}

/** Takes out the render command's own flags, leaving the page's. */
function ownFlags(args: string[]) {
  const own: Record<string, string> = { out: 'shading-lab.png', width: '1280', height: '800' };
  const rest: string[] = [];
  for (let i = 0; i < args.length; i++) {
    const m = /^--(out|width|height)(?:=(.*))?$/.exec(args[i]);
    if (!m) rest.push(args[i]);
    else own[m[1]] = m[2] ?? args[++i] ?? '';
  }
  for (const k of ['width', 'height']) if (!/^\d+$/.test(own[k]) || Number(own[k]) < 64 || Number(own[k]) > 4096) fail(`--${k} must be a whole number of pixels from 64 to 4096; got ${JSON.stringify(own[k])}`);
  return { own, rest };
}

async function main(argv: string[]): Promise<void> {
  const [command, ...args] = argv;
  if (command === 'serve') process.exit(await run('npx', ['vite', '--config', 'vite.lab.config.ts']));
  if (command === 'bench') process.exit(await run('npx', ['tsx', 'bench/run.ts', ...args]));
  if (command !== 'render' && command !== 'options') fail(USAGE, command === undefined || command === '--help' ? 0 : 2);

  const { server, url } = await startViteServer();
  try {
    const pages = await loadPages(server);
    const ids = pages.map((p) => p.id).join(', ');
    if (command === 'options') {
      for (const p of pages.filter((p) => !args[0] || p.id === args[0])) console.log([`${p.id} — ${p.title}`, ...describeOptions(p.schemas ?? [])].join('\n'));
      return;
    }
    const [id, ...rest] = args;
    const page = pages.find((p) => p.id === id);
    if (!page) fail(`render: unknown page ${JSON.stringify(id ?? '')}; pages: ${ids}`);
    const { own, rest: pageArgs } = ownFlags(rest);
    const { query, errors } = flagsToQuery(pageArgs, page.schemas ?? []);
    if (errors.length) fail(errors.map((e) => `render ${page.id}: ${e}`).join('\n'));
    const executablePath = findChromium();
    if (!executablePath) fail('render needs Chromium: apt-get install chromium, or set CHROME_PATH', 1);
    const browser = await chromium.launch({ executablePath, args: LAUNCH_ARGS, headless: true });
    try {
      const tab = await browser.newPage({ viewport: { width: Number(own.width), height: Number(own.height) } });
      const pageErrors: string[] = [];
      tab.on('pageerror', (e) => pageErrors.push(e.message));
      await tab.goto(`${url}/src/lab/index.html#/${page.id}?${query}`);
      await tab.waitForSelector('.lab-viewport canvas');
      await tab.waitForTimeout(1500);
      const status = (await tab.locator('.lab-status').textContent())?.trim();
      if (pageErrors.length || status) fail(`render ${page.id}: ${[...pageErrors, status].filter(Boolean).join('; ')}`, 1);
      await tab.locator('.lab-viewport').screenshot({ path: own.out });
      console.log(`wrote ${own.out}`);
    } finally {
      await browser.close();
    }
  } finally {
    await server.close();
  }
}

await main(process.argv.slice(2));
