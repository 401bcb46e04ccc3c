#!/usr/bin/env python3
"""A short-clip lever of issue 14 estimated before building it: the connectivity coded in the input's own face
order, so that a mesh whose vertices are numbered by first appearance in its faces sends its vertex order for free.
Each face's corners are coded in order: a corner that is the next new vertex costs nothing but its share of the
face's pattern (which corners are new), an old one its rank in a move-to-front list of the vertices used so far. The
bytes are the zero-order entropy of the patterns plus that of the ranks, against which cobra's CONN section (Draco's
edgebreaker and the vertex map) stands. Usage: COBRA_DATA=../shared/data scripts/input_order_connectivity_estimate.py
[NAME ...] (default fox_walk)"""
import argparse, collections, math, os
from pathlib import Path


def entropy_bits(symbols):
    counts = collections.Counter(symbols)
    total = len(symbols)
    return -sum(c * math.log2(c / total) for c in counts.values())


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("names", nargs="*", default=["fox_walk"])
    args = parser.parse_args()
    data = Path(os.environ.get("COBRA_DATA", Path(__file__).resolve().parent.parent.parent / "shared" / "data"))
    print("| animation | triangles | numbered by first appearance | pattern B | rank B | total B |")
    print("|---|---|---|---|---|---|")
    for name in args.names:
        faces = [[int(t.split("/")[0]) - 1 for t in line.split()[1:]]
                 for line in open(data / name / f"{name}.obj") if line.startswith("f ")]
        next_new, first_appearance, recent, patterns, ranks = 0, True, [], [], []
        for face in faces:
            pattern = 0
            for corner, v in enumerate(face):
                if v == next_new:
                    pattern |= 1 << corner
                    next_new += 1
                elif v > next_new:
                    first_appearance = False
                else:
                    ranks.append(min(recent.index(v), 255))
            for v in face:
                if v in recent:
                    recent.remove(v)
                recent.insert(0, v)
            patterns.append(pattern)
        pattern_bytes, rank_bytes = entropy_bits(patterns) / 8, entropy_bits(ranks) / 8
        print(f"| {name} | {len(faces)} | {'yes' if first_appearance else 'no'} | {pattern_bytes:.0f} | "
              f"{rank_bytes:.0f} | {pattern_bytes + rank_bytes:.0f} |")


if __name__ == "__main__":
    main()
