import * as THREE from 'three';
import type { Viewport } from '../../core/viewport';
import { createOrbitCamera } from '../../core/orbitCamera';
import { BACKGROUND, CAMERA, SCENE_LIGHTS, SHAPE_GEOMETRY } from './stageSpec';
import type { Shape } from './state';

export type EditorStage = ReturnType<typeof createEditorStage>;

const geometry = (shape: Shape): THREE.BufferGeometry => {
  const { type, args } = SHAPE_GEOMETRY[shape];
  return new (THREE[type] as new (...a: number[]) => THREE.BufferGeometry)(...args);
};

/** The editor's view: one mesh under the scene's lights, an orbit camera, drawn every frame. */
export function createEditorStage(view: Viewport, shape: Shape) {
  const { camera, orbit } = createOrbitCamera(view, CAMERA);
  camera.position.set(...CAMERA.position);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(BACKGROUND);
  for (const l of SCENE_LIGHTS) {
    const light = new (THREE[l.type] as new (...a: number[]) => THREE.Light)(...l.args);
    if (l.position) light.position.set(...l.position);
    scene.add(light);
  }
  const mesh = new THREE.Mesh<THREE.BufferGeometry, THREE.Material>(geometry(shape), new THREE.MeshBasicMaterial());
  scene.add(mesh);
  return {
    scene,
    camera,
    mesh,
    setShape(s: Shape) {
      mesh.geometry.dispose();
      mesh.geometry = geometry(s);
    },
    /** Draws one frame now: three compiles a changed program inside this call. */
    render() {
      orbit.update();
      view.renderer.render(scene, camera);
    },
    dispose() {
      orbit.dispose();
      mesh.geometry.dispose();
    },
  };
}
