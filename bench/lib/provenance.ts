// Where a benchmark's figures come from: the commit (and whether the tree had local changes),
// the date, the browser, the WebGL renderer the bench page got, Node and the CPUs. Every
// bench ends its markdown with this block and writes it into its JSON beside the markdown.
import { execFileSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { availableParallelism, cpus, loadavg, platform, release } from 'node:os';
import type { Browser, Page } from 'playwright-core';
import { findChromium } from '../../scripts/chromium.mjs';
import { REPO_ROOT } from '../../tools/browser/server';

export interface GitState {
  commit: string | null;
  /** true when `git status --porcelain` listed anything when the run started. */
  dirty: boolean | null;
  /** The paths it listed (at most 20), and how many there were. */
  changedPaths: string[];
  changedCount: number;
  /** sha1 of `git diff HEAD` (tracked changes), to tell two dirty trees apart. */
  diffSha1: string | null;
}

export interface WebGLInfo {
  /** UNMASKED_RENDERER_WEBGL from WEBGL_debug_renderer_info, else RENDERER. */
  renderer: string;
  rendererSource: 'WEBGL_debug_renderer_info' | 'RENDERER';
  vendor: string;
  version: string;
  timerQuery: boolean;
}

export interface Provenance extends GitState {
  /** When the result was written (ISO 8601). */
  date: string;
  /** When the run started (ISO 8601). */
  runStarted: string;
  chromium: string;
  chromiumPath: string | null;
  webgl: WebGLInfo | null;
  node: string;
  cpus: number;
  cpuModel: string;
  platform: string;
  /** os.loadavg() (1, 5, 15 minutes) when the result was written: other work on the machine skews timings. */
  loadAverage: number[];
}

const git = (...args: string[]): string | null => {
  try {
    return execFileSync('git', args, { cwd: REPO_ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'], maxBuffer: 64 << 20 });
  } catch {
    return null;
  }
};

/** The working tree's state; read when the run starts, before any result is written. */
export function gitState(): GitState {
  const commit = git('rev-parse', 'HEAD')?.trim() || null;
  const status = git('status', '--porcelain');
  const lines = status === null ? [] : status.split('\n').filter(Boolean);
  const diff = git('diff', 'HEAD');
  return {
    commit,
    dirty: status === null ? null : lines.length > 0,
    changedPaths: lines.slice(0, 20).map((l) => l.slice(3)),
    changedCount: lines.length,
    diffSha1: diff ? createHash('sha1').update(diff).digest('hex') : null,
  };
}

/** The WebGL2 renderer strings as a page of the bench sees them. */
export async function webglInfo(page: Page): Promise<WebGLInfo | null> {
  return page.evaluate(() => {
    const gl = document.createElement('canvas').getContext('webgl2');
    if (!gl) return null;
    const dbg = gl.getExtension('WEBGL_debug_renderer_info');
    const unmasked = dbg ? (gl.getParameter(dbg.UNMASKED_RENDERER_WEBGL) as string | null) : null;
    const info = {
      renderer: unmasked || String(gl.getParameter(gl.RENDERER)),
      rendererSource: (unmasked ? 'WEBGL_debug_renderer_info' : 'RENDERER') as 'WEBGL_debug_renderer_info' | 'RENDERER',
      vendor: String(dbg ? gl.getParameter(dbg.UNMASKED_VENDOR_WEBGL) : gl.getParameter(gl.VENDOR)),
      version: String(gl.getParameter(gl.VERSION)),
      timerQuery: gl.getExtension('EXT_disjoint_timer_query_webgl2') !== null,
    };
    gl.getExtension('WEBGL_lose_context')?.loseContext();
    return info;
  });
}

/** browser.version(), or `chromium --version` where that fails. */
export function chromiumVersion(browser: Browser): { version: string; path: string | null } {
  const path = findChromium();
  try {
    return { version: browser.version(), path };
  } catch {
    try {
      return { version: path ? execFileSync(path, ['--version'], { encoding: 'utf8' }).trim() : 'unknown', path };
    } catch {
      return { version: 'unknown', path };
    }
  }
}

/** Everything but the date; the date is stamped when a result is written. */
export function provenanceOf(g: GitState, runStarted: string, chromium: { version: string; path: string | null }, webgl: WebGLInfo | null): Omit<Provenance, 'date'> {
  const list = cpus();
  return {
    ...g,
    runStarted,
    chromium: chromium.version,
    chromiumPath: chromium.path,
    webgl,
    node: process.version,
    cpus: typeof availableParallelism === 'function' ? availableParallelism() : list.length,
    cpuModel: list[0]?.model?.trim() ?? 'unknown',
    platform: `${platform()} ${release()}`,
    loadAverage: loadavg().map((x) => Math.round(x * 100) / 100),
  };
}

/** The block every results markdown ends with. */
export function provenanceMarkdown(p: Provenance): string {
  const tree =
    p.dirty === null
      ? 'unknown (git failed)'
      : p.dirty
        ? `**dirty** at the start of the run: ${p.changedCount} path${p.changedCount === 1 ? '' : 's'} changed (${p.changedPaths.slice(0, 8).map((x) => `\`${x}\``).join(', ')}${p.changedCount > 8 ? ', …' : ''})${p.diffSha1 ? `, \`git diff HEAD\` sha1 ${p.diffSha1.slice(0, 12)}` : ''}`
        : 'clean';
  const gl = p.webgl ? `${p.webgl.renderer} (${p.webgl.rendererSource}; ${p.webgl.version}; timer query ${p.webgl.timerQuery ? 'available' : 'not available'})` : 'no WebGL2 context';
  return [
    '## Provenance',
    '',
    `- commit: \`${p.commit ?? 'unknown'}\`, tree ${tree}`,
    `- date: ${p.date} (run started ${p.runStarted})`,
    `- browser: Chromium ${p.chromium}${p.chromiumPath ? ` (${p.chromiumPath})` : ''}, headless`,
    `- WebGL renderer: ${gl}`,
    `- Node ${p.node}, ${p.cpus} CPU${p.cpus === 1 ? '' : 's'} (${p.cpuModel}), ${p.platform}; load average ${p.loadAverage.join(' / ')} (1 / 5 / 15 min) when written`,
    '',
  ].join('\n');
}

/** Minimal view of BenchContext, so this file does not import it (context.ts imports this one). */
interface ResultWriter {
  writeResult(file: string, content: string | Uint8Array): string;
  provenance(): Promise<Provenance>;
}

/**
 * Writes bench/results/<name>.md (the markdown, then the provenance block) and, where `data` is
 * given, bench/results/<name>.json ({ bench, provenance, ...data }). Returns the markdown written.
 */
export async function writeBenchResults(ctx: ResultWriter, name: string, markdown: string, data?: Record<string, unknown>): Promise<string> {
  const p = await ctx.provenance();
  const md = `${markdown.trimEnd()}\n\n${provenanceMarkdown(p)}`;
  ctx.writeResult(`${name}.md`, md);
  if (data) ctx.writeResult(`${name}.json`, `${JSON.stringify({ bench: name, provenance: p, ...data }, null, 2)}\n`);
  return md;
}
