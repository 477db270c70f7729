// Every file of the GLSL library (src/glsl), as a string (Vite inlines them at build time),
// by its file name, one record per folder. One import per file and no order: each file states
// its own dependencies (#include <sl_…>). test/unit/glslLibrary.test.ts checks that every file
// is listed here.
// Plain imports, not import.meta.glob: the published declarations must not need Vite's types.
import asinPositive from '../glsl/aa/asinPositive.glsl?raw';
import colorError from '../glsl/aa/colorError.glsl?raw';
import discBox from '../glsl/aa/discBox.glsl?raw';
import discQuadrant from '../glsl/aa/discQuadrant.glsl?raw';
import discSegment from '../glsl/aa/discSegment.glsl?raw';
import fwidthEdge from '../glsl/aa/fwidthEdge.glsl?raw';
import planeUv from '../glsl/aa/planeUv.glsl?raw';
import pulse from '../glsl/aa/pulse.glsl?raw';
import pulseBox from '../glsl/aa/pulseBox.glsl?raw';
import pulseBoxHalfWidth from '../glsl/aa/pulseBoxHalfWidth.glsl?raw';
import pulseCentre from '../glsl/aa/pulseCentre.glsl?raw';
import pulseIntegral1 from '../glsl/aa/pulseIntegral1.glsl?raw';
import pulseIntegral2 from '../glsl/aa/pulseIntegral2.glsl?raw';
import pulseSmooth from '../glsl/aa/pulseSmooth.glsl?raw';
import supersampleOffset from '../glsl/aa/supersampleOffset.glsl?raw';
import trapezoidCdf from '../glsl/aa/trapezoidCdf.glsl?raw';
import blinnSpecular from '../glsl/lighting/blinnSpecular.glsl?raw';
import clusterIndex from '../glsl/lighting/clusterIndex.glsl?raw';
import cutoffWindow from '../glsl/lighting/cutoffWindow.glsl?raw';
import diffuseBrdf from '../glsl/lighting/diffuseBrdf.glsl?raw';
import distanceAttenuation from '../glsl/lighting/distanceAttenuation.glsl?raw';
import eyeVectorView from '../glsl/lighting/eyeVectorView.glsl?raw';
import eyeVectorWorld from '../glsl/lighting/eyeVectorWorld.glsl?raw';
import hemisphereAmbient from '../glsl/lighting/hemisphereAmbient.glsl?raw';
import lambert from '../glsl/lighting/lambert.glsl?raw';
import lightSums from '../glsl/lighting/lightSums.glsl?raw';
import phongLight from '../glsl/lighting/phongLight.glsl?raw';
import phongLightSlot from '../glsl/lighting/phongLightSlot.glsl?raw';
import phongPackedLight from '../glsl/lighting/phongPackedLight.glsl?raw';
import phongShapedLight from '../glsl/lighting/phongShapedLight.glsl?raw';
import sRGBTransferOETF from '../glsl/lighting/sRGBTransferOETF.glsl?raw';
import phongSceneLights from '../glsl/lighting/phongSceneLights.glsl?raw';
import phongSpecular from '../glsl/lighting/phongSpecular.glsl?raw';
import probeIrradiance from '../glsl/lighting/probeIrradiance.glsl?raw';
import specularBrdf from '../glsl/lighting/specularBrdf.glsl?raw';
import specularTerm from '../glsl/lighting/specularTerm.glsl?raw';
import spotAttenuation from '../glsl/lighting/spotAttenuation.glsl?raw';
import checker from '../glsl/pattern/checker.glsl?raw';
import checkerBlur from '../glsl/pattern/checkerBlur.glsl?raw';
import checkerBox from '../glsl/pattern/checkerBox.glsl?raw';
import checkerCombine from '../glsl/pattern/checkerCombine.glsl?raw';
import checkerFwidth from '../glsl/pattern/checkerFwidth.glsl?raw';
import discSmooth from '../glsl/pattern/discSmooth.glsl?raw';
import dots from '../glsl/pattern/dots.glsl?raw';
import dotsBlur from '../glsl/pattern/dotsBlur.glsl?raw';
import dotsBox from '../glsl/pattern/dotsBox.glsl?raw';
import dotsFwidth from '../glsl/pattern/dotsFwidth.glsl?raw';
import grid from '../glsl/pattern/grid.glsl?raw';
import gridBlur from '../glsl/pattern/gridBlur.glsl?raw';
import gridBox from '../glsl/pattern/gridBox.glsl?raw';
import gridCombine from '../glsl/pattern/gridCombine.glsl?raw';
import gridFwidth from '../glsl/pattern/gridFwidth.glsl?raw';
import radialDirection from '../glsl/pattern/radialDirection.glsl?raw';
import rings from '../glsl/pattern/rings.glsl?raw';
import ringsBlur from '../glsl/pattern/ringsBlur.glsl?raw';
import ringsBox from '../glsl/pattern/ringsBox.glsl?raw';
import ringsCoord from '../glsl/pattern/ringsCoord.glsl?raw';
import ringsFwidth from '../glsl/pattern/ringsFwidth.glsl?raw';
import stripes from '../glsl/pattern/stripes.glsl?raw';
import stripesBlur from '../glsl/pattern/stripesBlur.glsl?raw';
import stripesBox from '../glsl/pattern/stripesBox.glsl?raw';
import stripesFwidth from '../glsl/pattern/stripesFwidth.glsl?raw';
import displaceByHeight from '../glsl/texture/displaceByHeight.glsl?raw';
import levelColor from '../glsl/texture/levelColor.glsl?raw';
import mipLevelFromGradients from '../glsl/texture/mipLevelFromGradients.glsl?raw';
import sampleBias from '../glsl/texture/sampleBias.glsl?raw';
import sampleGrad from '../glsl/texture/sampleGrad.glsl?raw';
import sampleLevel from '../glsl/texture/sampleLevel.glsl?raw';

