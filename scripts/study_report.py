#!/usr/bin/env python3
"""Report of cobra_study's CSVs: Table 1 against the paper's, the tripling experiment (a PNG per data set and the
balance figure per quantisation), the stream shares at KG 0.3 (stacked bars) and the headline reductions.
Usage: scripts/study_report.py STUDY_DIR docs/results/study"""
import csv, math, os, statistics, sys
from collections import defaultdict

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

PREDICTORS = ["lpc1", "lpc2", "lpc3", "lpc4", "cob1", "cob2", "cob3", "cob4"]
SHARED_LPC = ["slpc1", "slpc2", "slpc3", "slpc4"]  # one set of LPC weights for all basis vectors
# The paper's Table 1 (Vasa & Skala 2009) for the data sets we share: (dataset, N_B) -> (KG, eight entropies).
PAPER_TABLE1 = {
    ("pjump", 50): (0.78, [9.22, 8.46, 8.21, 8.22, 9.11, 8.14, 7.96, 8.30]),
    ("pjump", 25): (1.42, [9.12, 8.18, 7.69, 7.66, 9.01, 7.82, 7.41, 7.59]),
    ("chickenCrossing", 50): (0.48, [9.87, 9.90, 9.87, 9.87, 9.10, 8.11, 8.21, 8.70]),
    ("chickenCrossing", 25): (2.36, [9.38, 9.30, 9.29, 9.30, 8.86, 7.77, 7.83, 8.32]),
    ("pcow", 50): (0.66, [10.77, 10.59, 10.57, 10.57, 10.69, 10.45, 10.62, 11.09]),
    ("pcow", 25): (1.42, [11.06, 10.75, 10.66, 10.66, 11.00, 10.55, 10.56, 10.90]),
    ("pdance", 50): (0.36, [10.08, 10.07, 10.06, 10.07, 9.93, 9.61, 9.84, 10.43]),
    ("pdance", 25): (0.76, [10.22, 9.60, 9.47, 9.48, 10.14, 9.43, 9.41, 9.89]),
}


def table1(rows, out):
    columns = PREDICTORS + SHARED_LPC
    lines = ["| data set | N_B | basis error / reference | KG | " + " | ".join(p.upper() for p in columns) +
             " | best of LPC, Cob | Cob vs LPC | Cob vs sLPC |", "|---" * (len(columns) + 7) + "|"]
    wins = shared_wins = total = 0
    for r in rows:
        e = [float(r[p]) for p in columns]
        best = PREDICTORS[e.index(min(e[:8]))].upper()
        gain = min(e[:4]) - min(e[4:8])
        shared_gain = min(e[8:12]) - min(e[4:8])
        wins += gain > 0
        shared_wins += shared_gain > 0
        total += 1
        lines.append(f"| {r['dataset']} | {r['bases']} | {float(r['basis_share']):g} | {float(r['kg']):.3f} | " +
                     " | ".join(f"{v:.2f}" for v in e) + f" | {best} | {gain:+.2f} | {shared_gain:+.2f} |")
    lines += ["", f"The best physical predictor beats the best LPC with weights per basis vector in {wins} of {total} rows, "
              f"and the best LPC with one set of weights for all vectors in {shared_wins} of {total}.", "",
              "The paper's Table 1 for the same data sets (its KG, then LPC1-4, Cob1-4):", "",
              "| data set | N_B | KG | " + " | ".join(p.upper() for p in PREDICTORS) + " | best |",
              "|---" * (len(PREDICTORS) + 4) + "|"]
    for (name, n), (kg, e) in PAPER_TABLE1.items():
        lines.append(f"| {name} | {n} | {kg} | " + " | ".join(f"{v:.2f}" for v in e) +
                     f" | {PREDICTORS[e.index(min(e))].upper()} |")
    open(os.path.join(out, "table1.md"), "w").write("\n".join(lines) + "\n")


