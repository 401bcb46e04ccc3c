#!/usr/bin/env python3
"""Issue 14's short-clip lever "direct predictive coding of the frames", estimated before building it: what coding each
frame's positions against the frame before would cost on a shared animation at a KG target, against what cobra's
PCA stream costs there (`cobra_enc --kg K --stats`).

Positions are quantised uniformly with the step that gives the target KG (the RMS error of a uniform quantiser is
step / sqrt(12)); frame 0 is coded as it is, every later frame by one of three predictions, and each is costed at the
zero-order entropy of its integer residuals (all three coordinates in one alphabet), in bits per frame per vertex:
- delta: the frame before;
- delta + neighbours: the frame before plus the rounded mean delta of the neighbours with a lower index (a causal
  spatial prediction of the motion, as a traversal would make);
- second order: 2 x the frame before minus the one before it.
An adaptive coder with contexts would do somewhat better than zero-order entropy, but not by the factor that separates
these from the PCA on fox_walk (8.5 against 5.1 bpfv at KG 0.3).
Usage: COBRA_DATA=../shared/data scripts/direct_coding_estimate.py [--kg 0.3] [NAME ...] (default fox_walk)"""
import argparse, math, os, struct
from pathlib import Path

import numpy as np


def read_pc2(path):
    data = Path(path).read_bytes()
    if data[:12] != b"POINTCACHE2\0":
        raise SystemExit(f"{path}: not a PC2 point cache")
    _, points, _, _, samples = struct.unpack_from("<iiffi", data, 12)
    return np.frombuffer(data, dtype="<f4", count=samples * points * 3, offset=32).reshape(samples, points, 3)


def read_obj_triangles(path):
    triangles = []
    for line in open(path):
        if line.startswith("f "):
            corners = [int(c.split("/")[0]) - 1 for c in line.split()[1:]]
            triangles += [(corners[0], corners[i], corners[i + 1]) for i in range(1, len(corners) - 1)]
    return triangles


def entropy_bits(values):
    _, counts = np.unique(values, return_counts=True)
    p = counts / counts.sum()
    return float(-(p * np.log2(p)).sum() * values.size)


def estimate(data, name, kg):
    A = read_pc2(data / name / f"{name}.pc2").astype(np.float64)
    F, V, _ = A.shape
    spread = np.linalg.norm(A - A.mean(axis=1, keepdims=True))
    step = kg / 100 * spread * math.sqrt(12) / math.sqrt(A.size)
    Q = np.round(A / step).astype(np.int64)
    reached = 100 * np.linalg.norm(A - Q * step) / spread
    earlier = [[] for _ in range(V)]  # neighbours of lower index
    for t in read_obj_triangles(data / name / f"{name}.obj"):
        for a in t:
            for b in t:
                if b < a and b not in earlier[a]:
                    earlier[a].append(b)
    D = Q[1:] - Q[:-1]
    spatial = np.empty_like(D)
    for v in range(V):
        prediction = np.rint(D[:, earlier[v], :].mean(axis=1)).astype(np.int64) if earlier[v] else 0
        spatial[:, v, :] = D[:, v, :] - prediction
    first = entropy_bits(Q[0])
    per = float(F * V)
    print(f"{name}: {F} frames x {V} vertices, step {step:.4g} (KG {reached:.4f})")
    print(f"  delta               {(first + entropy_bits(D)) / per:7.3f} bpfv")
    print(f"  delta + neighbours  {(first + entropy_bits(spatial)) / per:7.3f} bpfv")
    if F > 2:
        second = Q[2:] - 2 * Q[1:-1] + Q[:-2]
        print(f"  second order        {(first + entropy_bits(D[0]) + entropy_bits(second)) / per:7.3f} bpfv")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--kg", type=float, default=0.3)
    parser.add_argument("names", nargs="*", default=["fox_walk"])
    args = parser.parse_args()
    data = Path(os.environ.get("COBRA_DATA", Path(__file__).resolve().parents[1] / ".." / "shared" / "data"))
    if not data.is_dir():
        raise SystemExit(f"direct_coding_estimate: COBRA_DATA={data} is not a directory (the shared animations)")
    for name in args.names:
        estimate(data, name, args.kg)


if __name__ == "__main__":
    main()
