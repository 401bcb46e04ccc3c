// The cobra decoder in WebAssembly: libcobra's own decoder sources behind its C ABI (include/cobra/cobra.h), compiled
// with Emscripten. This module loads the .wasm once and wraps a stream in a CobraDecoder.
import createCobraModule from '../dist/cobra_decoder.mjs';

const defaultWasmUrl = new URL('../dist/cobra_decoder.wasm', import.meta.url);

// Sizes of the C ABI's structs in wasm32 (uint32_t, float and pointers are all 4 bytes).
const STREAM_INFO_BYTES = 28; // frames, vertices, triangles, bases, segments, start_frame, sample_rate
const SEGMENT_BYTES = 24; // first_frame, frames, bases, basis*, means*, coefficients*
const CLIP_BYTES = 16; // name*, first_frame, frames, frame_rate
const CLUSTER_BYTES = 24; // vertices, bases, vertex*, basis*, means*, coefficients*
const FRAME_RANGE_BYTES = 8; // first_frame, frames
// frames() decodes through a scratch buffer of at most this many floats (64 MB) at a time.
const CHUNK_FLOATS = 16 << 20;
// Streams that record no frame rate (PC2 caches carry none) play at this one.
export const DEFAULT_FRAME_RATE = 30;

/** A library call that failed: `category` is the library's status name (e.g. "corrupt stream"). */
export class CobraError extends Error {
  constructor(category, message) {
    super(`${category}: ${message}`);
    this.name = 'CobraError';
    this.category = category;
    this.detail = message;
  }
}

let sharedModule = null;

async function wasmBytes(url) {
  if (url.protocol === 'file:') {
    const { readFile } = await import('node:fs/promises');
    return readFile(url);
  }
  const response = await fetch(url);
  if (!response.ok) throw new Error(`cobra: cannot fetch ${url}: HTTP ${response.status}`);
  return response.arrayBuffer();
}

/**
 * Loads and instantiates the WebAssembly decoder (once; later calls return the same module).
 * options.wasmUrl: where the .wasm is (default: dist/ beside this package); options.wasmBinary: its bytes instead.
 */
export function loadCobra(options = {}) {
  if (sharedModule && !options.wasmUrl && !options.wasmBinary) return sharedModule;
  const loading = (async () => {
    const binary = options.wasmBinary ?? (await wasmBytes(new URL(options.wasmUrl ?? defaultWasmUrl, import.meta.url)));
    return createCobraModule({
      // The Emscripten glue would fetch the .wasm itself, which Node cannot do for a file: give it the bytes.
      instantiateWasm(imports, receive) {
        WebAssembly.instantiate(binary, imports).then((result) => receive(result.instance));
        return {};
      },
    });
  })();
  if (!options.wasmUrl && !options.wasmBinary) sharedModule = loading;
  return loading;
}

async function bytesOf(source) {
  source = await source;
  if (source instanceof Uint8Array) return source;
  if (source instanceof ArrayBuffer) return new Uint8Array(source);
  if (ArrayBuffer.isView(source)) return new Uint8Array(source.buffer, source.byteOffset, source.byteLength);
  if (source && typeof source.arrayBuffer === 'function') {
    if ('ok' in source && !source.ok) throw new Error(`cobra: HTTP ${source.status} for ${source.url}`);
    return new Uint8Array(await source.arrayBuffer());
  }
  throw new TypeError('cobra: a stream is an ArrayBuffer, a typed array or a fetch Response');
}

/** One cobra stream, decoded in WebAssembly. Call dispose() when done: the decoder lives in the module's heap. */
export class CobraDecoder {
  /** Opens a stream from an ArrayBuffer, a typed array, a fetch Response, or a promise of one of them. */
  static async open(source, options = {}) {
    const [module, bytes] = await Promise.all([options.module ?? loadCobra(options), bytesOf(source)]);
    return new CobraDecoder(module, bytes);
  }

