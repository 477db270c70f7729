import { describeDiagnostics } from '../../core/glslErrors';
import { parseUniformControls } from '../../core/uniformControls';
import type { SessionCore } from './session';

/**
 * Compiles the session's texts and shows the verdict: marks in the editor and a log line on
 * failure (the last good shader keeps drawing), the uniforms' controls and the URL on success.
 * The layout's data-compiles / data-compile attributes ('ok', 'error', 'guard': loops too long)
 * are the page's signal that it is done.
 */
export async function compileAndShow(s: SessionCore): Promise<void> {
  const { d } = s;
  const t = s.target!;
  const texts = { ...s.texts }; // the user may type on while it compiles
  const { controls, problems } = parseUniformControls([texts.vertex, texts.fragment], t.reserved);
  // The values the panel will show, in the uniforms before the check draws (see writeAll).
  const kept = s.panel.values();
  const same = (c: (typeof controls)[number]) => JSON.stringify(kept.get(c.name)?.control) === JSON.stringify(c);
  const undo = s.writer.writeAll(controls.map((c) => ({ control: c, value: same(c) ? kept.get(c.name)!.value : c.value })));
  const result = await s.compiler.compile(texts, undo);
  if (s.disposed) return;
  d.layout.root.dataset.compiles = String(++s.compiles);
  d.layout.root.dataset.compile = result.ok ? 'ok' : result.guard ? 'guard' : 'error';
  d.layout.log.classList.toggle('has-error', !result.ok);
  if (!result.ok) {
    s.diagnostics = result.diagnostics;
    const failed = result.failure.stage;
    if (result.guard) {
      d.layout.log.textContent = `${result.failure.log} Still drawing the last good shader.`;
      d.ctx.report([...s.notices, result.failure.log]);
    } else {
      const where = failed === 'link' ? 'The shaders did not link' : `The ${failed} shader did not compile`;
      const lines = describeDiagnostics(result.diagnostics[failed === 'vertex' ? 'vertex' : 'fragment']);
      d.layout.log.textContent = `${where} — still drawing the last good one.\n${lines}`;
      d.ctx.report([...s.notices, `${where}: ${lines.split('\n')[0]}`]);
    }
    // Nothing good yet (a link made with a broken edit): draw the starting shaders meanwhile.
    if (!s.compiler.lastGood()) await s.compiler.compile(t.originals());
  } else {
    s.diagnostics = { vertex: [], fragment: [] };
    s.showing = true;
    try {
      s.panel.show(controls);
    } finally {
      s.showing = false;
    }
    d.layout.log.textContent = `Compiled. ${controls.length} uniform control${controls.length === 1 ? '' : 's'}; orbit with the mouse.`;
    d.ctx.report([...s.notices, ...problems, ...s.edits.save(t.originals(), texts)]);
  }
  s.notices = [];
  s.editor.setDiagnostics(s.diagnostics[s.stage]);
}
