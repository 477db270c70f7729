// The uniform block SlLights, two ways: the members the GLSL declares (name, type, array length,
// in order) and the UniformsGroup the runtime gives three, whose std140 offsets three computes
// from the values' own types in the group's order. A member out of order or of another type
// reads another member's bytes; nothing else would say so but wrong pixels.
import { Color, Matrix3, Matrix4, Vector3, Vector4, type Uniform } from 'three';
import { describe, expect, it } from 'vitest';
import { createLightUniforms, MATERIAL_LIGHT_UNIFORMS } from '../../src/materials/lighting/lightPack';
import { lightingGlsl } from '../../src/materials/lighting/litShaders';

/** The members of `uniform SlLights { … };` in a shader: [type, name, array length or 0]. */
function blockMembers(src: string): [string, string, number][] {
  const body = /layout\(std140\) uniform SlLights \{([^}]*)\};/.exec(src)?.[1];
  if (!body) throw new Error('no block SlLights in the shader');
  return body
    .replace(/\/\/.*$/gm, '')
    .split(';')
    .map((d) => d.trim())
    .filter(Boolean)
    .map((d) => {
      const m = /^(\w+)\s+(\w+)(?:\s*\[\s*(\d+)\s*\])?$/.exec(d);
      if (!m) throw new Error(`cannot read the block member "${d}"`);
      return [m[1], m[2], m[3] ? Number(m[3]) : 0];
    });
}

/** The GLSL type three's std140 layout gives a uniform value (WebGLUniformsGroups' getUniformSize). */
function glslTypeOf(value: unknown): string {
  if (value instanceof Color || value instanceof Vector3) return 'vec3';
  if (value instanceof Vector4) return 'vec4';
  if (value instanceof Matrix3) return 'mat3';
  if (value instanceof Matrix4) return 'mat4';
  if (typeof value === 'number') return 'float';
  throw new Error(`a value three cannot lay out: ${String(value)}`);
}

describe('the uniform block SlLights', () => {
  const u = createLightUniforms();
  const named = Object.entries(u) as [string, unknown][];
  // the group holds Uniform objects without names: find each one's name in the record
  const runtime = (u.block.uniforms as Uniform[]).map((uniform): [string, string, number] => {
    const name = named.find(([, v]) => v === uniform)?.[0];
    if (!name) throw new Error('a uniform of the block that LightUniforms does not name');
    const value = uniform.value as unknown;
    return Array.isArray(value) ? [glslTypeOf(value[0]), name, value.length] : [glslTypeOf(value), name, 0];
  });

  it.each(['vertex', 'fragment'] as const)('the %s stage declares the group’s members, in its order, with its types and lengths', (stage) => {
    expect(blockMembers(lightingGlsl(stage))).toEqual(runtime);
  });

  it('holds every light uniform but the samplers and the count, which each material holds', () => {
    const inBlock = new Set(runtime.map(([, name]) => name));
    const plain = named.filter(([k]) => k !== 'block').map(([k]) => k);
    expect(plain.filter((k) => !inBlock.has(k)).sort()).toEqual([...MATERIAL_LIGHT_UNIFORMS].sort());
  });
});
