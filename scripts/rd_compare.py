#!/usr/bin/env python3
"""Rate change between two cobra_rd_bench CSVs, point by point: for each (animation, KG target) of the cobra codec,
the stream bytes of NEW against OLD, then the mean change and how many points moved by at most --within percent.
Usage: scripts/rd_compare.py OLD.csv NEW.csv [--within 0.5] (OLD can come from `git show REV:docs/results/rd_results.csv`)"""
import argparse, csv, statistics


def cobra_points(path):
    return {(r["animation"], r["setting"]): r for r in csv.DictReader(open(path)) if r["codec"] == "cobra"}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--within", type=float, default=0.5, help="percent (default 0.5)")
    args = parser.parse_args()
    old, new = cobra_points(args.old), cobra_points(args.new)
    changes = []
    for key in sorted(old.keys() & new.keys()):
        before, after = float(old[key]["bytes"]), float(new[key]["bytes"])
        change = 100 * (after - before) / before
        changes.append(change)
        print(f"{key[0]:22s} {key[1]:8s} {int(before):9d} -> {int(after):9d} B  {change:+.3f}%  "
              f"KG {float(old[key]['kg']):.4f} -> {float(new[key]['kg']):.4f}")
    if not changes:
        raise SystemExit("rd_compare: the two CSVs share no cobra points")
    inside = sum(abs(c) <= args.within for c in changes)
    print(f"{len(changes)} points: mean {statistics.mean(changes):+.3f}% bytes, {inside} within {args.within}%")


if __name__ == "__main__":
    main()
