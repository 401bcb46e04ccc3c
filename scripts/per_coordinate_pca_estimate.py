#!/usr/bin/env python3
"""A short-clip lever of issue 14 estimated before building it: a PCA over each coordinate's F-long trajectory (one
basis shared by x, y and z, 3V samples of F values) against cobra's trajectory PCA (V samples of 3F values).

For each residual energy (a fraction of the trajectory PCA's total variance) it prints the fewest basis vectors each
layout needs to stay under it, and what those cost in parameters: coefficients plus basis samples, N (V + 3F) for the
trajectory PCA, M (3V + F) per coordinate. Both are centred by their own means. A layout that needs more parameters
at every energy would code larger at any rate.
Usage: COBRA_DATA=../shared/data scripts/per_coordinate_pca_estimate.py [NAME ...] (default fox_walk)"""
import argparse, os
from pathlib import Path

import numpy as np

from direct_coding_estimate import read_pc2


def fewest_vectors(energies, limit):
    """The smallest k whose discarded energies (k onwards) sum to at most `limit`."""
    tail = np.concatenate([np.cumsum(energies[::-1])[::-1], [0.0]])
    return int(np.argmax(tail <= limit))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("names", nargs="*", default=["fox_walk"])
    args = parser.parse_args()
    data = Path(os.environ.get("COBRA_DATA", Path(__file__).resolve().parent.parent.parent / "shared" / "data"))
    print("| animation | residual energy | trajectory N | parameters | per coordinate M | parameters | ratio |")
    print("|---|---|---|---|---|---|---|")
    for name in args.names:
        positions = read_pc2(data / name / f"{name}.pc2").astype(np.float64)  # F x V x 3
        frames, vertices, _ = positions.shape
        trajectories = positions.transpose(1, 2, 0).reshape(vertices, 3 * frames)
        per_coordinate = positions.transpose(1, 2, 0).reshape(3 * vertices, frames)
        trajectory_energy = np.linalg.svd(trajectories - trajectories.mean(0), compute_uv=False) ** 2
        coordinate_energy = np.linalg.svd(per_coordinate - per_coordinate.mean(0), compute_uv=False) ** 2
        total = trajectory_energy.sum()
        for fraction in (1e-3, 1e-4, 1e-5, 1e-6):
            n = fewest_vectors(trajectory_energy, fraction * total)
            m = fewest_vectors(coordinate_energy, fraction * total)
            n_cost, m_cost = n * (vertices + 3 * frames), m * (3 * vertices + frames)
            print(f"| {name} | {fraction:g} | {n} | {n_cost} | {m} | {m_cost} | {m_cost / n_cost:.2f} |")


if __name__ == "__main__":
    main()