/** The anti-aliasing primitives (src/glsl/aa). */
export const AA_SOURCES: Readonly<Record<string, string>> = {
  asinPositive, colorError, discBox, discQuadrant, discSegment, fwidthEdge, planeUv, pulse, pulseBox,
  pulseBoxHalfWidth, pulseCentre, pulseIntegral1, pulseIntegral2, pulseSmooth, supersampleOffset,
  trapezoidCdf,
};

/** The lighting functions (src/glsl/lighting). */
export const LIGHTING_SOURCES: Readonly<Record<string, string>> = {
  blinnSpecular, clusterIndex, cutoffWindow, diffuseBrdf, distanceAttenuation, eyeVectorView, eyeVectorWorld,
  hemisphereAmbient, lambert, lightSums, phongLight, phongLightSlot, phongPackedLight, phongSceneLights,
  phongShapedLight, phongSpecular,
  probeIrradiance, specularBrdf, specularTerm, spotAttenuation, sRGBTransferOETF,
};

/** The patterns in every mode (src/glsl/pattern). */
export const PATTERN_SOURCES: Readonly<Record<string, string>> = {
  checker, checkerBlur, checkerBox, checkerCombine, checkerFwidth, discSmooth, dots, dotsBlur, dotsBox,
  dotsFwidth, grid, gridBlur, gridBox, gridCombine, gridFwidth, radialDirection, rings, ringsBlur, ringsBox,
  ringsCoord, ringsFwidth, stripes, stripesBlur, stripesBox, stripesFwidth,
};

/** Sampling and level-of-detail functions (src/glsl/texture). */
export const TEXTURE_SOURCES: Readonly<Record<string, string>> = {
  displaceByHeight, levelColor, mipLevelFromGradients, sampleBias, sampleGrad, sampleLevel,
};

/** Every file, by its file name (the chunk is sl_<name>). */
export const GLSL_SOURCES: Readonly<Record<string, string>> = { ...AA_SOURCES, ...LIGHTING_SOURCES, ...PATTERN_SOURCES, ...TEXTURE_SOURCES };
