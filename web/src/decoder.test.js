// The WebAssembly decoder against the native one: the same floats to the bit, the same refusals, no leaks.
import assert from 'node:assert/strict';
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, describe, test } from 'node:test';

import {
  dataDir, dataset, encode, proceduralExample, readObjTriangles, readPc2, run, scratch,
} from '../test/native.js';
import { CobraDecoder, CobraError, heapInUse, loadCobra } from './decoder.js';

let work;
let module;
before(async () => {
  work = scratch();
  module = await loadCobra();
});
after(() => work.remove());

function sameBits(actual, expected, what) {
  assert.equal(actual.length, expected.length, `${what}: length`);
  const a = new Uint32Array(actual.buffer, actual.byteOffset, actual.length);
  const b = new Uint32Array(expected.buffer, expected.byteOffset, expected.length);
  for (let i = 0; i < a.length; ++i)
    if (a[i] !== b[i]) assert.fail(`${what}: float ${i} is ${actual[i]}, native ${expected[i]}`);
}

// Encodes with cobra_enc, decodes with cobra_dec (and with --bases K), then checks every frame the WebAssembly
// decoder gives: all at once, one by one, and the preview.
async function checkAgainstNative(name, animation, encodeOptions = []) {
  const stream = join(work.dir, `${name}.cobra`), decoded = join(work.dir, `${name}.pc2`);
  const mesh = join(work.dir, `${name}.obj`), preview = join(work.dir, `${name}.preview.pc2`);
  encode(animation, stream, encodeOptions);
  run('cobra_dec', [stream, '-o', decoded, '--mesh', mesh, '-f', '-q']);
  const native = readPc2(decoded);
  const d = await CobraDecoder.open(readFileSync(stream), { module });
  try {
    assert.equal(d.frameCount, native.frames);
    assert.equal(d.vertexCount, native.vertices);
    assert.deepEqual(d.triangles, readObjTriangles(mesh));
    assert.equal(d.triangleCount * 3, d.triangles.length);
    sameBits(d.frames(0, d.frameCount), native.positions, `${name}, all frames`);
    const frameFloats = d.vertexCount * 3, out = new Float32Array(frameFloats);
    for (let f = d.frameCount - 1; f >= 0; --f) {
      assert.equal(d.frame(f, out), out);
      sameBits(out, native.positions.subarray(f * frameFloats, (f + 1) * frameFloats), `${name}, frame ${f} alone`);
    }
    const k = Math.max(1, d.basisCount >> 2);
    run('cobra_dec', [stream, '-o', preview, '--bases', String(k), '-f', '-q']);
    sameBits(d.frames(0, d.frameCount, undefined, { maxBases: k }), readPc2(preview).positions, `${name}, ${k} bases`);
    return { frames: d.frameCount, vertices: d.vertexCount, segments: d.segmentCount, bases: d.basisCount };
  } finally {
    d.dispose();
  }
}

describe('frames are bit-identical to cobra_dec', () => {
  test('the procedural example', async () => {
    const info = await checkAgainstNative('example', proceduralExample(work.dir));
    assert.equal(info.frames, 120);
  });
  test('the procedural example in several segments', async () => {
    const info = await checkAgainstNative('example-segments', proceduralExample(work.dir), ['--segment-frames', '25']);
    assert.ok(info.segments >= 4, `${info.segments} segments`);
  });
  for (const name of ['fox_walk', 'chickenCrossing', 'cesiumman']) {
    const animation = dataset(name);
    test(name, { skip: animation ? false : `${name} is not in COBRA_DATA (${dataDir})` }, async () => {
      await checkAgainstNative(name, animation);
    });
  }
  const chicken = dataset('chickenCrossing');
  test('chickenCrossing in 100-frame segments', { skip: chicken ? false : `chickenCrossing is not in ${dataDir}` },
    async () => {
      const info = await checkAgainstNative('chicken-segments', chicken, ['--segment-frames', '100', '--kg', '0.3']);
      assert.equal(info.segments, 4);
    });
});

