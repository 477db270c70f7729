import { describe, expect, it } from 'vitest';
import { placeSyntaxErrors } from '../../src/course/syntaxLines';

describe('placeSyntaxErrors', () => {
  const src = 'void main() {\n  float x = 1.0\n  // note\n  gl_FragColor = vec4(x);\n}';
  it('moves a syntax error up to the code line that does not end its statement', () => {
    const [d] = placeSyntaxErrors([{ line: 4, message: "'gl_FragColor' : syntax error", severity: 'error' }], src);
    expect(d.line).toBe(2);
    expect(d.message).toBe("'gl_FragColor' : syntax error — this line does not end its statement: is a ';' missing at its end? (the compiler noticed on line 4)");
  });
  it('leaves other errors, and syntax errors after a complete statement, where they are', () => {
    const ok = 'void main() {\n  float x = 1.0;\n  gl_FragColor = vec4(x) +;\n}';
    expect(placeSyntaxErrors([{ line: 3, message: "';' : syntax error", severity: 'error' }], ok)[0].line).toBe(3);
    expect(placeSyntaxErrors([{ line: 4, message: "'x' : undeclared identifier", severity: 'error' }], src)[0].line).toBe(4);
  });
});
