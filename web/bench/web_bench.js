// The web figures, measured in one run: size of the WebAssembly decoder against Draco's own (npm draco3d), decode
// speed in Node against the native library on one thread (the same streams, encoded here by the native tools), and
// frames per second of the GPU and CPU paths in headless Chromium (SwiftShader: software rendering).
//   npm run bench [-- --out ../docs/results/web.md]
import { execFileSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';

import { serve } from '../scripts/serve.js';
import { CobraDecoder, loadCobra } from '../src/decoder.js';
import { launchChromium, openPage } from '../test/browser.js';
import { dataset, encode, proceduralExample, run, scratch, tool } from '../test/native.js';

const web = new URL('..', import.meta.url).pathname;
const outFlag = process.argv.indexOf('--out');
const outPath = outFlag > 0 ? process.argv[outFlag + 1] : null;
const lines = [];
const say = (line = '') => {
  console.log(line);
  lines.push(line);
};

function sizes(file) {
  const bytes = readFileSync(file);
  return { raw: bytes.length, gzip: gzipSync(bytes, { level: 9 }).length };
}
const kb = (n) => (n / 1024).toFixed(1);

function median(values) {
  const s = [...values].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)];
}

// Repeats fn until it has run `minimumMs` and at least `minimumRuns` times; the median time per run in ms.
function time(fn, minimumRuns = 5, minimumMs = 400) {
  const runs = [];
  const start = performance.now();
  while (runs.length < minimumRuns || performance.now() - start < minimumMs) {
    const t = performance.now();
    fn();
    runs.push(performance.now() - t);
  }
  return median(runs);
}

// ---- sizes ----
const ours = { wasm: sizes(join(web, 'dist/cobra_decoder.wasm')), js: sizes(join(web, 'dist/cobra_decoder.mjs')) };
const draco = {
  wasm: sizes(join(web, 'node_modules/draco3d/draco_decoder.wasm')),
  js: sizes(join(web, 'node_modules/draco3d/draco_decoder_nodejs.js')),
};
const dracoVersion = JSON.parse(readFileSync(join(web, 'node_modules/draco3d/package.json'), 'utf8')).version;
say('# cobra on the web: measured figures');
say();
say(`Made by \`npm run bench\` in web/ (web/bench/web_bench.js) on ${new Date().toISOString().slice(0, 10)}.`);
say();
say('## Size of the decoder');
say();
say('| | .wasm | JS glue | total | .wasm gzip -9 | JS gzip -9 | total gzip -9 |');
say('|---|---|---|---|---|---|---|');
for (const [name, s] of [['cobra (web/dist)', ours], [`Draco ${dracoVersion} decoder (npm draco3d)`, draco]])
  say(`| ${name} | ${kb(s.wasm.raw)} KB | ${kb(s.js.raw)} KB | ${kb(s.wasm.raw + s.js.raw)} KB | ${kb(s.wasm.gzip)} KB | ` +
      `${kb(s.js.gzip)} KB | ${kb(s.wasm.gzip + s.js.gzip)} KB |`);
say();
say(`cobra's decoder holds Draco's mesh decoder (connectivity), OpenMesh's half-edge mesh (the coefficient traversal) ` +
    `and its own coders. Ratio, total: ${((ours.wasm.raw + ours.js.raw) / (draco.wasm.raw + draco.js.raw)).toFixed(2)}× ` +
    `raw, ${((ours.wasm.gzip + ours.js.gzip) / (draco.wasm.gzip + draco.js.gzip)).toFixed(2)}× gzipped.`);
say();

