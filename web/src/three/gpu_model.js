// A temporal segment's PCA models (one per vertex cluster) as WebGL textures, and the GLSL that evaluates a vertex's
// position from them: t = m + sum over i of B[f][i] c[v][i], with its own cluster's model, summed in order of i as the
// CPU decoder sums it.
//
// Coefficients: every vertex has `stride` RGBA32F texels (vertex v's texel j is v * stride + j), laid out row by row
// in a texture `width` texels wide: texel 0 holds where its cluster's basis starts in the basis texture and its
// cluster's N_k; texel 1 + g basis indices 4g..4g+3 (G_k = ceil(N_k / 4) groups; stride = 1 + the largest G_k).
// Only a vertex's own cluster's coefficients are stored: no zero columns for the other clusters'.
// Basis: one row per frame of the segment; cluster k's block starts at texel b_k: texel b_k + 3g + a holds its basis
// indices 4g..4g+3 of axis a (x, y, z), texel b_k + 3 G_k its means. Uploaded once per segment; changing frame
// changes one uniform, nothing is decoded or uploaded.
import { DataTexture, FloatType, NearestFilter, RGBAFormat } from 'three';

const MAX_WIDTH = 4096;
const ALL_BASES = 1 << 30;

export const COBRA_POSITION_GLSL = /* glsl */ `
uniform highp sampler2D cobraCoefficients;
uniform highp sampler2D cobraBasis;
uniform int cobraFrame;            // within the segment
uniform int cobraStride;           // texels per vertex in cobraCoefficients
uniform int cobraMaxBases;         // each cluster's first K basis vectors (a preview), or all of them
uniform int cobraCoefficientWidth; // texels per row of cobraCoefficients

vec4 cobraCoefficientTexel(int t) {
  return texelFetch(cobraCoefficients, ivec2(t % cobraCoefficientWidth, t / cobraCoefficientWidth), 0);
}

vec3 cobraPosition(int vertex) {
  int first = vertex * cobraStride;
  vec4 cluster = cobraCoefficientTexel(first);
  int base = int(cluster.x), bases = int(cluster.y), groups = (bases + 3) / 4;
  int used = min(bases, cobraMaxBases);
  vec3 p = texelFetch(cobraBasis, ivec2(base + 3 * groups, cobraFrame), 0).xyz;
  for (int g = 0; g < (used + 3) / 4; ++g) {
    vec4 c = cobraCoefficientTexel(first + 1 + g);
    c *= vec4(lessThan(ivec4(4 * g) + ivec4(0, 1, 2, 3), ivec4(used)));
    vec4 bx = texelFetch(cobraBasis, ivec2(base + 3 * g, cobraFrame), 0);
    vec4 by = texelFetch(cobraBasis, ivec2(base + 3 * g + 1, cobraFrame), 0);
    vec4 bz = texelFetch(cobraBasis, ivec2(base + 3 * g + 2, cobraFrame), 0);
    for (int j = 0; j < 4; ++j) p += vec3(bx[j], by[j], bz[j]) * c[j];
  }
  return p;
}
`;

function floatTexture(data, width, height) {
  const texture = new DataTexture(data, width, height, RGBAFormat, FloatType);
  texture.magFilter = NearestFilter;
  texture.minFilter = NearestFilter;
  texture.generateMipmaps = false;
  texture.needsUpdate = true;
  return texture;
}

/** The textures of temporal segment `index` of a CobraDecoder (from its clusters()). Dispose them with dispose(). */
export class GpuSegment {
  constructor(decoder, index) {
    const clusters = decoder.clusters(index), range = decoder.segmentRange(index);
    const frames = range.frameCount, vertexCount = decoder.vertexCount;
    const groupsOf = (cluster) => Math.ceil(cluster.bases / 4);
    this.firstFrame = range.firstFrame;
    this.frameCount = frames;
    this.clusterCount = clusters.length;
    this.stride = 1 + Math.max(0, ...clusters.map(groupsOf));

    const texels = vertexCount * this.stride;
    this.coefficientWidth = Math.min(MAX_WIDTH, Math.max(1, texels));
    const rows = Math.ceil(texels / this.coefficientWidth);
    const coefficients = new Float32Array(this.coefficientWidth * rows * 4);
    const basisWidth = clusters.reduce((width, c) => width + 3 * groupsOf(c) + 1, 0);
    const basis = new Float32Array(basisWidth * frames * 4), column = 3 * frames;
    let base = 0;
    for (const c of clusters) {
      const groups = groupsOf(c);
      for (let j = 0; j < c.vertices; ++j) {
        const first = (c.vertex ? c.vertex[j] : j) * this.stride * 4;
        coefficients[first] = base;
        coefficients[first + 1] = c.bases;
        for (let i = 0; i < c.bases; ++i) coefficients[first + 4 * (1 + (i >> 2)) + (i & 3)] = c.coefficients[i * c.vertices + j];
      }
      for (let f = 0; f < frames; ++f) {
        const row = (f * basisWidth + base) * 4;
        for (let i = 0; i < c.bases; ++i)
          for (let k = 0; k < 3; ++k) basis[row + (3 * (i >> 2) + k) * 4 + (i & 3)] = c.basis[i * column + k * frames + f];
        for (let k = 0; k < 3; ++k) basis[row + 3 * groups * 4 + k] = c.means[k * frames + f];
      }
      base += 3 * groups + 1;
    }
    this.coefficients = floatTexture(coefficients, this.coefficientWidth, rows);
    this.basis = floatTexture(basis, basisWidth, frames);
  }

  /** Points the uniforms at this segment, frame `frame` of the whole stream, with at most maxBases vectors of each
   * cluster (0: all). */
  bind(uniforms, frame, maxBases) {
    uniforms.cobraCoefficients.value = this.coefficients;
    uniforms.cobraBasis.value = this.basis;
    uniforms.cobraFrame.value = frame - this.firstFrame;
    uniforms.cobraStride.value = this.stride;
    uniforms.cobraMaxBases.value = maxBases > 0 ? maxBases : ALL_BASES;
    uniforms.cobraCoefficientWidth.value = this.coefficientWidth;
  }

  dispose() {
    this.coefficients.dispose();
    this.basis.dispose();
  }
}

/** Fresh uniforms for COBRA_POSITION_GLSL. */
export function cobraUniforms() {
  return {
    cobraCoefficients: { value: null },
    cobraBasis: { value: null },
    cobraFrame: { value: 0 },
    cobraStride: { value: 1 },
    cobraMaxBases: { value: ALL_BASES },
    cobraCoefficientWidth: { value: 1 },
  };
}
