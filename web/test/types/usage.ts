// Compiled by `tsc -p test/types` (npm test): the declarations describe the API as the tests and the demo use it.
import * as THREE from 'three';

import { CobraDecoder, CobraError, DEFAULT_FRAME_RATE, heapInUse, loadCobra } from 'cobra-decoder';
import { COBRA_POSITION_GLSL, CobraLoader, CobraPlayer, GpuSegment, readGpuPositions } from 'cobra-decoder/three';

export async function play(url: string, renderer: THREE.WebGLRenderer, scene: THREE.Scene): Promise<number> {
  const module = await loadCobra();
  const decoder: CobraDecoder = await CobraDecoder.open(fetch(url), { module });
  const frame: Float32Array = decoder.frame(0, undefined, { maxBases: 4 });
  const all: Float32Array = decoder.frames(0, decoder.frameCount);
  const last = decoder.segmentOf(decoder.frameCount - 1);
  const segment = decoder.segment(last);
  const bases: number = decoder.clusters(last).reduce((n, c) => n + c.bases, 0);
  const gpu = new GpuSegment(decoder, last);
  const frames: number = gpu.frameCount + decoder.segmentRange(last).firstFrame + segment.bases + bases;
  gpu.dispose();
  decoder.dispose();

  const geometry: THREE.BufferGeometry = await new CobraLoader().setWasmUrl('/dist/cobra_decoder.wasm').loadAsync(url);
  const player = new CobraPlayer(geometry, new THREE.MeshStandardMaterial(), { mode: 'gpu', loop: true });
  scene.add(player.mesh);
  player.maxBases = 8;
  player.mode = 'cpu';
  player.update(1 / 60);
  player.setFrame(player.frameCount - 1);
  const positions: Float32Array = readGpuPositions(renderer, player);
  try {
    await CobraDecoder.open(new Uint8Array(4));
  } catch (e) {
    if (e instanceof CobraError) console.log(e.category, e.detail);
  }
  return frames + frame.length + all.length + positions.length + heapInUse(module) + DEFAULT_FRAME_RATE + COBRA_POSITION_GLSL.length;
}
