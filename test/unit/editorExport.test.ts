import { describe, expect, it } from 'vitest';
import { exportModuleSource } from '../../src/lab/pages/editor/exportModule';

const spec = {
  vertexShader: 'void main() { gl_Position = vec4(position, 1.0); }',
  fragmentShader: 'uniform float k; // `quoted` ${not a template} \\ back\nvoid main() { gl_FragColor = vec4(k); }',
  lights: false,
  uniforms: [
    { control: { kind: 'slider' as const, name: 'k', min: 0, max: 2, value: 1 }, value: 1.25 },
    { control: { kind: 'color' as const, name: 'c', value: [1, 1, 1] as [number, number, number] }, value: [0.5, 0.25, 1] as [number, number, number] },
    { control: { kind: 'texture' as const, name: 'map', value: 'uvGrid' as const }, value: 'uvGrid' as const },
  ],
  shape: 'plane' as const,
  camera: { position: [0, 0, 4], quaternion: [0, 0, 0, 1] },
};

describe('the Shader editor’s exported module', () => {
  it('holds the GLSL exactly (backticks, ${ and backslashes escaped), the uniform values and three as its only import', async () => {
    const text = exportModuleSource(spec);
    expect(text.match(/^import .*$/gm)).toEqual(["import * as THREE from 'three';"]);
    // Evaluate it with a stand-in for three that records what is built (the module's own code, unchanged below the import).
    const body = text.replace("import * as THREE from 'three';", '').replace(/^export (const|function) /gm, '$1 ');
    const THREE = {
      Color: class { constructor(...rgb: number[]) { Object.assign(this, { rgb }); } },
      ShaderMaterial: class { constructor(p: object) { Object.assign(this, p); } },
    };
    const mod = new Function('THREE', `${body}; return { vertexShader, fragmentShader, createMaterial };`)(THREE);
    expect(mod.vertexShader).toBe(spec.vertexShader);
    expect(mod.fragmentShader).toBe(spec.fragmentShader);
    const tex = { tag: 'my texture' };
    const m = mod.createMaterial({ map: tex });
    expect(m.lights).toBe(false);
    expect(m.uniforms.k.value).toBe(1.25);
    expect(m.uniforms.c.value.rgb).toEqual([0.5, 0.25, 1]);
    expect(m.uniforms.map.value).toBe(tex);
    expect(mod.createMaterial().uniforms.map.value).toBeNull();
  });

  it('with lights, merges three’s light uniforms (UniformsLib.lights) under its own', () => {
    expect(exportModuleSource({ ...spec, lights: true })).toContain('uniforms: { ...THREE.UniformsUtils.clone(THREE.UniformsLib.lights), ...createUniforms(textures) }, lights: true');
  });
});
