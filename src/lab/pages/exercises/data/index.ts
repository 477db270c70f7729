import type { Exercise } from '../types';
import { diffuseAmbient, diffuseClamp, twoSidedAbs } from './diffuse';
import { blinnPhong, fullModel, phongSpecular } from './specular';
import { gouraud, vertexColour } from './sources';
import { pointLightView, worldSpace } from './spaces';
import { textureBias, textureLookup } from './textures';
import { stripesFwidth, stripesSmoothstep, stripesStep } from './stripes';

/** The exercises, in the lecture's order. */
export const EXERCISES: readonly Exercise[] = [
  diffuseClamp,
  twoSidedAbs,
  diffuseAmbient,
  phongSpecular,
  blinnPhong,
  fullModel,
  vertexColour,
  gouraud,
  pointLightView,
  worldSpace,
  textureLookup,
  textureBias,
  stripesStep,
  stripesSmoothstep,
  stripesFwidth,
];