// ---- streams ----
const work = scratch();
const streams = [];
try {
  const example = proceduralExample(work.dir);
  streams.push({ name: 'procedural example', file: join(work.dir, 'example.cobra'), source: example });
  for (const name of ['chickenCrossing', 'pjump']) {
    const animation = dataset(name);
    if (animation) streams.push({ name, file: join(work.dir, `${name}.cobra`), source: animation });
    else say(`(${name} is not in COBRA_DATA: left out)`);
  }
  run('cobra_example', ['-o', join(work.dir, 'sheet35k'), '--columns', '132', '--rows', '133', '--frames', '300', '-f']);
  const sheet = { pc2: join(work.dir, 'sheet35k.pc2'), obj: join(work.dir, 'sheet35k.obj') };
  streams.push({ name: 'wave sheet, 300 frames', file: join(work.dir, 'sheet35k.cobra'), source: sheet, kg: '0.1' });
  for (const s of streams) encode(s.source, s.file, ['--kg', s.kg ?? '0.1']);

  // Native, one thread, Google Benchmark.
  const report = JSON.parse(execFileSync(tool('cobra_stream_decode_bench'), ['--benchmark_format=json'], {
    env: { ...process.env, COBRA_STREAMS: streams.map((s) => s.file).join(',') }, maxBuffer: 1 << 26,
  }).toString());
  const native = {};
  for (const b of report.benchmarks) {
    const [kind, ...path] = b.name.split('/');
    const ms = b.real_time * (b.time_unit === 'us' ? 1e-3 : b.time_unit === 'ns' ? 1e-6 : 1);
    (native[path.join('/')] ??= {})[kind] = ms;
  }

  // WebAssembly in this Node process.
  const module = await loadCobra();
  say('## Decode speed: WebAssembly in Node against the native library, one thread');
  say();
  say(`Node ${process.version}; native: build/bench/cobra_stream_decode_bench (Google Benchmark) on the same files in ` +
      'the same run. Open: verification and entropy decoding; all frames: every frame into a buffer; one frame: ' +
      'random frames alone. M = million vertex positions per second.');
  say();
  say('| stream | F × V, N_B | open wasm / native | all frames wasm / native | one frame wasm / native |');
  say('|---|---|---|---|---|');
  for (const s of streams) {
    const bytes = readFileSync(s.file);
    const open = time(() => new CobraDecoder(module, bytes).dispose());
    const d = new CobraDecoder(module, bytes);
    const all = new Float32Array(d.frameCount * d.vertexCount * 3);
    const full = time(() => d.frames(0, d.frameCount, all));
    const out = new Float32Array(d.vertexCount * 3);
    let frame = 0;
    const one = time(() => {
      for (let k = 0; k < 20; ++k) {
        d.frame(frame, out);
        frame = (frame * 7919 + 13) % d.frameCount;
      }
    }) / 20;
    const n = native[s.file];
    const rate = (ms, frames) => ((frames * d.vertexCount) / ms / 1e3).toFixed(0);
    const ratio = (w, x) => `**${(x / w).toFixed(2)}×**`;
    say(`| ${s.name} | ${d.frameCount} × ${d.vertexCount.toLocaleString('en')}, ${d.basisCount} | ${open.toFixed(1)} / ` +
        `${n.open.toFixed(1)} ms ${ratio(open, n.open)} | ${full.toFixed(1)} ms, ${rate(full, d.frameCount)} M / ` +
        `${n.all_frames.toFixed(1)} ms, ${rate(n.all_frames, d.frameCount)} M ${ratio(full, n.all_frames)} | ` +
        `${(one * 1e3).toFixed(0)} µs, ${rate(one, 1)} M / ${(n.one_frame * 1e3).toFixed(0)} µs, ` +
        `${rate(n.one_frame, 1)} M ${ratio(one, n.one_frame)} |`);
    d.dispose();
  }
  say();
  say('Ratios are native time / WebAssembly time (1 = as fast as native). The native reconstruction runs on AVX2 ' +
      '(8 floats a register), WebAssembly on SIMD128 (4).');
  say();

  // GPU and CPU paths in headless Chromium.
  const server = await serve(0, '127.0.0.1', { '/streams/': work.dir });
  const browser = await launchChromium();
  try {
    const { page, errors } = await openPage(browser,
      `http://127.0.0.1:${server.address().port}/demo/?src=/streams/sheet35k.cobra`, { width: 1280, height: 800 });
    await page.evaluate(async () => { await window.cobraDemo.ready; }); // not the player: it would be copied out
    const renderer = await page.evaluate(() => {
      const gl = window.cobraDemo.renderer.getContext();
      const info = gl.getExtension('WEBGL_debug_renderer_info');
      return info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
    });
    const measure = (mode) => page.evaluate(async (mode) => {
      const { player } = window.cobraDemo;
      player.mode = mode;
      player.play();
      await new Promise((resolve) => setTimeout(resolve, 1000)); // warm up: shaders, uploads
      let frames = 0, decode = 0;
      const start = performance.now();
      await new Promise((resolve) => {
        const tick = () => {
          ++frames;
          decode += player.lastDecodeMilliseconds;
          if (performance.now() - start < 4000) requestAnimationFrame(tick);
          else resolve();
        };
        requestAnimationFrame(tick);
      });
      const seconds = (performance.now() - start) / 1000;
      return { fps: frames / seconds, decode: decode / frames, vertices: player.decoder.vertexCount };
    }, mode);
    const gpu = await measure('gpu');
    const cpu = await measure('cpu');
    say('## Frames per second in headless Chromium');
    say();
    say(`The demo page playing the ${gpu.vertices.toLocaleString('en')}-vertex wave sheet, 1280 × 800, in Debian's ` +
        `Chromium headless, WebGL renderer "${renderer}": **software rendering** (SwiftShader on the CPU), not a GPU.`);
    say();
    say('| path | frames / s | CPU decode per shown frame |');
    say('|---|---|---|');
    say(`| GPU (vertex shader evaluates t = B c + m) | ${gpu.fps.toFixed(1)} | none |`);
    say(`| CPU (WebAssembly decode + normals) | ${cpu.fps.toFixed(1)} | ${cpu.decode.toFixed(2)} ms |`);
    say();
    if (errors.length) say(`Page errors: ${errors.join('; ')}`);
  } finally {
    await browser.close();
    server.close();
  }
} finally {
  work.remove();
}
if (outPath) writeFileSync(outPath, lines.join('\n') + '\n');