describe('clips', () => {
  test('are listed and decoded as cobra_dec --clip decodes them', async () => {
    const stream = join(work.dir, 'clips.cobra'), table = join(work.dir, 'clips.txt');
    writeFileSync(table, 'wave 0 50 30\nrest 50 40 24\nend 95 25\n');
    encode(proceduralExample(work.dir), stream, ['--clips', table]);
    const d = await CobraDecoder.open(readFileSync(stream), { module });
    try {
      assert.deepEqual(d.clips.map((c) => [c.name, c.firstFrame, c.frameCount, c.frameRate]),
        [['wave', 0, 50, 30], ['rest', 50, 40, 24], ['end', 95, 25, 0]]);
      assert.equal(d.frameRate, 30);
      assert.equal(d.clip('1').name, 'rest');
      assert.throws(() => d.clip('jump'), (e) => e.category === 'invalid argument' && /'wave', 'rest', 'end'/.test(e.detail));
      const out = join(work.dir, 'rest.pc2');
      run('cobra_dec', [stream, '-o', out, '--clip', 'rest', '-f', '-q']);
      sameBits(d.clipFrames('rest'), readPc2(out).positions, 'clip rest');
    } finally {
      d.dispose();
    }
  });
});

describe('the model of a segment', () => {
  test('evaluates to the decoded frames', async () => {
    const stream = join(work.dir, 'model.cobra');
    encode(proceduralExample(work.dir), stream, ['--segment-frames', '40']);
    const d = await CobraDecoder.open(readFileSync(stream), { module });
    try {
      for (let index = 0; index < d.segmentCount; ++index) {
        const s = d.segment(index), rows = 3 * s.frameCount, V = d.vertexCount;
        assert.equal(d.segmentOf(s.firstFrame), index);
        assert.equal(d.segmentOf(s.firstFrame + s.frameCount - 1), index);
        for (const f of [0, s.frameCount - 1]) {
          const frame = d.frame(s.firstFrame + f), mine = new Float32Array(V * 3);
          for (let v = 0; v < V; ++v)
            for (let k = 0; k < 3; ++k) {
              let p = s.means[k * s.frameCount + f];
              for (let i = 0; i < s.bases; ++i)
                p = Math.fround(p + Math.fround(s.basis[i * rows + k * s.frameCount + f] * s.coefficients[i * V + v]));
              mine[v * 3 + k] = p;
            }
          sameBits(mine, frame, `segment ${index}, frame ${f}`);
        }
      }
    } finally {
      d.dispose();
    }
  });
});

describe('the vertex clusters of a segment', () => {
  test('each evaluates to the decoded frames at its own vertices', async () => {
    const stream = join(work.dir, 'clusters.cobra');
    encode(proceduralExample(work.dir), stream, ['--segment-frames', '40', '--clusters', '3']);
    const d = await CobraDecoder.open(readFileSync(stream), { module });
    try {
      for (let index = 0; index < d.segmentCount; ++index) {
        const { firstFrame, frameCount } = d.segmentRange(index), clusters = d.clusters(index), rows = 3 * frameCount;
        assert.equal(clusters.length, 3);
        const covered = new Uint8Array(d.vertexCount);
        for (const c of clusters) for (const v of c.vertex) covered[v] += 1;
        assert.ok(covered.every((n) => n === 1), 'every vertex in one cluster');
        for (const f of [0, frameCount - 1]) {
          const frame = d.frame(firstFrame + f), mine = new Float32Array(d.vertexCount * 3);
          for (const c of clusters)
            for (let j = 0; j < c.vertices; ++j)
              for (let k = 0; k < 3; ++k) {
                let p = c.means[k * frameCount + f];
                for (let i = 0; i < c.bases; ++i)
                  p = Math.fround(p + Math.fround(c.basis[i * rows + k * frameCount + f] * c.coefficients[i * c.vertices + j]));
                mine[c.vertex[j] * 3 + k] = p;
              }
          sameBits(mine, frame, `segment ${index}, frame ${f}`);
        }
      }
      assert.throws(() => d.clusters(d.segmentCount), (e) => e.category === 'invalid argument');
      assert.throws(() => d.segmentRange(d.segmentCount), RangeError);
    } finally {
      d.dispose();
    }
  });
});

