import { PHONG_MODEL_SCHEMA, type Schema } from '../../../index';
import { RENDERER_OPTION } from '../../core/rendererSwitch';

/** Most moving lights the "many lights" controls add. */
export const MAX_MOVING = 1024;
/** Up to this many moving lights three's MeshPhongMaterial is drawn beside ours (above, SwiftShader takes seconds a frame). */
export const THREE_MOVING_LIMIT = 256;

/** Most lights of each kind the buttons add. */
export const MAX_ADDED = 4;

const added = (kind: string, doc: string) =>
  ({ type: 'number', integer: true, default: 0, min: 0, max: MAX_ADDED, group: 'Lights', label: `added ${kind} lights`, doc: `${doc} Each new light setup costs three new programs; ours compiles none.` }) as const;

/** The Scene page's settings: what each half shows, and the lights added by its buttons. */
export const SCENE_PAGE_SCHEMA = {
  view: {
    type: 'enum',
    values: ['split', 'three.js', 'PhongModelMaterial'],
    default: 'split',
    group: 'View',
    label: 'show',
    doc: "Every mesh with three's material (left of the divider) and with ours (right), or the whole view with one of them.",
  },
  three: {
    type: 'enum',
    values: ['MeshPhongMaterial', 'as loaded'],
    default: 'MeshPhongMaterial',
    group: 'View',
    label: "three's side",
    doc: "three's side: MeshPhongMaterial made from the model's material (what ours is converted from), or the glTF loader's own MeshStandardMaterial.",
  },
  shadows: { type: 'boolean', default: true, group: 'World', label: 'shadows', doc: 'The directional and spot lights cast shadows (castShadow; renderer.shadowMap stays enabled).' },
  fog: { type: 'boolean', default: true, group: 'World', label: 'fog', doc: 'scene.fog: linear fog towards the background colour.' },
  turntable: { type: 'boolean', default: false, group: 'World', label: 'turn the models', doc: 'Turn the models slowly.' },
  'add.point': added('point', 'Point lights added by “Add point light”.'),
  'add.spot': added('spot', 'Spot lights with shadows added by “Add spot light”.'),
  'add.dir': added('dir', 'Directional lights with shadows added by “Add directional light”.'),
  'lights.count': {
    type: 'number',
    integer: true,
    default: 0,
    min: 0,
    max: MAX_MOVING,
    group: 'Many lights',
    label: 'moving lights',
    doc: `Coloured point lights of short range (distance 1.1) moving over the models. three's MeshPhongMaterial is drawn beside ours up to ${THREE_MOVING_LIMIT} of them; ours culls them by clusters.`,
  },
  'lights.move': { type: 'boolean', default: true, group: 'Many lights', label: 'move them', doc: 'The moving lights follow their paths; off, they stand where their paths start.' },
  // PhongModelMaterial's own option, set on every material of ours (the page declares no second one).
  debugView: { ...PHONG_MODEL_SCHEMA.debugView, group: 'Many lights', label: 'light-count view' },
  ...RENDERER_OPTION,
} as const satisfies Schema;

export type AddedKind = 'point' | 'spot' | 'dir';
