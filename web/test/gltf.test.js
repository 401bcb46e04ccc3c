// glTF written by cobra_dec: the Khronos glTF-Validator finds no error in it, and three.js's GLTFLoader plays it back
// (in headless Chromium) to the frames the cobra stream decodes to. The sources are the Khronos samples in
// COBRA_DATA/gltf, encoded by the native tools.
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { after, before, test } from 'node:test';

import validator from 'gltf-validator';

import { serve } from '../scripts/serve.js';
import { chromiumPath, launchChromium, openPage } from './browser.js';
import { dataDir, run, scratch } from './native.js';

const samples = ['CesiumMan', 'Fox', 'RiggedSimple'].filter((n) => existsSync(join(dataDir, 'gltf', `${n}.glb`)));
// What a glTF viewer computes in float32 (morph targets, then the node's translation) against the decoder's sums.
const RELATIVE_TOLERANCE = 1e-5;

let work, outputs;
before(() => {
  work = scratch();
  outputs = [];
  for (const name of samples) {
    const source = join(dataDir, 'gltf', `${name}.glb`), stream = join(work.dir, `${name}.cobra`);
    run('cobra_enc', [source, '-o', stream, '-f', '-q']);
    for (const [file, extra] of [[`${name}.glb`, ['--images-from', source]], [`${name}.gltf`, ['--images-from', source]],
                                 [`${name}-frames.glb`, ['--gltf-frames', '--images-from', source]]]) {
      run('cobra_dec', [stream, '-o', join(work.dir, file), '-f', '-q', ...extra]);
      outputs.push({ name, file, stream: `${name}.cobra` });
    }
  }
});
after(() => work?.remove());

test('the glTF-Validator reports no error in any written file', { skip: samples.length ? false : `no samples in ${dataDir}/gltf` },
  async () => {
    for (const o of outputs) {
      const path = join(work.dir, o.file);
      const report = await validator.validateBytes(new Uint8Array(readFileSync(path)), {
        uri: o.file,
        externalResourceFunction: (uri) => Promise.resolve(new Uint8Array(readFileSync(resolve(dirname(path), decodeURIComponent(uri))))),
      });
      const errors = report.issues.messages.filter((m) => m.severity === 0);
      console.log(`${o.file}: ${report.issues.numErrors} errors, ${report.issues.numWarnings} warnings`);
      assert.equal(report.issues.numErrors, 0, `${o.file}: ${JSON.stringify(errors.slice(0, 5))}`);
    }
  });

test('three.js plays the written glTF back to the decoded frames', {
  skip: !samples.length ? `no samples in ${dataDir}/gltf` : existsSync(chromiumPath) ? false : `no Chromium at ${chromiumPath}`,
}, async () => {
  const server = await serve(0, '127.0.0.1', { '/gltf/': work.dir });
  const browser = await launchChromium();
  try {
    const { page, errors } = await openPage(browser, `http://127.0.0.1:${server.address().port}/test/pages/gltf.html`);
    await page.waitForFunction(() => window.gltfPageReady === true);
    for (const o of outputs) {
      const result = await page.evaluate(([gltf, stream]) => window.compareGltf(gltf, stream),
        [`/gltf/${o.file}`, `/gltf/${o.stream}`]);
      console.log(`${o.file}: ${result.frames} frames in ${result.animations} animations, largest difference ` +
                  `${result.worst.toExponential(2)} of the extent${result.textured ? ', textured' : ''}`);
      assert.ok(result.frames > 0);
      assert.ok(result.worst < RELATIVE_TOLERANCE, `${o.file}: ${result.worst}`);
    }
    assert.deepEqual(errors, []);
  } finally {
    await browser.close();
    server.close();
  }
});
