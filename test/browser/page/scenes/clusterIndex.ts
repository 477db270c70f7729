// slClusterIndex on the GPU at given view-space points: one point per pixel, read from a float
// texture by the pixel's position, its (tileX, tileY, slice) written as bytes.
import { DataTexture, FloatType, Matrix4, Mesh, NearestFilter, OrthographicCamera, PlaneGeometry, RGBAFormat, Scene, ShaderMaterial, Vector2, Vector4 } from 'three';
import { registerShadingLabChunks } from '../../../../src/materials/glslChunks';
import { renderer, renderPixels } from '../../../../tools/page/gl';

export function renderClusterIndex(args: { size: number; points: number[]; projection: number[]; grid: number[]; sliceScaleBias: number[] }) {
  registerShadingLabChunks();
  const { size } = args;
  const data = new Float32Array(size * size * 4);
  for (let i = 0; i < size * size; i++) data.set([args.points[3 * i], args.points[3 * i + 1], args.points[3 * i + 2], 1], 4 * i);
  const texture = new DataTexture(data, size, size, RGBAFormat, FloatType);
  texture.minFilter = texture.magFilter = NearestFilter;
  texture.needsUpdate = true;
  const material = new ShaderMaterial({
    uniforms: {
      points: { value: texture },
      clusterProjection: { value: new Matrix4().fromArray(args.projection) },
      clusterGrid: { value: new Vector4(...args.grid) },
      clusterSliceScaleBias: { value: new Vector2(...args.sliceScaleBias) },
    },
    vertexShader: 'void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }',
    fragmentShader: /* glsl */ `
      #include <sl_clusterIndex>
      uniform highp sampler2D points;
      uniform mat4 clusterProjection;
      uniform vec4 clusterGrid;
      uniform vec2 clusterSliceScaleBias;
      void main() {
        vec3 p = texelFetch(points, ivec2(gl_FragCoord.xy), 0).xyz;
        ivec3 cluster = slClusterIndex(p, clusterProjection, clusterGrid, clusterSliceScaleBias);
        gl_FragColor = vec4(vec3(cluster) / 255.0, 1.0);
      }`,
  });
  const scene = new Scene();
  const quad = new Mesh(new PlaneGeometry(2, 2), material);
  scene.add(quad);
  const pixels = renderPixels(renderer(size, size), scene, new OrthographicCamera(-1, 1, 1, -1, 0, 1));
  quad.geometry.dispose();
  material.dispose();
  texture.dispose();
  return pixels;
}
