// Every link of the README and the docs (docs/**/*.md) points at something that is there: a
// relative link at a file of the repository (and a #fragment at one of its headings), a link
// into the lab (http://127.0.0.1:5173/#/<page>?demo=<id>, what `npm start` serves) at a page
// of src/lab/pages and one of its demos. And the lab's "Notes" links (a page's `notes`, a
// note imported as ?url&no-inline) point at notes that exist.
import { describe, expect, it } from 'vitest';
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';

const ROOT = resolve(__dirname, '../..');
const LAB = 'http://127.0.0.1:5173/';

function markdownFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return markdownFiles(path);
    return name.endsWith('.md') ? [path] : [];
  });
}
const FILES = [join(ROOT, 'README.md'), ...markdownFiles(join(ROOT, 'docs'))];

/** The text without code: fenced blocks and inline code spans name files, they do not link them. */
const withoutCode = (md: string) => md.replace(/^(```|~~~)[^\n]*\n[\s\S]*?^\1[ \t]*$/gm, '').replace(/`[^`\n]*`/g, '');

/** Markdown links and images, reference definitions, and the src/href of inline HTML. */
function linksOf(md: string): string[] {
  const text = withoutCode(md);
  const found: string[] = [];
  for (const m of text.matchAll(/!?\[(?:[^\][]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+"[^"]*")?\s*\)/g)) found.push(m[1]);
  for (const m of text.matchAll(/^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s|$)/gm)) found.push(m[1]);
  for (const m of text.matchAll(/\s(?:src|href)\s*=\s*"([^"]+)"/g)) found.push(m[1]);
  return found;
}

/** GitHub's anchor for a heading: lower case, punctuation dropped, spaces as hyphens. */
const slug = (heading: string) =>
  heading
    .trim()
    .toLowerCase()
    .replace(/[^\p{L}\p{N}\s_-]/gu, '')
    .replace(/\s/g, '-');
const anchorsOf = (md: string) => new Set([...withoutCode(md).matchAll(/^#{1,6}\s+(.+?)\s*#*\s*$/gm)].map((m) => slug(m[1].replace(/[*_]/g, ''))));

/** What is wrong with a link into the lab, or null. */
function labProblem(url: string): string | null {
  const route = url.slice(LAB.length);
  const m = /^#\/([\w-]+)(?:\?(.*))?$/.exec(route);
  if (!m) return `${url}: not a lab route (#/<page>?…)`;
  const [, pageId, query] = m;
  const index = join(ROOT, 'src/lab/pages', pageId, 'index.ts');
  if (!existsSync(index)) return `${url}: the lab has no page "${pageId}" (src/lab/pages/${pageId}/index.ts)`;
  const demo = new URLSearchParams(query ?? '').get('demo');
  if (demo === null) return null;
  const presets = join(ROOT, 'src/lab/pages', pageId, 'presets.ts');
  if (!existsSync(presets) || !readFileSync(presets, 'utf8').includes(`id: '${demo}'`)) return `${url}: the ${pageId} page has no demo "${demo}"`;
  return null;
}

/** What is wrong with one link of `file`, or null (links to other sites are not followed). */
function problem(file: string, target: string): string | null {
  if (target.startsWith(LAB)) return labProblem(target);
  if (/^[a-z][a-z0-9+.-]*:/i.test(target)) return null;
  const [pathPart, fragment] = target.split('#');
  const path = pathPart ? resolve(dirname(file), decodeURIComponent(pathPart)) : file;
  if (!path.startsWith(ROOT + '/') && path !== ROOT) return `${target}: outside the repository`;
  if (!existsSync(path)) return `${target}: no such file (${relative(ROOT, path)})`;
  if (fragment && path.endsWith('.md') && !anchorsOf(readFileSync(path, 'utf8')).has(fragment)) return `${target}: ${relative(ROOT, path)} has no heading #${fragment}`;
  return null;
}

describe('links of the README and the docs', () => {
  it('finds the README, the docs and the notes, and links in them', () => {
    const names = FILES.map((f) => relative(ROOT, f));
    expect(names).toContain('README.md');
    expect(names.filter((n) => n.startsWith('docs/notes/')).length).toBeGreaterThanOrEqual(14);
    expect(linksOf(readFileSync(join(ROOT, 'README.md'), 'utf8')).length).toBeGreaterThan(10);
  });

  for (const file of FILES) {
    it(`every link of ${relative(ROOT, file)} points at something in the repository`, () => {
      const bad = linksOf(readFileSync(file, 'utf8'))
        .map((t) => problem(file, t))
        .filter((p): p is string => p !== null);
      expect(bad).toEqual([]);
    });
  }

  it('the parser sees what it must: links, images, HTML and references, not code', () => {
    const md = '[a](x.md) ![b](img/y.png) <img src="z.png"> [r]: ref.md\n`[no](code.md)`\n```\n[no](block.md)\n```\n[t](t.md "title")';
    expect(linksOf(md)).toEqual(['x.md', 'img/y.png', 't.md', 'z.png']);
    expect(linksOf('[r]: ref.md')).toEqual(['ref.md']);
    expect(problem(join(ROOT, 'README.md'), 'docs/nothing-here.md')).toMatch(/no such file/);
    expect(problem(join(ROOT, 'README.md'), '#no-such-heading')).toMatch(/no heading/);
    expect(labProblem(`${LAB}#/lighting?demo=no-such-demo`)).toMatch(/no demo "no-such-demo"/);
    expect(labProblem(`${LAB}#/nowhere`)).toMatch(/no page "nowhere"/);
  });

  it('each note links the lab, and the README does not point at the course material outside the repository', () => {
    for (const f of FILES.filter((p) => p.includes('/docs/notes/'))) expect(readFileSync(f, 'utf8'), relative(ROOT, f)).toContain(`${LAB}#/`);
    const readme = readFileSync(join(ROOT, 'README.md'), 'utf8');
    expect(readme).not.toMatch(/lecture-shaders\.md|DESIGN\.md/);
  });

  it("the lab's Notes links (a page's `notes`) point at notes that exist", () => {
    const pages = readdirSync(join(ROOT, 'src/lab/pages')).filter((d) => existsSync(join(ROOT, 'src/lab/pages', d, 'index.ts')));
    let linked = 0;
    for (const id of pages) {
      const index = join(ROOT, 'src/lab/pages', id, 'index.ts');
      const text = readFileSync(index, 'utf8');
      const m = /^import (\w+) from '([^']+\.md)\?url&no-inline';$/m.exec(text);
      if (!m) continue;
      expect(text, `the ${id} page gives the note it imports as its notes`).toMatch(new RegExp(`^  notes(: ${m[1]})?,$`, 'm'));
      linked++;
      const target = resolve(dirname(index), m[2]);
      expect(relative(ROOT, target), `the ${id} page's notes`).toMatch(/^docs\/notes\/[\w-]+\.md$/);
      expect(existsSync(target), `the ${id} page's notes: ${relative(ROOT, target)}`).toBe(true);
    }
    expect(linked).toBeGreaterThanOrEqual(8);
  });
});
