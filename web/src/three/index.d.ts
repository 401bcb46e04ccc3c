import type { BufferGeometry, Loader, LoadingManager, Material, Mesh, Texture, WebGLRenderer } from 'three';

import type { CobraClip, CobraDecoder } from '../decoder.js';

/** The geometry of an open stream: frame 0, the triangles, and the decoder in userData.cobra. */
export function cobraGeometry(decoder: CobraDecoder): BufferGeometry;

export class CobraLoader extends Loader<BufferGeometry> {
  constructor(manager?: LoadingManager);
  setWasmUrl(url: string | URL): this;
  parse(buffer: ArrayBuffer | ArrayBufferView): Promise<BufferGeometry>;
}

export type CobraPlayMode = 'cpu' | 'gpu';

export interface CobraPlayerOptions {
  /** 'gpu' (default): the vertex shader evaluates the PCA model; 'cpu': frames decoded in WebAssembly. */
  mode?: CobraPlayMode;
  loop?: boolean;
  frameRate?: number;
}

export class CobraPlayer {
  constructor(geometry: BufferGeometry, material: Material, options?: CobraPlayerOptions);
  readonly decoder: CobraDecoder;
  readonly geometry: BufferGeometry;
  readonly mesh: Mesh;
  readonly frameCount: number;
  readonly uniforms: CobraUniforms;
  mode: CobraPlayMode;
  /** 0 = every basis vector; K > 0 = a preview from the first K. */
  maxBases: number;
  loop: boolean;
  frameRate: number;
  readonly playing: boolean;
  /** The clip playing (null: the whole stream). */
  readonly clip: CobraClip | null;
  /** Loops one clip (name or index) at its frame rate; null plays the whole stream. */
  playClip(name: string | number | null): void;
  readonly frame: number;
  readonly time: number;
  /** CPU path: milliseconds the last frame's decode took. */
  readonly lastDecodeMilliseconds: number;
  play(): void;
  pause(): void;
  setFrame(index: number): void;
  update(seconds: number): void;
  gpuSegment(index: number): GpuSegment;
  dispose(): void;
}

export interface CobraUniforms {
  cobraCoefficients: { value: Texture | null };
  cobraBasis: { value: Texture | null };
  cobraFrame: { value: number };
  cobraStride: { value: number };
  cobraMaxBases: { value: number };
  cobraCoefficientWidth: { value: number };
}

/** GLSL ES 3.0 declaring the uniforms above and `vec3 cobraPosition(int vertex)`. */
export const COBRA_POSITION_GLSL: string;
export function cobraUniforms(): CobraUniforms;

/** Segment `index`'s models (one per vertex cluster) as textures: a vertex's texels hold its own cluster's
 * coefficients only. */
export class GpuSegment {
  constructor(decoder: CobraDecoder, index: number);
  readonly firstFrame: number;
  readonly frameCount: number;
  readonly clusterCount: number;
  /** Texels per vertex in `coefficients`: its cluster's place in `basis` and N_k, then its coefficients. */
  readonly stride: number;
  readonly coefficients: Texture;
  readonly basis: Texture;
  bind(uniforms: CobraUniforms, frame: number, maxBases: number): void;
  dispose(): void;
}

/** The player's current frame as its GPU path evaluates it, read back (V x 3 floats). */
export function readGpuPositions(renderer: WebGLRenderer, player: CobraPlayer): Float32Array;
