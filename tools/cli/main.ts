// shading-lab — the command line: render any lab page to PNG with options from the same
// schemas as the lab's controls and URL, list those options, serve the lab, run benchmarks.
//   npm run cli -- render procedural --m.pattern checker --out checker.png
//   npm run cli -- render lighting --demo gouraud --m.shininess 80
//   npm run cli -- options textures
import { spawn } from 'node:child_process';
import { writeFileSync } from 'node:fs';
import { chromium } from 'playwright-core';
import { LabViewError, renderLabView } from '../browser/labView';
import { REPO_ROOT, startBrowserServer, startViteServer } from '../browser/server';
import type { LabPage } from '../../src/lab/core/page';
import { describeDemos, describeOptions } from './flags';
import { renderRequest } from './renderRequest';
import { checkExercisesFile } from './exercisesCheck';

const USAGE = `usage: npm run cli -- <command>
  render <page> [--demo id] [--option value …] [--out file.png] [--width 1280] [--height 800]
                        render a lab page's view to a PNG: the demo's state, then the flags over it
  options [page]        list a page's options (the flags of render) and demos; every page without one
  exercises check <file | built-in>
                        validate an exercise set, then grade it: each solution must pass, each
                        starter and mistake must fail (a mistake with its own message);
                        built-in: the lab's own course (src/course/sets, extra/ included)
  serve                 serve the lab (same as npm start)
  bench [name …]        run benchmarks (same as npm run bench)`;

/** A failure the user can fix: printed without a stack, exit code 2 (bad input) or 1 (could not render). */
class CliError extends Error {
  constructor(
    message: string,
    readonly code = 2,
  ) {
    super(message);
  }
}

function run(cmd: string, args: string[]): Promise<number> {
  return new Promise((resolve) => spawn(cmd, args, { stdio: 'inherit', cwd: REPO_ROOT }).on('exit', (c) => resolve(c ?? 1)));
}

function pageById(pages: LabPage[], id: string | undefined, command: string): LabPage {
  const page = pages.find((p) => p.id === id);
  if (!page) throw new CliError(`${command}: unknown page ${JSON.stringify(id ?? '')}; pages: ${pages.map((p) => p.id).join(', ')}`);
  return page;
}

function printOptions(pages: LabPage[], id: string | undefined): void {
  const chosen = id === undefined ? pages : [pageById(pages, id, 'options')];
  const text = chosen.map((p) => [`${p.id} — ${p.title}`, ...describeOptions(p.schemas ?? []), ...describeDemos(p.presets ?? [])].join('\n'));
  console.log(text.join('\n\n'));
}

async function render(pages: LabPage[], baseURL: string, args: string[]): Promise<void> {
  const [id, ...rest] = args;
  const page = pageById(pages, id, 'render');
  const { request, errors } = renderRequest(page, rest);
  if (!request) throw new CliError(errors.map((e) => (e.startsWith('render') ? e : `render ${page.id}: ${e}`)).join('\n'));
  const server = await startBrowserServer();
  try {
    const browser = await chromium.connect(server.wsEndpoint());
    const png = await renderLabView(browser, { baseURL, pageId: page.id, query: request.query, width: request.width, height: request.height }).catch((e: unknown) => {
      throw e instanceof LabViewError ? new CliError(`render ${page.id}: ${e.message}`, 1) : e;
    });
    writeFileSync(request.out, png);
    console.log(`wrote ${request.out} (${request.width}×${request.height}, #/${page.id}?${request.query})`);
  } finally {
    await server.close();
  }
}

async function exercises(args: string[]): Promise<number> {
  const [sub, file, ...extra] = args;
  if (sub !== 'check' || !file || extra.length) throw new CliError('usage: npm run cli -- exercises check <file | built-in>');
  const { server, url } = await startViteServer();
  try {
    const r = await checkExercisesFile(file, url);
    (r.code === 0 ? console.log : console.error)(r.lines.join('\n'));
    return r.code;
  } finally {
    await server.close();
  }
}

async function main(argv: string[]): Promise<number> {
  const [command, ...args] = argv;
  if (command === 'serve') return run('npx', ['vite', '--config', 'vite.lab.config.ts']);
  if (command === 'bench') return run('npx', ['tsx', 'bench/run.ts', ...args]);
  if (command === 'exercises') return exercises(args);
  if (command !== 'render' && command !== 'options') {
    const help = command === undefined || command === '--help' || command === 'help';
    (help ? console.log : console.error)(USAGE);
    return help ? 0 : 2;
  }
  const { server, url } = await startViteServer();
  try {
    // The pages load through Vite (they import GLSL and CSS), discovered as the lab discovers them.
    const { labPages } = (await server.ssrLoadModule('/tools/cli/labPages.ts')) as typeof import('./labPages');
    if (command === 'options') printOptions(labPages, args[0]);
    else await render(labPages, url, args);
    return 0;
  } finally {
    await server.close();
  }
}

try {
  process.exitCode = await main(process.argv.slice(2));
} catch (e) {
  if (!(e instanceof CliError)) throw e;
  console.error(e.message);
  process.exitCode = e.code;
}
