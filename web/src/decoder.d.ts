/** The Emscripten module holding the WebAssembly decoder (from loadCobra()). */
export interface CobraModule {
  readonly HEAPU8: Uint8Array;
}

export interface LoadOptions {
  /** Where cobra_decoder.wasm is (default: dist/ beside the package). */
  wasmUrl?: string | URL;
  /** The .wasm bytes themselves, instead of fetching them. */
  wasmBinary?: ArrayBuffer | Uint8Array;
}

export interface OpenOptions extends LoadOptions {
  /** A module loadCobra() already gave. */
  module?: CobraModule | Promise<CobraModule>;
}

export interface FrameOptions {
  /** Use only the first K basis vectors of each segment: a cheaper, coarser preview (0 = all). */
  maxBases?: number;
}

/** The PCA model of one temporal segment: position = means + sum_i basis * coefficients, in order of i. */
export interface CobraSegment {
  firstFrame: number;
  frameCount: number;
  bases: number;
  /** 3F x N_B, column-major (rows x_1..x_F, y_1..y_F, z_1..z_F), scaled by the coefficient step. */
  basis: Float32Array;
  /** 3F. */
  means: Float32Array;
  /** N_B x V, row-major, integer-valued. */
  coefficients: Float32Array;
  /** [K]: the leading columns a preview of K basis vectors evaluates with (with vertex clusters: each cluster's means
   * column and its first K vectors); [0]: all of them. */
  previewColumns: Uint32Array;
}

/** One vertex cluster of a temporal segment: a PCA model of its own over some of the mesh's vertices. */
export interface CobraCluster {
  vertices: number;
  bases: number;
  /** The mesh vertex of each of the cluster's, ascending; null: vertex j is j (a segment without clusters). */
  vertex: Uint32Array | null;
  /** 3F x bases, as CobraSegment's. */
  basis: Float32Array;
  /** 3F. */
  means: Float32Array;
  /** bases x vertices (the cluster's), row-major, integer-valued. */
  coefficients: Float32Array;
}

/** A named run of frames. */
export interface CobraClip {
  readonly name: string;
  readonly firstFrame: number;
  readonly frameCount: number;
  /** Frames per second, 0 when unknown. */
  readonly frameRate: number;
}

export type StreamSource = ArrayBuffer | ArrayBufferView | Response | PromiseLike<ArrayBuffer | ArrayBufferView | Response>;

/** Frame rate used when a stream records none (PC2 caches carry none). */
export const DEFAULT_FRAME_RATE: number;

/** A failing library call, with the library's message and its category (status name, e.g. "corrupt stream"). */
export class CobraError extends Error {
  readonly category: string;
  readonly detail: string;
}

export function loadCobra(options?: LoadOptions): Promise<CobraModule>;

export class CobraDecoder {
  static open(source: StreamSource, options?: OpenOptions): Promise<CobraDecoder>;
  constructor(module: CobraModule, bytes: Uint8Array);

  readonly module: CobraModule;
  readonly byteLength: number;
  readonly frameCount: number;
  readonly vertexCount: number;
  readonly triangleCount: number;
  /** The largest N_B of any segment. */
  readonly basisCount: number;
  readonly segmentCount: number;
  /** Frames per second: the first clip's that says, else DEFAULT_FRAME_RATE. */
  readonly frameRate: number;
  /** The clip table (empty when the stream has none). */
  readonly clips: readonly CobraClip[];
  /** Point-cache metadata carried through (PC2 start frame and sample rate). */
  readonly startFrame: number;
  readonly sampleRate: number;
  readonly bpfv: number;
  /** 3 vertex indices per triangle. */
  readonly triangles: Uint32Array;

  /** One frame, V x 3 floats (xyz interleaved), into out (allocated if not given). */
  frame(index: number, out?: Float32Array, options?: FrameOptions): Float32Array;
  /** Frames [first, first + count), count x V x 3 floats. */
  frames(first: number, count: number, out?: Float32Array, options?: FrameOptions): Float32Array;
  /** The clip called `name` (or of index `name`); throws CobraError if there is none. */
  clip(name: string | number): CobraClip;
  /** The frames of one clip. */
  clipFrames(name: string | number, out?: Float32Array, options?: FrameOptions): Float32Array;
  /** A static per-vertex attribute if the stream carries it, else null. */
  attribute(name: 'uv' | 'color' | 'normal', set?: number): Float32Array | null;
  segment(index: number): CobraSegment;
  /** The segment's vertex clusters (one of every vertex when it has none), without segment()'s zero columns. */
  clusters(index: number): CobraCluster[];
  segmentOf(frame: number): number;
  /** The frames of segment `index`. */
  segmentRange(index: number): { firstFrame: number; frameCount: number };
  /** Frees the decoder's memory in the module. */
  dispose(): void;
}

/** Bytes the module's allocator holds for live allocations. */
export function heapInUse(module: CobraModule): number;
