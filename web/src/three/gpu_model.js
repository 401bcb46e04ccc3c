// A temporal segment's PCA model as WebGL textures, and the GLSL that evaluates a vertex's position from them:
// t = m + sum over i of B[f][i] c[v][i], summed in order of i as the CPU decoder sums it.
//
// Coefficients: one RGBA32F texel holds four basis indices of one vertex; vertex v's group g is texel v * G + g
// (G = ceil(N_B / 4)), laid out row by row in a texture `width` texels wide. Uploaded once per segment.
// Basis: one row per frame of the segment; texel 3g + k holds basis indices 4g..4g+3 of axis k (x, y, z), texel 3G
// the means. Changing frame changes one uniform; nothing is decoded or uploaded.
import { DataTexture, FloatType, NearestFilter, RGBAFormat } from 'three';

const MAX_WIDTH = 4096;

export const COBRA_POSITION_GLSL = /* glsl */ `
uniform highp sampler2D cobraCoefficients;
uniform highp sampler2D cobraBasis;
uniform int cobraFrame;            // within the segment
uniform int cobraGroups;           // G = ceil(N_B / 4) of the segment
uniform int cobraBases;            // columns used (a preview: its leading columns, CobraSegment.previewColumns)
uniform int cobraCoefficientWidth; // texels per row of cobraCoefficients

vec3 cobraPosition(int vertex) {
  vec3 p = texelFetch(cobraBasis, ivec2(3 * cobraGroups, cobraFrame), 0).xyz;
  int used = (cobraBases + 3) / 4;
  for (int g = 0; g < used; ++g) {
    int t = vertex * cobraGroups + g;
    vec4 c = texelFetch(cobraCoefficients, ivec2(t % cobraCoefficientWidth, t / cobraCoefficientWidth), 0);
    c *= vec4(lessThan(ivec4(4 * g) + ivec4(0, 1, 2, 3), ivec4(cobraBases)));
    vec4 bx = texelFetch(cobraBasis, ivec2(3 * g, cobraFrame), 0);
    vec4 by = texelFetch(cobraBasis, ivec2(3 * g + 1, cobraFrame), 0);
    vec4 bz = texelFetch(cobraBasis, ivec2(3 * g + 2, cobraFrame), 0);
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

/** The textures of one segment (from CobraDecoder.segment()). Dispose them with dispose(). */
export class GpuSegment {
  constructor(segment, vertexCount) {
    const { frameCount: frames, bases } = segment;
    const groups = Math.max(1, Math.ceil(bases / 4));
    this.firstFrame = segment.firstFrame;
    this.frameCount = frames;
    this.bases = bases;
    this.groups = groups;
    this.previewColumns = segment.previewColumns;

    const texels = vertexCount * groups;
    this.coefficientWidth = Math.min(MAX_WIDTH, Math.max(1, texels));
    const rows = Math.ceil(texels / this.coefficientWidth);
    const coefficients = new Float32Array(this.coefficientWidth * rows * 4);
    for (let i = 0; i < bases; ++i) {
      const source = segment.coefficients.subarray(i * vertexCount, (i + 1) * vertexCount);
      const g = i >> 2, lane = i & 3;
      for (let v = 0; v < vertexCount; ++v) coefficients[(v * groups + g) * 4 + lane] = source[v];
    }
    this.coefficients = floatTexture(coefficients, this.coefficientWidth, rows);

    const width = 3 * groups + 1, basis = new Float32Array(width * frames * 4), column = 3 * frames;
    for (let f = 0; f < frames; ++f) {
      const row = f * width * 4;
      for (let i = 0; i < bases; ++i)
        for (let k = 0; k < 3; ++k) basis[row + (3 * (i >> 2) + k) * 4 + (i & 3)] = segment.basis[i * column + k * frames + f];
      for (let k = 0; k < 3; ++k) basis[row + 3 * groups * 4 + k] = segment.means[k * frames + f];
    }
    this.basis = floatTexture(basis, width, frames);
  }

  /** Points the uniforms at this segment, frame `frame` of the whole stream, with at most maxBases vectors. */
  bind(uniforms, frame, maxBases) {
    uniforms.cobraCoefficients.value = this.coefficients;
    uniforms.cobraBasis.value = this.basis;
    uniforms.cobraFrame.value = frame - this.firstFrame;
    uniforms.cobraGroups.value = this.groups;
    uniforms.cobraBases.value = maxBases > 0 ? this.previewColumns[Math.min(maxBases, this.bases)] : this.bases;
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
    cobraGroups: { value: 1 },
    cobraBases: { value: 0 },
    cobraCoefficientWidth: { value: 1 },
  };
}
