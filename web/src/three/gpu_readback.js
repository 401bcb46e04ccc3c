// Reads back what the GPU path's vertex shader computes: every vertex is drawn as one point into a float render
// target, at pixel (v mod W, v div W), its colour the position COBRA_POSITION_GLSL evaluates with the player's own
// uniforms and textures. For tests and debugging (one readPixels per call: not for every frame).
import {
  BufferAttribute, BufferGeometry, Camera, Color, FloatType, GLSL3, NearestFilter, Points, RGBAFormat, Scene, ShaderMaterial,
  WebGLRenderTarget,
} from 'three';

import { COBRA_POSITION_GLSL } from './gpu_model.js';

const WIDTH = 1024;

/** Positions (V x 3 floats) of the player's current frame as its GPU path evaluates them. */
export function readGpuPositions(renderer, player) {
  const vertices = player.decoder.vertexCount;
  const height = Math.ceil(vertices / WIDTH);
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(new Float32Array(vertices * 3), 3));
  const material = new ShaderMaterial({
    glslVersion: GLSL3,
    uniforms: { ...player.uniforms, cobraTargetSize: { value: [WIDTH, height] } },
    vertexShader: COBRA_POSITION_GLSL + /* glsl */ `
      uniform vec2 cobraTargetSize;
      out vec3 cobraPoint;
      void main() {
        cobraPoint = cobraPosition(gl_VertexID);
        vec2 pixel = vec2(float(gl_VertexID % int(cobraTargetSize.x)), float(gl_VertexID / int(cobraTargetSize.x)));
        gl_Position = vec4((pixel + 0.5) / cobraTargetSize * 2.0 - 1.0, 0.0, 1.0);
        gl_PointSize = 1.0;
      }`,
    fragmentShader: /* glsl */ `
      in vec3 cobraPoint;
      out vec4 cobraColour;
      void main() { cobraColour = vec4(cobraPoint, 1.0); }`,
  });
  const points = new Points(geometry, material);
  points.frustumCulled = false;
  const scene = new Scene();
  scene.add(points);
  const target = new WebGLRenderTarget(WIDTH, height, {
    type: FloatType, format: RGBAFormat, minFilter: NearestFilter, magFilter: NearestFilter, depthBuffer: false,
  });
  const previous = renderer.getRenderTarget();
  const clearColour = renderer.getClearColor(new Color()), clearAlpha = renderer.getClearAlpha();
  try {
    renderer.setRenderTarget(target);
    renderer.setClearColor(0x000000, 0);
    renderer.clear();
    renderer.render(scene, new Camera());
    const pixels = new Float32Array(WIDTH * height * 4);
    renderer.readRenderTargetPixels(target, 0, 0, WIDTH, height, pixels);
    const out = new Float32Array(vertices * 3);
    for (let v = 0; v < vertices; ++v) out.set(pixels.subarray(v * 4, v * 4 + 3), v * 3);
    return out;
  } finally {
    renderer.setRenderTarget(previous);
    renderer.setClearColor(clearColour, clearAlpha);
    target.dispose();
    material.dispose();
    geometry.dispose();
  }
}