describe('bad streams', () => {
  test('each is refused with the category the C library gives', async () => {
    const folder = join(work.dir, 'bad');
    run('cobra_write_bad_streams', [folder]);
    const cases = JSON.parse(readFileSync(join(folder, 'cases.json'), 'utf8'));
    assert.ok(cases.length > 40, `${cases.length} cases`);
    for (const c of cases) {
      assert.equal(c.c_library, c.expected === 'ok' ? 'ok' : c.expected, `${c.name}: the C library itself`);
      let answer = 'ok';
      let d;
      try {
        d = await CobraDecoder.open(readFileSync(join(folder, c.file)), { module });
        d.frames(0, d.frameCount);
      } catch (e) {
        assert.ok(e instanceof CobraError, `${c.name}: ${e}`);
        assert.ok(e.detail.length > 0, `${c.name}: the message`);
        answer = e.category;
      } finally {
        d?.dispose();
      }
      assert.equal(answer, c.c_library, c.name);
    }
  });

  test('misuse is an error too', async () => {
    const d = await CobraDecoder.open(readFileSync(join(work.dir, 'example.cobra')), { module });
    assert.throws(() => d.frame(d.frameCount), (e) => e instanceof CobraError && e.category === 'invalid argument');
    assert.throws(() => d.segment(d.segmentCount), (e) => e.category === 'invalid argument');
    assert.throws(() => d.frame(0, new Float32Array(3)), RangeError);
    d.dispose();
    d.dispose();
    assert.throws(() => d.frame(0), /disposed/);
    await assert.rejects(CobraDecoder.open('not bytes', { module }), TypeError);
  });
});

describe('sources', () => {
  test('a fetch Response, an ArrayBuffer and a typed array view', async () => {
    const bytes = readFileSync(join(work.dir, 'example.cobra'));
    const expected = await CobraDecoder.open(bytes, { module });
    const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
    for (const source of [new Response(bytes), buffer, new DataView(buffer), Promise.resolve(new Response(bytes))]) {
      const d = await CobraDecoder.open(source, { module });
      sameBits(d.frame(7), expected.frame(7), 'frame 7');
      assert.equal(d.byteLength, bytes.byteLength);
      d.dispose();
    }
    expected.dispose();
    await assert.rejects(CobraDecoder.open(new Response('x', { status: 404 }), { module }), /HTTP 404/);
  });
});

describe('memory', () => {
  test('opening and disposing a thousand times does not grow the heap', async () => {
    const bytes = readFileSync(join(work.dir, 'example.cobra'));
    const cycle = () => {
      const d = new CobraDecoder(module, bytes);
      d.frame(3);
      d.segment(0);
      void d.triangles;
      d.dispose();
    };
    for (let i = 0; i < 10; ++i) cycle();
    const heapBytes = module.HEAPU8.buffer.byteLength, inUse = heapInUse(module);
    for (let i = 0; i < 1000; ++i) cycle();
    assert.equal(module.HEAPU8.buffer.byteLength, heapBytes, 'the heap grew');
    assert.equal(heapInUse(module), inUse, 'bytes in use changed');
    // A refused stream leaves nothing behind either.
    for (let i = 0; i < 100; ++i) assert.throws(() => new CobraDecoder(module, bytes.subarray(0, 100)), CobraError);
    assert.equal(heapInUse(module), inUse, 'a refused stream leaked');
  });
});
