// A three.js loader for cobra streams, in the style of DRACOLoader: load(url) yields a BufferGeometry holding frame 0,
// the triangles and, in userData.cobra, the open CobraDecoder that a CobraPlayer animates it with.
import { BufferAttribute, BufferGeometry, DynamicDrawUsage, FileLoader, Loader } from 'three';

import { CobraDecoder } from '../decoder.js';

/**
 * The geometry of an open stream: frame 0 in a dynamic position attribute, the triangles as its index, and the
 * stream's texture coordinates ('uv', 'uv1', ...) and colours when it has them.
 */
export function cobraGeometry(decoder) {
  const geometry = new BufferGeometry();
  const positions = new BufferAttribute(decoder.frame(0), 3);
  positions.setUsage(DynamicDrawUsage);
  geometry.setAttribute('position', positions);
  for (let set = 0; ; ++set) {
    const uv = decoder.attribute('uv', set);
    if (!uv) break;
    geometry.setAttribute(set === 0 ? 'uv' : `uv${set}`, new BufferAttribute(uv, 2));
  }
  const colors = decoder.attribute('color');
  if (colors) geometry.setAttribute('color', new BufferAttribute(colors, 4));
  geometry.setIndex(new BufferAttribute(decoder.triangles, 1));
  geometry.computeVertexNormals();
  geometry.userData.cobra = decoder;
  return geometry;
}

export class CobraLoader extends Loader {
  constructor(manager) {
    super(manager);
    this.wasmUrl = undefined;
  }

  /** Where cobra_decoder.wasm is served (default: dist/ beside this package). */
  setWasmUrl(url) {
    this.wasmUrl = url;
    return this;
  }

  load(url, onLoad, onProgress, onError) {
    const loader = new FileLoader(this.manager);
    loader.setPath(this.path);
    loader.setResponseType('arraybuffer');
    loader.setRequestHeader(this.requestHeader);
    loader.setWithCredentials(this.withCredentials);
    loader.load(
      url,
      (buffer) => this.parse(buffer).then(onLoad, (error) => {
        if (onError) onError(error);
        else console.error(error);
        this.manager.itemError(url);
      }),
      onProgress,
      onError,
    );
  }

  /** Decodes stream bytes (ArrayBuffer or typed array) into a geometry. */
  async parse(buffer) {
    return cobraGeometry(await CobraDecoder.open(buffer, { wasmUrl: this.wasmUrl }));
  }
}