  /** Opens bytes with a module that loadCobra() already gave (no await). */
  constructor(module, bytes) {
    this.module = module;
    this.byteLength = bytes.byteLength;
    const m = module;
    const data = m._malloc(Math.max(bytes.byteLength, 1));
    const handle = m._malloc(4);
    try {
      m.HEAPU8.set(bytes, data);
      this.#check(m._cobra_decoder_open(data, bytes.byteLength, handle));
      this.handle = m.HEAPU32[handle >> 2];
    } finally {
      m._free(handle);
      m._free(data);
    }
    const info = m._malloc(STREAM_INFO_BYTES);
    try {
      this.#check(m._cobra_decoder_info(this.handle, info));
      const u32 = m.HEAPU32, f32 = m.HEAPF32, i = info >> 2;
      this.frameCount = u32[i];
      this.vertexCount = u32[i + 1];
      this.triangleCount = u32[i + 2];
      this.basisCount = u32[i + 3];
      this.segmentCount = u32[i + 4];
      this.startFrame = f32[i + 5];
      this.sampleRate = f32[i + 6];
    } finally {
      m._free(info);
    }
    this.#frameFloats = this.vertexCount * 3;
    this.clips = this.#readClips();
    this.frameRate = this.clips.find((c) => c.frameRate > 0)?.frameRate ?? DEFAULT_FRAME_RATE;
  }

  #frameFloats = 0;
  #scratch = 0;
  #scratchFloats = 0;
  #triangles = null;
  #segments = null;

