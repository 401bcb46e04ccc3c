#!/usr/bin/env python3
"""A short-clip lever of issue 14 estimated before building it: the quantised basis coded along time by something
other than COBRA's physical extrapolation. Each basis vector is quantised at Eq. 17-19's step for a given Q (exact
steps, not the power law), and each of its three F-sample blocks is costed at 2 log2(1 + |r|) + 1 bits a residual
(about an adaptive Elias-gamma coder's) under:
  - the best physical extrapolation of order 1-3 per vector (what cobra codes),
  - hierarchical interpolation: first sample, last from first, then midpoints from the ends, linear or cubic,
  - an orthonormal DCT-II per block at the same step (the same error, its coefficients rounded).
Prints bytes per animation. Usage: COBRA_DATA=../shared/data scripts/basis_time_coding_estimate.py [NAME N_B Q ...]
(default: fox_walk 22 0.0011 fox_survey 11 0.002, about their KG 0.3 knobs)"""
import argparse, os
from pathlib import Path

import numpy as np

from direct_coding_estimate import read_pc2


def bits(residuals):
    return float((2 * np.log2(1 + np.abs(np.asarray(residuals, dtype=np.float64))) + 1).sum())


def extrapolated(block, order):
    out = []
    for j, value in enumerate(block):
        past = block[max(0, j - order):j][::-1]
        k = min(j, order)
        prediction = 0 if k == 0 else past[0] if k == 1 else 2 * past[0] - past[1] if k == 2 else \
            3 * past[0] - 3 * past[1] + past[2]
        out.append(value - prediction)
    return out


def interpolated(block, cubic):
    n = len(block)
    known = {0: block[0], n - 1: block[n - 1]}
    out = [block[0], block[n - 1] - block[0]]
    spans = [(0, n - 1)]
    while spans:
        finer = []
        for a, b in spans:
            if b - a < 2:
                continue
            m = (a + b) // 2
            prediction = (known[a] * (b - m) + known[b] * (m - a)) / (b - a)
            left = [k for k in known if k < a]
            right = [k for k in known if k > b]
            if cubic and left and right:
                xs = [max(left), a, b, min(right)]
                prediction = np.polyval(np.polyfit(xs, [known[x] for x in xs], 3), m)
            out.append(block[m] - int(round(prediction)))
            known[m] = block[m]
            finer += [(a, m), (m, b)]
        spans = finer
    return out


def dct_matrix(n):
    k = np.arange(n)
    d = np.sqrt(2 / n) * np.cos(np.pi * (k[:, None] + 0.5) * k[None, :] / n)
    d[:, 0] /= np.sqrt(2)
    return d


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("cases", nargs="*", default=["fox_walk", "22", "0.0011", "fox_survey", "11", "0.002"])
    args = parser.parse_args()
    data = Path(os.environ.get("COBRA_DATA", Path(__file__).resolve().parent.parent.parent / "shared" / "data"))
    print("| animation | N_B | Q | extrapolation | interpolation, linear | interpolation, cubic | DCT |")
    print("|---|---|---|---|---|---|---|")
    for name, n, q in zip(args.cases[0::3], args.cases[1::3], args.cases[2::3]):
        n, q = int(n), float(q)
        positions = read_pc2(data / name / f"{name}.pc2").astype(np.float64)  # F x V x 3
        frames, vertices, _ = positions.shape
        x = positions.transpose(2, 0, 1).reshape(3 * frames, vertices)  # rows axis * F + frame
        x -= x.mean(1, keepdims=True)
        u = np.linalg.svd(x, full_matrices=False)[0][:, :n]
        sums = np.abs(u.T @ x).sum(1)
        steps = q * sums.sum() / ((n + 1) * sums)
        dct = dct_matrix(frames)
        totals = np.zeros(4)
        for i in range(n):
            blocks = np.round(u[:, i] / steps[i]).astype(int).reshape(3, frames)
            totals[0] += min(sum(bits(extrapolated(list(b), o)) for b in blocks) for o in (1, 2, 3))
            totals[1] += sum(bits(interpolated(list(b), False)) for b in blocks)
            totals[2] += sum(bits(interpolated(list(b), True)) for b in blocks)
            totals[3] += bits(np.round((u[:, i] / steps[i]).reshape(3, frames) @ dct))
        print(f"| {name} | {n} | {q} | " + " | ".join(f"{t / 8:.0f}" for t in totals) + " |")


if __name__ == "__main__":
    main()
