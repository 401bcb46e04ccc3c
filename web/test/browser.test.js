// The demo page in a real browser (Debian's Chromium, headless, WebGL by SwiftShader): it plays on both paths, the GPU
// path's positions (read back from its vertex shader) match the CPU path's decoded frames, segment changes, previews
// and looping work, nothing is logged as an error, and a screenshot is saved as docs/results/web_player.png.
import assert from 'node:assert/strict';
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';

import { serve } from '../scripts/serve.js';
import { chromiumPath, launchChromium, openPage } from './browser.js';
import { encode, proceduralExample, repoRoot, scratch } from './native.js';

// GPU and CPU sum the same products in the same order, but a GPU may fuse multiply-adds: allow a few float ulps of
// the animation's extent.
const RELATIVE_TOLERANCE = 1e-5;

let server, browser, work, base;
before(async () => {
  work = scratch();
  const example = proceduralExample(work.dir);
  encode(example, join(work.dir, 'segments.cobra'), ['--segment-frames', '30']);
  writeFileSync(join(work.dir, 'clips.txt'), 'wave 0 60 30\nrest 60 60 20\n');
  encode(example, join(work.dir, 'clips.cobra'), ['--clips', join(work.dir, 'clips.txt')]);
  server = await serve(0, '127.0.0.1', { '/streams/': work.dir });
  base = `http://127.0.0.1:${server.address().port}`;
  browser = await launchChromium();
});
after(async () => {
  await browser?.close();
  server?.close();
  work?.remove();
});

// Compares the two paths on the given frames (and a preview) inside the page; returns the worst relative error.
function comparePaths(page, frames, maxBases) {
  return page.evaluate(({ frames, maxBases }) => {
    const { player } = window.cobraDemo;
    const d = player.decoder;
    player.pause();
    player.maxBases = maxBases;
    const first = d.frame(0);
    let lo = Infinity, hi = -Infinity;
    for (const x of first) {
      lo = Math.min(lo, x);
      hi = Math.max(hi, x);
    }
    const extent = hi - lo;
    let worst = 0;
    for (const f of frames) {
      player.mode = 'gpu';
      player.setFrame(f);
      const gpu = window.cobraDemo.readGpuPositions();
      player.mode = 'cpu';
      const cpu = player.geometry.getAttribute('position').array;
      const expected = d.frame(f, undefined, { maxBases });
      for (let i = 0; i < cpu.length; ++i) {
        if (cpu[i] !== expected[i]) throw new Error(`CPU path, frame ${f}: value ${i} is not the decoder's`);
        worst = Math.max(worst, Math.abs(gpu[i] - cpu[i]) / extent);
      }
    }
    player.maxBases = 0;
    return { worst, segments: d.segmentCount, bases: d.basisCount };
  }, { frames, maxBases });
}

