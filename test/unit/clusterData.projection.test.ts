// ClusterData finds near and far from the camera's projection: WebGLRenderer's maps depth to
// −1…1, WebGPURenderer's (camera.coordinateSystem WebGPUCoordinateSystem) to 0…1. Either way the
// depth slicing it hands the shader is the one of the camera's own planes.
import { describe, expect, it } from 'vitest';
import { OrthographicCamera, PerspectiveCamera, WebGLCoordinateSystem, WebGPUCoordinateSystem, type Camera } from 'three';
import { CLUSTER_GRID, ClusterData, createClusterUniforms } from '../../src/materials/lighting/clusterData';
import { sliceScaleBias } from '../../src/reference/lighting/clusterIndex';
import type { SourcedLight } from '../../src/materials/lighting/packLights';

const light: SourcedLight = { kind: 'PointLight', position: [0, 0, -5, 2], colorCutoff: [1, 1, 1, 0.5], spot: [0, 0, 0, 1], range: 2, view: [0, 0, -5] };
const limits = { capabilities: { maxTextureSize: 4096 } };

function slicing(camera: Camera) {
  const u = createClusterUniforms();
  const data = new ClusterData();
  data.invalidate([light], 0, camera);
  data.ensure(u, limits);
  return [u.slClusterParams.value.x, u.slClusterParams.value.y];
}

describe.each([
  ['WebGL', WebGLCoordinateSystem],
  ['WebGPU', WebGPUCoordinateSystem],
] as const)('ClusterData with %s projections', (_, system) => {
  it('slices a perspective camera from its near to its far plane', () => {
    const camera = new PerspectiveCamera(50, 1.5, 0.25, 40);
    camera.coordinateSystem = system;
    camera.updateProjectionMatrix();
    const [scale, bias] = slicing(camera);
    const want = sliceScaleBias(0.25, 40, CLUSTER_GRID.slices, false);
    expect(scale).toBeCloseTo(want[0], 6);
    expect(bias).toBeCloseTo(want[1], 6);
  });

  it('slices an orthographic camera from its near to its far plane', () => {
    const camera = new OrthographicCamera(-4, 4, 3, -3, 0.5, 20);
    camera.coordinateSystem = system;
    camera.updateProjectionMatrix();
    const [scale, bias] = slicing(camera);
    const want = sliceScaleBias(0.5, 20, CLUSTER_GRID.slices, true);
    expect(scale).toBeCloseTo(want[0], 6);
    expect(bias).toBeCloseTo(want[1], 6);
  });
});
