import type { UniformControl } from '../../core/uniformControls';
import { BACKGROUND, CAMERA, SCENE_LIGHTS, SHAPE_GEOMETRY } from './stageSpec';
import type { Shape } from './state';
import type { ControlValue } from './uniformValues';

export interface ExportSpec {
  vertexShader: string;
  fragmentShader: string;
  lights: boolean;
  uniforms: readonly { control: UniformControl; value: ControlValue }[];
  shape: Shape;
  /** The camera's pose when exported. */
  camera: { position: readonly number[]; quaternion: readonly number[] };
}

const literal = (s: string) => '`' + s.replace(/\\/g, '\\\\').replace(/`/g, '\\`').replace(/\$\{/g, '\\${') + '`';
const list = (xs: readonly number[]) => xs.map((x) => String(x)).join(', ');
const hex = (n: number) => `0x${n.toString(16).padStart(6, '0')}`;

function uniformLine({ control: c, value }: ExportSpec['uniforms'][number]): string {
  if (c.kind === 'color') return `    ${c.name}: { value: new THREE.Color(${list(value as number[])}) },`;
  if (c.kind === 'texture') return `    ${c.name}: { value: textures.${c.name} ?? null }, // the lab showed its '${value}' texture here: pass your own`;
  return `    ${c.name}: { value: ${String(value)} },`;
}

function lightLines(): string[] {
  return SCENE_LIGHTS.map((l, i) => {
    const args = [hex(l.args[0]), ...l.args.slice(1)].join(', ');
    const at = l.position ? ` light${i}.position.set(${list(l.position)});` : '';
    return `  const light${i} = new THREE.${l.type}(${args});${at} scene.add(light${i});`;
  });
}

/**
 * A standalone ES module (text) that builds the editor's THREE.ShaderMaterial with its GLSL and
 * uniform values, and the editor's view of it (mesh, camera, lights) to try it with. It imports
 * only three. Colours are written as THREE.Color(r, g, b): the values as they are, like the page.
 */
export function exportModuleSource(spec: ExportSpec): string {
  const g = SHAPE_GEOMETRY[spec.shape];
  const uniforms = spec.lights ? '{ ...THREE.UniformsUtils.clone(THREE.UniformsLib.lights), ...createUniforms(textures) }' : 'createUniforms(textures)';
  return [
    "// A THREE.ShaderMaterial written in shading-lab's Shader editor: its GLSL and uniform values.",
    "import * as THREE from 'three';",
    '',
    `export const vertexShader = ${literal(spec.vertexShader)};`,
    '',
    `export const fragmentShader = ${literal(spec.fragmentShader)};`,
    '',
    '/** The uniforms with the values they had in the editor; textures by uniform name. */',
    'export function createUniforms(textures = {}) {',
    '  return {',
    ...spec.uniforms.map(uniformLine),
    '  };',
    '}',
    '',
    'export function createMaterial(textures = {}) {',
    `  return new THREE.ShaderMaterial({ vertexShader, fragmentShader, uniforms: ${uniforms}, lights: ${spec.lights} });`,
    '}',
    '',
    "/** The editor's view: the same mesh, lights and camera. `aspect` is your canvas's width / height. */",
    'export function createExample(aspect = 1, textures = {}) {',
    '  const scene = new THREE.Scene();',
    `  scene.background = new THREE.Color(${hex(BACKGROUND)});`,
    ...lightLines(),
    `  const mesh = new THREE.Mesh(new THREE.${g.type}(${list(g.args)}), createMaterial(textures));`,
    '  scene.add(mesh);',
    `  const camera = new THREE.PerspectiveCamera(${CAMERA.fov}, aspect, ${CAMERA.near}, ${CAMERA.far});`,
    `  camera.position.set(${list(spec.camera.position)});`,
    `  camera.quaternion.set(${list(spec.camera.quaternion)});`,
    '  return { scene, camera, mesh };',
    '}',
    '',
  ].join('\n');
}
