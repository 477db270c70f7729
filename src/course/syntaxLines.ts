import type { EditorDiagnostic } from '../lab/core/codeEditor';

// The GLSL compiler reports a missing ';' (or ')') at the token after it — usually the first
// word of the next line — so the message lands one line after the fault. Where a syntax
// error's line has a previous code line that does not end a statement, the fault is there:
// the diagnostic moves up to it and says so.

const ENDS_STATEMENT = /[;{},]\s*$|^\s*#|^\s*$/;

function previousCodeLine(lines: readonly string[], line: number): number {
  for (let i = line - 2; i >= 0; i--) {
    const t = lines[i].replace(/\/\/.*$/, '').trim();
    if (t) return i + 1;
  }
  return 0;
}

export function placeSyntaxErrors(diagnostics: readonly EditorDiagnostic[], source: string): EditorDiagnostic[] {
  const lines = source.split('\n');
  return diagnostics.map((d) => {
    if (!/syntax error/.test(d.message)) return d;
    const prev = previousCodeLine(lines, d.line);
    if (!prev) return d;
    const text = lines[prev - 1].replace(/\/\/.*$/, '');
    if (ENDS_STATEMENT.test(text)) return d;
    return { ...d, line: prev, message: `${d.message} — this line does not end its statement: is a ';' missing at its end? (the compiler noticed on line ${d.line})` };
  });
}
