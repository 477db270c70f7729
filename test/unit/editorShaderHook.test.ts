import { describe, expect, it } from 'vitest';
import { PhongModelMaterial } from '../../src/materials/PhongModelMaterial';
import { attachShaderOverride } from '../../src/lab/pages/editor/shaderHook';
import { guardedText } from '../../src/lab/pages/editor/guardCheck';
import { expandShadingLabChunks } from '../../src/materials/glslChunks';

// three calls onBeforeCompile with the program's parameters (fragmentShader as the material
// holds it) and keys its program cache by customProgramCacheKey; here we call them as three does.
const compileWith = (m: PhongModelMaterial) => {
  const shader = { vertexShader: m.vertexShader, fragmentShader: m.fragmentShader, uniforms: m.uniforms };
  m.onBeforeCompile(shader as never, null as never);
  return shader;
};

describe('the Shader editor edits a library material through three’s hooks', () => {
  it('the edit reaches the program, the material’s own shader is untouched, and each edit is its own program', () => {
    const m = new PhongModelMaterial();
    const own = m.fragmentShader;
    const hook = attachShaderOverride(m);
    const keyBefore = m.customProgramCacheKey();
    const edited = hook.base('fragment').replace('void main() {', '// edited\nvoid main() {');
    expect(edited).not.toBe(hook.base('fragment'));
    const version = m.version;
    hook.set('fragment', edited);
    expect(m.version).toBeGreaterThan(version); // needsUpdate: three asks for the program again
    expect(m.fragmentShader).toBe(own);
    const shader = compileWith(m);
    expect(shader.fragmentShader).toContain('// edited');
    expect(shader.fragmentShader).toBe(guardedText(edited, 'fragment')); // guarded, numbered from the user's line 1
    expect(shader.fragmentShader).toContain('\n#line 1\n');
    // the unedited stage is the material's own, guarded too (the check needs both stages' flags)
    expect(shader.vertexShader).toBe(guardedText(expandShadingLabChunks(m.vertexShader), 'vertex'));
    const keyEdited = m.customProgramCacheKey();
    expect(keyEdited).not.toBe(keyBefore);
    hook.set('fragment', edited.replace('// edited', '// edited again'));
    expect(m.customProgramCacheKey()).not.toBe(keyEdited);
  });

  it('going back to the base, or the material regenerating its shader, compiles the material’s own', () => {
    const m = new PhongModelMaterial();
    const hook = attachShaderOverride(m);
    const key = m.customProgramCacheKey();
    hook.set('fragment', hook.base('fragment') + '\n// x');
    hook.set('fragment', hook.base('fragment'));
    expect(m.customProgramCacheKey()).toBe(key);
    const own = () => guardedText(expandShadingLabChunks(m.fragmentShader), 'fragment');
    expect(compileWith(m).fragmentShader).toBe(own());
    hook.set('fragment', hook.base('fragment') + '\n// x');
    m.fragmentShader += '\n// the material changed its own source';
    expect(compileWith(m).fragmentShader).toBe(own());
  });

  it('detach gives the material its own hooks back', () => {
    const m = new PhongModelMaterial();
    const { onBeforeCompile, customProgramCacheKey } = m;
    const hook = attachShaderOverride(m);
    hook.detach();
    expect(m.onBeforeCompile).toBe(onBeforeCompile);
    expect(m.customProgramCacheKey).toBe(customProgramCacheKey);
  });
});