def tripling(rows, out):
    series = defaultdict(lambda: defaultdict(list))  # dataset -> mode -> [(index, baseline, tripled)]
    for r in rows:
        series[r["dataset"]][r["quantisation"]].append((int(r["index"]), float(r["baseline_kg"]), float(r["tripled_kg"])))
    lines = ["| data set | " + " | ".join(f"{m}: max/min increase" for m in ("uniform", "heu", "cobra")) +
             " | " + " | ".join(f"{m}: trend (last/first)" for m in ("uniform", "heu", "cobra")) + " |",
             "|---" * 7 + "|"]
    balance = defaultdict(list)
    for name, modes in sorted(series.items()):
        fig, ax = plt.subplots(figsize=(6, 3.6))
        ratios, trends = [], []
        for mode in ("uniform", "heu", "cobra"):
            pts = sorted(modes[mode])
            # Squared errors add: the increase caused by tripling step i alone (floored at a millionth of the
            # largest, as tripling a step that hardly matters can leave the error where it was, or lower it).
            raw = [t * t - b * b for _, b, t in pts]
            inc = [max(v, 1e-6 * max(raw)) for v in raw]
            ax.plot([i for i, _, _ in pts], [t for _, _, t in pts], marker="o", ms=3, label=mode)
            ratio = max(inc) / min(inc)
            balance[mode].append(ratio)
            ratios.append(f"{ratio:.1f}" if ratio < 0.99e6 else ">1e6")
            trends.append(f"{statistics.mean(inc[-3:]) / statistics.mean(inc[:3]):.2g}")
        ax.set_xlabel("index of the basis vector whose step is tripled")
        ax.set_ylabel("KG error")
        ax.set_title(f"{name}: tripling one quantisation step (N_B = {len(pts)})")
        ax.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"tripling_{name}.png"), dpi=110)
        plt.close(fig)
        lines.append(f"| {name} | " + " | ".join(ratios) + " | " + " | ".join(trends) + " |")
    lines += ["", "Median over the data sets of max/min error increase: " +
              ", ".join(f"{m} {statistics.median(v):.1f}" for m, v in balance.items()) + "."]
    open(os.path.join(out, "tripling.md"), "w").write("\n".join(lines) + "\n")


def shares(rows, out):
    by = defaultdict(dict)
    for r in rows:
        by[r["dataset"]][r["coder"]] = {k: float(v) for k, v in r.items() if k not in ("dataset", "coder")}
    names = sorted(by)
    coders = ["direct8", "amjoun", "cobra"]
    parts = ["connectivity", "basis", "means", "coefficients", "container"]
    fig, ax = plt.subplots(figsize=(max(8, 1.1 * len(names)), 4.2))
    width = 0.27
    colours = {"connectivity": "#888888", "basis": "#d95f02", "means": "#e6ab02", "coefficients": "#1b9e77",
               "container": "#cccccc"}
    for c, coder in enumerate(coders):
        bottom = [0.0] * len(names)
        for part in parts:
            shares_ = [by[n][coder][part] / by[n][coder]["total"] for n in names]
            ax.bar([i + (c - 1) * width for i in range(len(names))], shares_, width, bottom=bottom,
                   color=colours[part], edgecolor="white", linewidth=0.3, label=part if c == 0 else None)
            bottom = [b + s for b, s in zip(bottom, shares_)]
    ax.set_xticks(range(len(names)))
    ax.set_xticklabels(names, rotation=30, ha="right", fontsize=8)
    ax.set_ylabel("share of the stream")
    ax.set_title("Stream shares at KG <= 0.3 (bars per data set: direct8, amjoun, cobra)")
    ax.legend(fontsize=8, ncol=5, loc="upper center", bbox_to_anchor=(0.5, -0.35))
    fig.tight_layout()
    fig.savefig(os.path.join(out, "shares.png"), dpi=110)
    plt.close(fig)
    lines = ["| data set | coder | KG | N_B | connectivity | basis | means | coefficients | total bytes | bpfv |",
             "|---" * 10 + "|"]
    for n in names:
        for coder in coders:
            r = by[n][coder]
            lines.append(f"| {n} | {coder} | {r['kg']:.3f} | {int(r['bases'])} | {int(r['connectivity'])} | "
                         f"{int(r['basis'])} | {int(r['means'])} | {int(r['coefficients'])} | {int(r['total'])} | "
                         f"{r['bpfv']:.3f} |")
    lines += ["", "| data set | basis + means: cobra vs direct8 | whole stream: cobra vs direct8 | "
              "basis + means: cobra vs amjoun | whole stream: cobra vs amjoun |", "|---" * 5 + "|"]
    reductions = defaultdict(list)
    for n in names:
        d, a, c = by[n]["direct8"], by[n]["amjoun"], by[n]["cobra"]
        cells = []
        for ref, key in ((d, "direct"), (a, "amjoun")):
            basis = 1 - (c["basis"] + c["means"]) / (ref["basis"] + ref["means"])
            stream = 1 - c["total"] / ref["total"]
            reductions[key + " basis"].append(basis)
            reductions[key + " stream"].append(stream)
            cells += [f"{100 * basis:.1f}%", f"{100 * stream:.1f}%"]
        lines.append(f"| {n} | {cells[0]} | {cells[1]} | {cells[2]} | {cells[3]} |")
    lines += ["", "Median reductions: " + ", ".join(f"{k} {100 * statistics.median(v):.1f}%" for k, v in reductions.items()) + "."]
    open(os.path.join(out, "shares.md"), "w").write("\n".join(lines) + "\n")


def main(study_dir, out):
    os.makedirs(out, exist_ok=True)
    read = lambda f: list(csv.DictReader(open(os.path.join(study_dir, f))))
    table1(read("table1.csv"), out)
    tripling(read("tripling.csv"), out)
    shares(read("shares.csv"), out)
    for f in ("table1.csv", "tripling.csv", "shares.csv"):
        open(os.path.join(out, f), "w").write(open(os.path.join(study_dir, f)).read())


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
