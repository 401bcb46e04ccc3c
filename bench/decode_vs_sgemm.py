#!/usr/bin/env python3
"""Full decode (open + every frame into a caller's buffer) against OpenBLAS sgemm of the same shapes, in one run.

sgemm here is numpy's float32 matmul (OpenBLAS), per vertex cluster of each segment (3 F_s x N_k) . (N_k x V_k) into
a preallocated output: the bare arithmetic of t = B c, with no entropy decoding. Both sides use every core (OpenBLAS's own threads; the
decoder opened and run with threads=0). Streams: chickenCrossing and pjump at --kg 0.1 from COBRA_DATA, and the
scaling bench's 1000 x 35k clip (pdance x5 side by side, 37 frames apart, looped back and forth; cobra_scaling_bench
builds the same).

Run after `pip install ./python` (or with COBRA_LIBRARY=build/src/libcobra.so PYTHONPATH=python):
    COBRA_DATA=../shared/data python3 bench/decode_vs_sgemm.py [--repeats 5] [--skip-large]
Prints a Markdown table; times are the best of the repeats.
"""
import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

import cobra


def read_obj_triangles(path):
    triangles = []
    with open(path) as f:
        for line in f:
            if line.startswith("f "):
                corners = [int(c.split("/")[0]) - 1 for c in line.split()[1:]]
                triangles += [(corners[0], corners[k], corners[k + 1]) for k in range(1, len(corners) - 1)]
    return np.array(triangles, dtype=np.uint32)


def shared_clip(data, name):
    base = Path(data) / name / name
    return cobra.read_pc2(f"{base}.pc2"), read_obj_triangles(f"{base}.obj")


def tiled_clip(data, name, frames, copies):
    """As cobra_scaling_bench's tiled_clip: copies side by side (1.1 x the x extent apart), each 37 frames later."""
    positions, triangles = shared_clip(data, name)
    order = list(range(len(positions))) + list(range(len(positions) - 2, 0, -1))
    spacing = np.float32(1.1) * (positions[..., 0].max() - positions[..., 0].min())
    tiles, faces = [], []
    for c in range(copies):
        picked = positions[[order[(f + 37 * c) % len(order)] for f in range(frames)]].copy()
        picked[..., 0] += spacing * np.float32(c)
        tiles.append(picked)
        faces.append(triangles + c * positions.shape[1])
    return np.concatenate(tiles, axis=1), np.concatenate(faces)


def best_of(repeats, run):
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        best = min(best, time.perf_counter() - start)
    return best


def measure(name, stream, repeats):
    decoder = cobra.Decoder(stream, threads=0)
    frames, vertices = len(decoder), decoder.vertex_count
    out = np.empty((frames, vertices, 3), dtype=np.float32)
    decoder.frames(0, frames, out=out)  # touches the output once, as a caller's reused buffer would be

    def full_decode():
        with cobra.Decoder(stream, threads=0) as d:
            d.frames(0, frames, out=out)

    open_s = best_of(repeats, lambda: cobra.Decoder(stream, threads=0).close())
    full_s = best_of(repeats, full_decode)
    rng = np.random.default_rng(1)
    segments = decoder.segments
    # One product per vertex cluster of each segment: (3 F_s x N_k) . (N_k x V_k), the arithmetic the decoder does.
    shapes = [(3 * s.frames, c.bases, c.vertices) for i, s in enumerate(segments) for c in decoder.clusters(i)]
    products = [(rng.standard_normal((rows, bases), dtype=np.float32),
                 rng.standard_normal((bases, columns), dtype=np.float32),
                 np.empty((rows, columns), dtype=np.float32)) for rows, bases, columns in shapes]
    for a, b, c in products:
        np.matmul(a, b, out=c)

    def sgemm():
        for a, b, c in products:
            np.matmul(a, b, out=c)

    sgemm_s = best_of(repeats, sgemm)
    coefficients = sum(bases * columns for _, bases, columns in shapes)
    per_segment = [decoder.clusters(i) for i in range(len(segments))]
    return {"name": name, "frames": frames, "vertices": vertices, "segments": len(segments),
            "bases": "/".join(f"{sum(c.bases for c in cs)} in {len(cs)}" for cs in per_segment), "bytes": len(stream),
            "open": open_s, "full": full_s, "sgemm": sgemm_s, "coefficients": coefficients}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--skip-large", action="store_true", help="leave out the 1000 x 35k clip")
    args = parser.parse_args()
    data = os.environ.get("COBRA_DATA", str(Path(__file__).resolve().parents[1] / ".." / "shared" / "data"))
    if not Path(data).is_dir():
        raise SystemExit(f"decode_vs_sgemm: COBRA_DATA={data} is not a directory (the shared animations)")
    clips = [(name, lambda name=name: shared_clip(data, name)) for name in ("chickenCrossing", "pjump")]
    if not args.skip_large:
        clips.append(("pdance x5 tiled, 1000 frames", lambda: tiled_clip(data, "pdance", 1000, 5)))
    rows = []
    for name, make in clips:
        positions, triangles = make()
        stream = cobra.encode(positions, triangles, kg=0.1)
        rows.append(measure(name, stream, args.repeats))
        print(f"{name}: done", file=sys.stderr)
    print(f"{os.cpu_count()} cores; numpy {np.__version__}; best of {args.repeats}\n")
    print("| stream | F × V | N_B in clusters, per segment | open ms | M coefficients/s | full decode ms | sgemm ms | "
          "decode rate / sgemm rate |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['name']} | {r['frames']} × {r['vertices']:,} | {r['bases']} | {1e3 * r['open']:.1f} | "
              f"{r['coefficients'] / r['open'] / 1e6:.1f} | {1e3 * r['full']:.1f} | {1e3 * r['sgemm']:.1f} | "
              f"{r['sgemm'] / r['full']:.2f} |")


if __name__ == "__main__":
    main()
