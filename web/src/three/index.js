// cobra for three.js: a loader (CobraLoader), a player with a CPU and a GPU path (CobraPlayer), and what the GPU path
// is made of, for renderers of your own (GpuSegment, COBRA_POSITION_GLSL, readGpuPositions).
export { CobraLoader, cobraGeometry } from './CobraLoader.js';
export { CobraPlayer } from './CobraPlayer.js';
export { COBRA_POSITION_GLSL, GpuSegment, cobraUniforms } from './gpu_model.js';
export { readGpuPositions } from './gpu_readback.js';
