#!/usr/bin/env python3
"""Rate-distortion report from cobra_rd_bench's CSV: one PNG per animation (bpfv against KG, log scales) and a
markdown table: for each animation and KG target, the bpfv of every codec at equal or lower KG, and cobra's ratio to
the best peer. Usage: scripts/rd_report.py rd_results.csv docs/results"""
import csv, math, os, statistics, sys
from collections import defaultdict

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

TARGETS = [1.0, 0.5, 0.3, 0.1, 0.05]
# Per-frame codecs a user would pick instead (the ratio is taken to the best of these).
PEERS = ["draco_per_frame", "draco_connectivity_once", "meshopt_per_frame", "meshopt_deltas"]


def main(path, out_dir):
    rows = list(csv.DictReader(open(path)))
    os.makedirs(out_dir, exist_ok=True)
    points = defaultdict(lambda: defaultdict(list))  # animation -> codec -> [(kg, bpfv, row)]
    frames = {}
    for r in rows:
        points[r["animation"]][r["codec"]].append((float(r["kg"]), float(r["bpfv"]), r))
        frames[r["animation"]] = int(r["frames"])

    def rate_at(curve, target):
        """Lowest bpfv among points with KG <= target (cobra's own point for that target when it is cobra)."""
        ok = [bpfv for kg, bpfv, _ in curve if kg <= target + 1e-12]
        return min(ok) if ok else math.nan

    lines = ["| animation | F | KG target | cobra | cobra, float32 basis | " + " | ".join(PEERS) + " | best peer / cobra |",
             "|---|---|---|---|---|" + "---|" * len(PEERS) + "---|"]
    ratios = defaultdict(list)
    for name in sorted(points):
        codecs = points[name]
        fig, ax = plt.subplots(figsize=(6, 4.2))
        for codec, curve in sorted(codecs.items()):
            curve = sorted(curve)
            ax.plot([bpfv for _, bpfv, _ in curve], [kg for kg, _, _ in curve], marker="o", ms=3,
                    lw=2.2 if codec == "cobra" else 1, label=codec)
        ax.set_xscale("log"); ax.set_yscale("log")
        ax.set_xlabel("bits per frame per vertex"); ax.set_ylabel("KG error")
        ax.set_title(f"{name} (F={frames[name]})"); ax.grid(True, which="both", alpha=0.3); ax.legend(fontsize=7)
        fig.tight_layout(); fig.savefig(os.path.join(out_dir, f"rd_{name}.png"), dpi=110); plt.close(fig)
        for target in TARGETS:
            cobra = rate_at(codecs.get("cobra", []), target)
            peers = [rate_at(codecs.get(p, []), target) for p in PEERS]
            finite = [p for p in peers if not math.isnan(p)]
            best = min(finite) if finite else math.nan
            ratio = best / cobra if cobra and not math.isnan(best) else math.nan
            if not math.isnan(ratio):
                ratios[target].append((name, ratio))
            cell = lambda v: "–" if math.isnan(v) else f"{v:.3f}"
            float_basis = rate_at(codecs.get("cobra_float_basis", []), target)
            lines.append(f"| {name} | {frames[name]} | {target} | {cell(cobra)} | {cell(float_basis)} | "
                         + " | ".join(cell(p) for p in peers)
                         + f" | {'–' if math.isnan(ratio) else f'{ratio:.1f}×'} |")
    lines.append("")
    for target in (0.3, 0.1):
        if ratios[target]:
            values = [r for _, r in ratios[target]]
            lines.append(f"Median over animations of (best peer bpfv / cobra bpfv) at KG {target}: "
                         f"{statistics.median(values):.1f}× (min {min(values):.1f}×, "
                         f"{min(ratios[target], key=lambda x: x[1])[0]}).")
    table = "\n".join(lines) + "\n"
    open(os.path.join(out_dir, "rd_table.md"), "w").write(table)
    print(table)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else "docs/results")
