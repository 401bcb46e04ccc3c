// The GPU path's texture layout, without a GPU: COBRA_POSITION_GLSL's arithmetic done here on GpuSegment's texture
// data must give the decoder's frames to the bit, on a stream whose vertex clusters have different basis counts (so a
// vertex's texels hold fewer groups than the stride) and with a preview. The browser test runs the shader itself.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';

import { dataDir, dataset, encode, scratch } from '../../test/native.js';
import { CobraDecoder, loadCobra } from '../decoder.js';
import { GpuSegment } from './gpu_model.js';

let work;
let module;
before(async () => {
  work = scratch();
  module = await loadCobra();
});
after(() => work.remove());

// cobraPosition(vertex) of COBRA_POSITION_GLSL, in float32 as the shader sums.
function shaderPosition(gpu, vertex, frame, maxBases) {
  const coefficients = gpu.coefficients.image.data, basis = gpu.basis.image.data, width = gpu.basis.image.width;
  const texel = (data, t) => data.subarray(4 * t, 4 * t + 4);
  const basisTexel = (x) => texel(basis, frame * width + x);
  const first = vertex * gpu.stride, cluster = texel(coefficients, first);
  const base = cluster[0], bases = cluster[1], groups = Math.ceil(bases / 4);
  const used = Math.min(bases, maxBases > 0 ? maxBases : Infinity);
  const p = Float32Array.from(basisTexel(base + 3 * groups).subarray(0, 3));
  for (let g = 0; g < Math.ceil(used / 4); ++g) {
    const c = texel(coefficients, first + 1 + g), axes = [0, 1, 2].map((k) => basisTexel(base + 3 * g + k));
    for (let j = 0; j < 4; ++j) {
      const weight = 4 * g + j < used ? c[j] : 0;
      for (let k = 0; k < 3; ++k) p[k] = Math.fround(p[k] + Math.fround(axes[k][j] * weight));
    }
  }
  return p;
}

const chicken = dataset('chickenCrossing');
test('the textures evaluate to the decoded frames, clusters of different sizes and a preview',
  { skip: chicken ? false : `chickenCrossing is not in COBRA_DATA (${dataDir})` }, async () => {
    const stream = join(work.dir, 'chicken.cobra');
    encode(chicken, stream, ['--kg', '0.3']);
    const d = await CobraDecoder.open(readFileSync(stream), { module });
    try {
      const counts = d.clusters(0).map((c) => c.bases);
      assert.ok(new Set(counts.map((n) => Math.ceil(n / 4))).size > 1, `clusters of ${counts} basis vectors`);
      const gpu = new GpuSegment(d, 0);
      assert.equal(gpu.clusterCount, counts.length);
      for (const maxBases of [0, 3])
        for (const f of [0, gpu.frameCount - 1]) {
          const frame = d.frame(gpu.firstFrame + f, undefined, { maxBases });
          for (let v = 0; v < d.vertexCount; ++v) {
            const p = shaderPosition(gpu, v, f, maxBases);
            for (let k = 0; k < 3; ++k)
              if (!Object.is(p[k], frame[3 * v + k]))
                assert.fail(`frame ${f}, bases ${maxBases}: vertex ${v} axis ${k} is ${p[k]}, decoded ${frame[3 * v + k]}`);
          }
        }
      gpu.dispose();
    } finally {
      d.dispose();
    }
  });