test('the demo plays the default stream on both paths, and the GPU positions match the CPU', {
  skip: existsSync(chromiumPath) ? false : `no Chromium at ${chromiumPath} (scripts/install-deps.sh installs it)`,
}, async () => {
  const { page, errors } = await openPage(browser, `${base}/demo/`);
  await page.evaluate(async () => { await window.cobraDemo.ready; }); // not the player: it would be copied out

  const info = await page.evaluate(() => {
    const d = window.cobraDemo.player.decoder;
    return { frames: d.frameCount, vertices: d.vertexCount, bases: d.basisCount };
  });
  assert.equal(info.frames, 120, 'the procedural example');

  const full = await comparePaths(page, [0, 1, 57, 119], 0);
  console.log(`GPU against CPU, largest difference / extent: ${full.worst.toExponential(2)}`);
  assert.ok(full.worst < RELATIVE_TOLERANCE, `GPU against CPU: ${full.worst}`);
  const preview = await comparePaths(page, [0, 64], 2);
  assert.ok(preview.worst < RELATIVE_TOLERANCE, `preview with 2 basis vectors: ${preview.worst}`);

  // Both paths play: the clock moves the frame, and it loops.
  for (const mode of ['gpu', 'cpu']) {
    const played = await page.evaluate(async (mode) => {
      const { player } = window.cobraDemo;
      player.mode = mode;
      player.setFrame(0);
      player.play();
      const start = player.frame;
      await new Promise((resolve) => setTimeout(resolve, 600));
      const moved = player.frame !== start;
      player.setFrame(player.frameCount - 1);
      player.update(2.5 / player.frameRate);
      return { moved, wrapped: player.frame, playing: player.playing };
    }, mode);
    assert.ok(played.moved, `${mode}: the frame did not advance`);
    assert.equal(played.wrapped, 1, `${mode}: looping from the last frame`);
  }
  await page.evaluate(() => {
    const { player } = window.cobraDemo;
    player.mode = 'gpu';
    player.setFrame(40);
    player.pause();
  });
  await page.waitForTimeout(700); // a panel update with the frame rate
  const results = join(repoRoot, 'docs', 'results');
  mkdirSync(results, { recursive: true });
  await page.screenshot({ path: join(results, 'web_player.png') });
  assert.deepEqual(errors, []);
  await page.close();
});

test('segment changes and previews on a stream of several segments', {
  skip: existsSync(chromiumPath) ? false : `no Chromium at ${chromiumPath}`,
}, async () => {
  const { page, errors } = await openPage(browser, `${base}/demo/?src=/streams/segments.cobra`);
  await page.evaluate(async () => { await window.cobraDemo.ready; }); // not the player: it would be copied out
  const frames = [0, 29, 30, 31, 59, 60, 89, 90, 119, 0];
  const full = await comparePaths(page, frames, 0);
  assert.ok(full.segments >= 4, `${full.segments} segments`);
  assert.ok(full.worst < RELATIVE_TOLERANCE, `GPU against CPU across segments: ${full.worst}`);
  const preview = await comparePaths(page, frames, 1);
  assert.ok(preview.worst < RELATIVE_TOLERANCE, `preview across segments: ${preview.worst}`);
  // The GPU path uploads each segment once, however often it is shown.
  const uploads = await page.evaluate(() => {
    const { player } = window.cobraDemo;
    const seen = new Set();
    for (let f = 0; f < player.frameCount; f += 5) seen.add(player.gpuSegment(player.decoder.segmentOf(f)));
    return { textures: seen.size, segments: player.decoder.segmentCount };
  });
  assert.equal(uploads.textures, uploads.segments);
  // Opening another stream in the page (the URL field) replaces the first.
  await page.fill('#url', '/demo/example.cobra');
  await page.click('#url-form button');
  await page.waitForFunction(() => window.cobraDemo.player?.decoder.segmentCount === 1);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a clip plays and loops within its frames, picked in the page', {
  skip: existsSync(chromiumPath) ? false : `no Chromium at ${chromiumPath}`,
}, async () => {
  const { page, errors } = await openPage(browser, `${base}/demo/?src=/streams/clips.cobra`);
  await page.evaluate(async () => { await window.cobraDemo.ready; }); // not the player: it would be copied out
  assert.equal(await page.isVisible('#clip'), true, 'the clip menu shows');
  await page.selectOption('#clip', '1');
  const seen = await page.evaluate(async () => {
    const { player } = window.cobraDemo;
    const frames = new Set();
    for (let i = 0; i < 90; ++i) {
      player.update(1 / 20);
      frames.add(player.frame);
    }
    return { frames: [...frames], rate: player.frameRate, clip: player.clip.name };
  });
  assert.equal(seen.clip, 'rest');
  assert.equal(seen.rate, 20);
  assert.ok(seen.frames.every((f) => f >= 60 && f < 120), `frames ${seen.frames}`);
  assert.ok(seen.frames.includes(60) && seen.frames.includes(119), 'it loops through the whole clip');
  assert.deepEqual(errors, []);
  await page.close();
});
