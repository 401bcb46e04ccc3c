// Plays a cobra geometry (CobraLoader) on a three.js Mesh, one of two ways:
//  - 'cpu': each new frame is decoded in WebAssembly into the position attribute, and normals are recomputed;
//  - 'gpu': each segment's coefficients are uploaded once as a float texture, its basis rows and means as a small one,
//    and the vertex shader evaluates t = B c + m (gpu_model.js); changing frame changes one uniform, nothing is
//    decoded. Normals there are flat, from screen-space derivatives of the position in the fragment shader (three.js's
//    flatShading), since the shader sees one vertex at a time.
// Segment changes, previews with the first K basis vectors (maxBases) and looping work the same on both.
import { Mesh } from 'three';

import { DEFAULT_FRAME_RATE } from '../decoder.js';
import { COBRA_POSITION_GLSL, GpuSegment, cobraUniforms } from './gpu_model.js';

export class CobraPlayer {
  /**
   * geometry: from CobraLoader; material: any three.js mesh material (the GPU path patches a clone of it).
   * options: mode ('gpu' | 'cpu', default 'gpu'), loop (default true), frameRate (default: the stream's).
   */
  constructor(geometry, material, { mode = 'gpu', loop = true, frameRate } = {}) {
    this.decoder = geometry.userData.cobra;
    if (!this.decoder) throw new TypeError('cobra: the geometry does not come from CobraLoader');
    this.geometry = geometry;
    this.loop = loop;
    this.#defaultRate = frameRate ?? this.decoder.frameRate ?? DEFAULT_FRAME_RATE;
    this.frameRate = this.#defaultRate;
    this.clip = null;
    this.#first = 0;
    this.#count = this.decoder.frameCount;
    this.playing = true;
    this.time = 0;
    this.frame = -1;
    this.lastDecodeMilliseconds = 0;
    this.#maxBases = 0;
    this.uniforms = cobraUniforms();
    this.cpuMaterial = material;
    this.gpuMaterial = this.#gpuVersion(material);
    this.mesh = new Mesh(geometry, material);
    // Positions move beyond frame 0's bounds (and on the GPU path the CPU never sees them).
    this.mesh.frustumCulled = false;
    this.#mode = mode === 'cpu' ? 'cpu' : 'gpu';
    this.mesh.material = this.#mode === 'gpu' ? this.gpuMaterial : this.cpuMaterial;
    this.setFrame(0);
  }

  #mode = 'gpu';
  #maxBases = 0;
  #defaultRate = DEFAULT_FRAME_RATE;
  #first = 0; // the frames played: the clip's, or all
  #count = 0;
  #segments = new Map();
  #shown = null; // what was last shown: { frame, mode, maxBases }

  get frameCount() {
    return this.decoder.frameCount;
  }

  get mode() {
    return this.#mode;
  }
  set mode(mode) {
    if (mode !== 'cpu' && mode !== 'gpu') throw new RangeError(`cobra: mode is 'cpu' or 'gpu', not ${mode}`);
    this.#mode = mode;
    this.mesh.material = mode === 'gpu' ? this.gpuMaterial : this.cpuMaterial;
    this.#show();
  }

  /** Basis vectors used per segment: 0 = all, K > 0 = a preview from the first K. */
  get maxBases() {
    return this.#maxBases;
  }
  set maxBases(k) {
    this.#maxBases = Math.max(0, Math.floor(k));
    this.#show();
  }

  /**
   * Plays one clip of the stream (its name or index, see decoder.clips), looping within it at its frame rate; null
   * plays the whole stream again.
   */
  playClip(name) {
    if (name === null || name === undefined) {
      this.clip = null;
      this.#first = 0;
      this.#count = this.decoder.frameCount;
      this.frameRate = this.#defaultRate;
    } else {
      this.clip = this.decoder.clip(name);
      this.#first = this.clip.firstFrame;
      this.#count = this.clip.frameCount;
      this.frameRate = this.clip.frameRate > 0 ? this.clip.frameRate : this.#defaultRate;
    }
    this.setFrame(this.#first);
    this.play();
  }

  play() {
    this.playing = true;
  }
  pause() {
    this.playing = false;
  }

  /** Shows frame `index` of the stream (wrapped into the frames played when looping, else clamped to them). */
  setFrame(index) {
    const n = this.#count;
    let offset = Math.floor(index) - this.#first;
    offset = this.loop ? ((offset % n) + n) % n : Math.min(Math.max(offset, 0), n - 1);
    this.frame = this.#first + offset;
    this.time = offset / this.frameRate;
    this.#show();
  }

  /** Advances the clock by `seconds` while playing; call it once per rendered frame. */
  update(seconds) {
    if (!this.playing) return;
    const duration = this.#count / this.frameRate;
    let time = this.time + seconds;
    if (time >= duration) {
      if (this.loop) {
        time %= duration;
      } else {
        time = duration - 1e-9;
        this.playing = false;
      }
    }
    const frame = this.#first + Math.min(this.#count - 1, Math.floor(time * this.frameRate));
    this.time = time;
    if (frame !== this.frame) {
      this.frame = frame;
      this.#show();
    }
  }

  /** The GPU textures of segment `index`, uploaded on first use and kept. */
  gpuSegment(index) {
    let s = this.#segments.get(index);
    if (!s) {
      s = new GpuSegment(this.decoder, index);
      this.#segments.set(index, s);
    }
    return s;
  }

  #show() {
    if (this.frame < 0) return;
    const shown = this.#shown;
    if (shown && shown.frame === this.frame && shown.mode === this.#mode && shown.maxBases === this.#maxBases) return;
    if (this.#mode === 'gpu') {
      this.gpuSegment(this.decoder.segmentOf(this.frame)).bind(this.uniforms, this.frame, this.#maxBases);
    } else {
      const positions = this.geometry.getAttribute('position');
      const start = performance.now();
      this.decoder.frame(this.frame, positions.array, { maxBases: this.#maxBases });
      this.lastDecodeMilliseconds = performance.now() - start;
      positions.needsUpdate = true;
      this.geometry.computeVertexNormals();
    }
    this.#shown = { frame: this.frame, mode: this.#mode, maxBases: this.#maxBases };
  }

  #gpuVersion(material) {
    const gpu = material.clone();
    gpu.flatShading = true;
    const uniforms = this.uniforms;
    gpu.onBeforeCompile = (shader) => {
      Object.assign(shader.uniforms, uniforms);
      shader.vertexShader = COBRA_POSITION_GLSL + shader.vertexShader.replace(
        '#include <begin_vertex>', 'vec3 transformed = cobraPosition(gl_VertexID);');
    };
    gpu.customProgramCacheKey = () => 'cobra-gpu';
    return gpu;
  }

  /** Frees the GPU textures and the patched material (not the decoder, the geometry or the caller's material). */
  dispose() {
    for (const s of this.#segments.values()) s.dispose();
    this.#segments.clear();
    this.gpuMaterial.dispose();
  }
}
