// cobra in JavaScript: the WebAssembly decoder. The three.js loader and player are in 'cobra-decoder/three'.
export { CobraDecoder, CobraError, DEFAULT_FRAME_RATE, heapInUse, loadCobra } from './decoder.js';