  #readClips() {
    const m = this.module, at = m._malloc(Math.max(CLIP_BYTES, 4));
    try {
      this.#check(m._cobra_decoder_clip_count(this.handle, at));
      const count = m.HEAPU32[at >> 2], clips = [];
      for (let index = 0; index < count; ++index) {
        this.#check(m._cobra_decoder_clip(this.handle, index, at));
        const i = at >> 2;
        clips.push(Object.freeze({
          name: m.UTF8ToString(m.HEAPU32[i]), firstFrame: m.HEAPU32[i + 1], frameCount: m.HEAPU32[i + 2],
          frameRate: m.HEAPF32[i + 3],
        }));
      }
      return Object.freeze(clips);
    } finally {
      m._free(at);
    }
  }

  #attributes = new Map();

  /**
   * A static per-vertex attribute, when the stream carries it (a glTF or textured OBJ source), else null:
   * 'uv' (texture coordinate set `set`, 2 floats per vertex), 'color' (RGBA, 4) or 'normal' (rest pose, 3).
   */
  attribute(name, set = 0) {
    const key = `${name}${set}`;
    if (this.#attributes.has(key)) return this.#attributes.get(key);
    const kinds = { uv: [0, 2], color: [1, 4], normal: [2, 3] };
    if (!(name in kinds)) throw new TypeError(`cobra: attribute is 'uv', 'color' or 'normal', not ${name}`);
    const m = this.module, [kind, components] = kinds[name];
    let values = null;
    const sets = m._malloc(4);
    try {
      this.#check(m._cobra_decoder_texcoord_sets(this.#live(), sets));
      const present = name === 'uv' ? set < m.HEAPU32[sets >> 2] : true;
      if (present) {
        const floats = this.vertexCount * components, at = this.#scratchFor(floats);
        // Colours and normals may be absent: the library says so with an error, which here means null.
        if (m._cobra_decoder_attribute(this.handle, kind, set, at, floats) === 0)
          values = m.HEAPF32.slice(at >> 2, (at >> 2) + floats);
      }
    } finally {
      m._free(sets);
    }
    this.#attributes.set(key, values);
    return values;
  }

  /** The clip called `name` (or of index `name`); a CobraError ("invalid argument") listing the clips if none. */
  clip(name) {
    const m = this.module, text = new TextEncoder().encode(`${name}\0`);
    const at = m._malloc(text.length + 4);
    try {
      m.HEAPU8.set(text, at + 4);
      this.#check(m._cobra_decoder_find_clip(this.#live(), at + 4, at));
      return this.clips[m.HEAPU32[at >> 2]];
    } finally {
      m._free(at);
    }
  }

  /** The frames of one clip (frameCount x V x 3 floats). */
  clipFrames(name, out, options) {
    const c = this.clip(name);
    return this.frames(c.firstFrame, c.frameCount, out, options);
  }

  #check(status) {
    if (status === 0) return;
    const m = this.module;
    throw new CobraError(m.UTF8ToString(m._cobra_status_name(status)), m.UTF8ToString(m._cobra_last_error()));
  }

  #live() {
    if (!this.handle) throw new Error('cobra: this decoder was disposed');
    return this.handle;
  }

  #scratchFor(floats) {
    if (floats > this.#scratchFloats) {
      this.module._free(this.#scratch);
      this.#scratch = this.module._malloc(floats * 4);
      if (!this.#scratch) throw new CobraError('out of memory', `cannot allocate ${floats * 4} bytes`);
      this.#scratchFloats = floats;
    }
    return this.#scratch;
  }

  /** Bits per frame per vertex of the whole stream. */
  get bpfv() {
    return (8 * this.byteLength) / (this.frameCount * this.vertexCount);
  }

  /** The triangles, 3 vertex indices each (a copy made once). */
  get triangles() {
    if (!this.#triangles) {
      const m = this.module, n = this.triangleCount * 3;
      const at = m._malloc(Math.max(n, 1) * 4);
      try {
        this.#check(m._cobra_decoder_triangles(this.#live(), at, n));
        this.#triangles = m.HEAPU32.slice(at >> 2, (at >> 2) + n);
      } finally {
        m._free(at);
      }
    }
    return this.#triangles;
  }

  /**
   * Frames [first, first + count) into out (count x V x 3 floats, xyz interleaved; allocated if not given).
   * maxBases: use only the first K basis vectors of each segment (a cheaper, coarser preview; 0 = all).
   */
  frames(first, count, out, { maxBases = 0 } = {}) {
    const total = count * this.#frameFloats;
    out ??= new Float32Array(total);
    if (out.length < total) throw new RangeError(`cobra: output holds ${out.length} floats, ${total} needed`);
    const m = this.module, handle = this.#live();
    const chunk = Math.max(1, Math.min(count, Math.floor(CHUNK_FLOATS / Math.max(this.#frameFloats, 1))));
    for (let done = 0; done < count; done += chunk) {
      const n = Math.min(chunk, count - done), floats = n * this.#frameFloats;
      const at = this.#scratchFor(floats);
      this.#check(m._cobra_decoder_frames(handle, first + done, n, maxBases, at, floats));
      out.set(m.HEAPF32.subarray(at >> 2, (at >> 2) + floats), done * this.#frameFloats);
    }
    return out;
  }

  /** One frame (V x 3 floats) at O(N_B * V), without decoding any other. */
  frame(index, out, options) {
    return this.frames(index, 1, out, options);
  }

  /** The frames of temporal segment `index`: { firstFrame, frameCount }. */
  segmentRange(index) {
    const ranges = this.#segmentRanges();
    if (!(index >= 0 && index < ranges.length)) throw new RangeError(`cobra: segment ${index} of ${ranges.length}`);
    return { ...ranges[index] };
  }

  /** The temporal segment that holds a frame. */
  segmentOf(frame) {
    if (!(frame >= 0 && frame < this.frameCount)) throw new RangeError(`cobra: frame ${frame} of ${this.frameCount}`);
    const ranges = this.#segmentRanges();
    let lo = 0, hi = ranges.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (ranges[mid].firstFrame <= frame) lo = mid;
      else hi = mid - 1;
    }
    return lo;
  }

  #segmentRanges() {
    if (!this.#segments) {
      this.#segments = [];
      // (cobra_decoder_segment_range: the model's view, which cobra_decoder_segment makes, is not needed here)
      const m = this.module, at = m._malloc(FRAME_RANGE_BYTES);
      try {
        for (let i = 0; i < this.segmentCount; ++i) {
          this.#check(m._cobra_decoder_segment_range(this.#live(), i, at));
          this.#segments.push({ firstFrame: m.HEAPU32[at >> 2], frameCount: m.HEAPU32[(at >> 2) + 1] });
        }
      } finally {
        m._free(at);
      }
    }
    return this.#segments;
  }

  #segmentPointers(index) {
    const m = this.module, at = m._malloc(SEGMENT_BYTES);
    try {
      this.#check(m._cobra_decoder_segment(this.#live(), index, at));
      const u32 = m.HEAPU32, i = at >> 2;
      return { firstFrame: u32[i], frameCount: u32[i + 1], bases: u32[i + 2], basis: u32[i + 3], means: u32[i + 4],
               coefficients: u32[i + 5] };
    } finally {
      m._free(at);
    }
  }

  /**
   * The PCA model of one temporal segment, for evaluating t = B c + m on the GPU: copies of exactly what the decoder
   * evaluates. basis: 3F x N_B column-major (rows x_1..x_F, y_1..y_F, z_1..z_F, scaled by the coefficient step);
   * means: 3F; coefficients: N_B x V row-major, integer-valued. A frame's position of vertex v, axis k, is
   * means[k F + f] + sum over i of basis[i 3F + k F + f] * coefficients[i V + v], summed in order of i.
   * previewColumns[K]: how many leading columns a preview of K basis vectors uses (with vertex clusters, K of each
   * cluster's and its means column).
   */
  segment(index) {
    const s = this.#segmentPointers(index);
    const f32 = this.module.HEAPF32, rows = 3 * s.frameCount;
    const view = (pointer, length) => f32.slice(pointer >> 2, (pointer >> 2) + length);
    return {
      firstFrame: s.firstFrame,
      frameCount: s.frameCount,
      bases: s.bases,
      basis: view(s.basis, rows * s.bases),
      means: view(s.means, rows),
      coefficients: view(s.coefficients, s.bases * this.vertexCount),
      previewColumns: this.#previewColumns(index, s.bases),
    };
  }

  /**
   * The vertex clusters of one temporal segment, each a PCA model of its own over some of the vertices (a segment
   * without clusters has one, of every vertex): copies of exactly what the decoder evaluates, without segment()'s
   * zero columns. Cluster k: vertices, bases (N_k), vertex (the mesh vertex of each of its, ascending; null: vertex j
   * is j), basis 3F x N_k and means 3F as in segment(), coefficients N_k x vertices row-major. Vertex vertex[j]'s
   * position, axis a, frame f: means[a F + f] + sum over i of basis[i 3F + a F + f] * coefficients[i vertices + j],
   * summed in order of i; a preview of K vectors sums the first min(K, N_k).
   */
  clusters(index) {
    const m = this.module, at = m._malloc(CLUSTER_BYTES), count = m._malloc(4);
    try {
      this.#check(m._cobra_decoder_cluster_count(this.#live(), index, count));  // checks the index
      const rows = 3 * this.#segmentRanges()[index].frameCount, clusters = [];
      for (let k = 0, n = m.HEAPU32[count >> 2]; k < n; ++k) {
        this.#check(m._cobra_decoder_cluster(this.#live(), index, k, at));
        const u32 = m.HEAPU32, f32 = m.HEAPF32, i = at >> 2;
        const vertices = u32[i], bases = u32[i + 1], vertex = u32[i + 2];
        const floats = (pointer, length) => f32.slice(pointer >> 2, (pointer >> 2) + length);
        clusters.push({
          vertices, bases,
          vertex: vertex ? u32.slice(vertex >> 2, (vertex >> 2) + vertices) : null,
          basis: floats(u32[i + 3], rows * bases),
          means: floats(u32[i + 4], rows),
          coefficients: floats(u32[i + 5], bases * vertices),
        });
      }
      return clusters;
    } finally {
      m._free(at);
      m._free(count);
    }
  }

  // [K]: the leading columns a preview of K basis vectors evaluates with, as frames(..., K) does ([0]: all of them).
  #previewColumns(index, bases) {
    const m = this.module, at = m._malloc(4), columns = new Uint32Array(bases + 1);
    try {
      columns[0] = bases;
      for (let k = 1; k <= bases; ++k) {
        this.#check(m._cobra_decoder_preview_columns(this.#live(), index, k, at));
        columns[k] = m.HEAPU32[at >> 2];
      }
    } finally {
      m._free(at);
    }
    return columns;
  }

  /** Frees the decoder's memory in the module; the object is unusable afterwards. Calling it twice is harmless. */
  dispose() {
    if (!this.handle) return;
    this.module._cobra_decoder_close(this.handle);
    this.module._free(this.#scratch);
    this.handle = 0;
    this.#scratch = 0;
    this.#scratchFloats = 0;
  }
}

/** Bytes the module's allocator holds for live allocations (for leak checks). */
export function heapInUse(module) {
  return module._cobra_wasm_heap_in_use();
}
