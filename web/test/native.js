// The native side of the web tests and benchmarks: cobra's command-line tools from the CMake build (COBRA_BUILD,
// default ../build), the shared animations (COBRA_DATA, default ../../shared/data), and point-cache reading.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const webRoot = resolve(fileURLToPath(new URL('..', import.meta.url)));
export const repoRoot = resolve(webRoot, '..');
export const buildDir = resolve(process.env.COBRA_BUILD ?? join(repoRoot, 'build'));
export const dataDir = resolve(process.env.COBRA_DATA ?? join(repoRoot, '..', 'shared', 'data'));

export function tool(name) {
  for (const folder of ['tools', 'tests', 'bench']) {
    const path = join(buildDir, folder, name);
    if (existsSync(path)) return path;
  }
  throw new Error(`${name} not found under ${buildDir}: build cobra first (scripts/build.sh) or set COBRA_BUILD`);
}

export function run(name, args) {
  return execFileSync(tool(name), args, { stdio: ['ignore', 'pipe', 'pipe'] });
}

/** A scratch folder removed by the returned function. */
export function scratch() {
  const dir = mkdtempSync(join(tmpdir(), 'cobra-web-'));
  return { dir, remove: () => rmSync(dir, { recursive: true, force: true }) };
}

/** A shared animation's .pc2 and .obj, or null when COBRA_DATA does not hold it (say so in the test). */
export function dataset(name) {
  const base = join(dataDir, name, name);
  return existsSync(`${base}.pc2`) ? { pc2: `${base}.pc2`, obj: `${base}.obj` } : null;
}

/** The frames of a PC2 file: { frames, vertices, positions: Float32Array }. */
export function readPc2(path) {
  const bytes = readFileSync(path);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (bytes.subarray(0, 11).toString('latin1') !== 'POINTCACHE2') throw new Error(`${path}: not a PC2 file`);
  const vertices = view.getInt32(16, true), frames = view.getInt32(28, true);
  const positions = new Float32Array(bytes.buffer.slice(bytes.byteOffset + 32, bytes.byteOffset + 32 + frames * vertices * 12));
  return { frames, vertices, positions };
}

/** Triangles of an OBJ (f lines, 1-based) as a flat array of 0-based indices. */
export function readObjTriangles(path) {
  const out = [];
  for (const line of readFileSync(path, 'latin1').split('\n')) {
    if (!line.startsWith('f ')) continue;
    for (const corner of line.slice(2).trim().split(/\s+/)) out.push(parseInt(corner, 10) - 1);
  }
  return Uint32Array.from(out);
}

/** Encodes a PC2 + OBJ with cobra_enc into `stream`, with extra options. */
export function encode(animation, stream, options = []) {
  run('cobra_enc', [animation.pc2, '--mesh', animation.obj, '-o', stream, '-f', '-q', ...options]);
}

/** The procedural example (cobra_example) as a PC2 + OBJ in `dir`. */
export function proceduralExample(dir) {
  run('cobra_example', ['-o', join(dir, 'example'), '-f']);
  return { pc2: join(dir, 'example.pc2'), obj: join(dir, 'example.obj') };
}
