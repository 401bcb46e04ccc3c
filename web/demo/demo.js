// The cobra demo player: open a stream (file picker, drop, URL, or ?src=), play it on the GPU or the CPU path.
// With nothing given it plays example.cobra, the procedural example the build encodes.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

import { CobraLoader, CobraPlayer, readGpuPositions } from '../src/three/index.js';

const $ = (id) => document.getElementById(id);
const canvas = $('view');
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x1d2027);
scene.add(new THREE.HemisphereLight(0xdde6ff, 0x30281e, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 2.2);
sun.position.set(1, 2, 1.5);
scene.add(sun);
const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
const controls = new OrbitControls(camera, canvas);
const material = new THREE.MeshStandardMaterial({ color: 0xd9a066, roughness: 0.55, metalness: 0.05, side: THREE.DoubleSide });
const loader = new CobraLoader();

let player = null;
let streamName = '';
let fps = 0;

function showError(error) {
  console.error(error);
  $('error').textContent = String(error?.message ?? error);
}
window.addEventListener('error', (event) => showError(event.error ?? event.message));
window.addEventListener('unhandledrejection', (event) => showError(event.reason));

function resize() {
  const { clientWidth: w, clientHeight: h } = canvas;
  renderer.setSize(w, h, false);
  camera.aspect = w / Math.max(h, 1);
  // Centre the view in what the panel leaves free.
  const panel = $('panel').getBoundingClientRect();
  camera.setViewOffset(w, h, -(panel.right / 2), 0, w, h);
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);

function frameCamera(geometry) {
  geometry.computeBoundingSphere();
  const { center, radius } = geometry.boundingSphere;
  controls.target.copy(center);
  camera.position.copy(center).add(new THREE.Vector3(0.5, 0.45, 1.6).normalize().multiplyScalar(radius * 3.4));
  camera.near = radius / 100;
  camera.far = radius * 100;
  camera.updateProjectionMatrix();
  controls.update();
}

/** Opens a stream from a URL, an ArrayBuffer or a File, replacing the one playing. */
async function load(source, name) {
  $('error').textContent = '';
  const bytes = source instanceof ArrayBuffer ? source
    : source instanceof Blob ? await source.arrayBuffer()
    : await (await fetch(source).then((r) => {
      if (!r.ok) throw new Error(`cannot fetch ${source}: HTTP ${r.status}`);
      return r;
    })).arrayBuffer();
  const geometry = await loader.parse(bytes);
  if (player) {
    scene.remove(player.mesh);
    player.dispose();
    player.geometry.dispose();
    player.decoder.dispose();
  }
  const mode = document.querySelector('input[name=mode]:checked').value;
  player = new CobraPlayer(geometry, material, { mode });
  scene.add(player.mesh);
  streamName = name ?? String(source);
  frameCamera(geometry);
  const d = player.decoder;
  $('frame').max = String(d.frameCount - 1);
  $('bases').max = String(d.basisCount);
  $('bases').value = String(d.basisCount);
  $('play').textContent = 'Pause';
  const clips = $('clip');
  clips.replaceChildren(new Option('all frames', ''), ...d.clips.map((c, i) => new Option(
    `${c.name || `clip ${i}`} (${c.frameCount} frames${c.frameRate ? `, ${c.frameRate} fps` : ''})`, String(i))));
  $('clip-row').hidden = d.clips.length === 0;
  updatePanel();
  return player;
}

function updatePanel() {
  if (!player) return;
  const d = player.decoder;
  $('frame').value = String(player.frame);
  $('frame-label').textContent = `${player.frame + 1} / ${d.frameCount}` + (player.clip ? ` (${player.clip.name})` : '');
  const k = player.maxBases || d.basisCount;
  $('bases-label').textContent = `${k} of ${d.basisCount}`;
  const decode = player.mode === 'gpu' ? 'none (vertex shader)' : `${player.lastDecodeMilliseconds.toFixed(2)} ms`;
  const rows = [
    ['stream', streamName.split('/').pop()], ['frames', d.frameCount], ['vertices', d.vertexCount.toLocaleString()],
    ['triangles', d.triangleCount.toLocaleString()], ['N_B', `${d.basisCount} (${d.segmentCount} segment${d.segmentCount > 1 ? 's' : ''})`],
    ['bytes', d.byteLength.toLocaleString()], ['bpfv', d.bpfv.toFixed(3)], ['CPU decode / frame', decode],
    ['frames / s', fps.toFixed(1)],
  ];
  $('stats').replaceChildren(...rows.flatMap(([k, v]) => {
    const dt = document.createElement('dt'), dd = document.createElement('dd');
    dt.textContent = k;
    dd.textContent = String(v);
    return [dt, dd];
  }));
}

$('file').addEventListener('change', (e) => {
  const file = e.target.files[0];
  if (file) load(file, file.name).catch(showError);
});
$('url-form').addEventListener('submit', (e) => {
  e.preventDefault();
  const url = $('url').value.trim();
  if (url) load(url).catch(showError);
});
window.addEventListener('dragover', (e) => {
  e.preventDefault();
  document.body.classList.add('dragging');
});
window.addEventListener('dragleave', () => document.body.classList.remove('dragging'));
window.addEventListener('drop', (e) => {
  e.preventDefault();
  document.body.classList.remove('dragging');
  const file = e.dataTransfer.files[0];
  if (file) load(file, file.name).catch(showError);
});
$('play').addEventListener('click', () => {
  if (!player) return;
  if (player.playing) player.pause();
  else player.play();
  $('play').textContent = player.playing ? 'Pause' : 'Play';
});
$('clip').addEventListener('change', (e) => {
  if (!player) return;
  player.playClip(e.target.value === '' ? null : e.target.value);
  $('play').textContent = 'Pause';
  updatePanel();
});
$('frame').addEventListener('input', (e) => {
  if (!player) return;
  player.pause();
  $('play').textContent = 'Play';
  player.setFrame(Number(e.target.value));
  updatePanel();
});
$('bases').addEventListener('input', (e) => {
  if (!player) return;
  const k = Number(e.target.value);
  player.maxBases = k >= player.decoder.basisCount ? 0 : k;
  updatePanel();
});
for (const radio of document.querySelectorAll('input[name=mode]'))
  radio.addEventListener('change', (e) => {
    if (player) player.mode = e.target.value;
    updatePanel();
  });

const clock = new THREE.Clock();
let rendered = 0, since = performance.now();
renderer.setAnimationLoop(() => {
  const dt = clock.getDelta();
  if (player) player.update(dt);
  controls.update();
  renderer.render(scene, camera);
  ++rendered;
  const now = performance.now();
  if (now - since >= 500) {
    fps = (rendered * 1000) / (now - since);
    rendered = 0;
    since = now;
    updatePanel();
  }
});
resize();

const source = new URLSearchParams(location.search).get('src') ?? 'example.cobra';
// For scripted use (the browser test): the player, the renderer and a way to read the GPU path's positions back.
window.cobraDemo = {
  THREE, scene, camera, renderer, load,
  get player() {
    return player;
  },
  readGpuPositions: () => readGpuPositions(renderer, player),
  ready: load(source).catch((error) => {
    showError(error);
    throw error;
  }),
};
