#!/usr/bin/env python3
"""Turns cobra_codec_bench's JSON (--benchmark_out=FILE.json) into a markdown table: per animation and setting,
bpfv, KG, max error, N_B, section sizes, encode and decode time. Given several runs' files, each time is the fastest
of them (this VM's speed moves within the hour; the sizes are the same in every run).
Usage: scripts/bench_table.py RUN.json [RUN.json ...]"""
import json, sys


def fastest(files):
    """Each benchmark of the first run, with the lowest real time any run gave it."""
    best = {}
    order = []
    for path in files:
        for r in json.load(open(path))["benchmarks"]:
            if r["name"] not in best:
                order.append(r["name"])
                best[r["name"]] = r
            elif r["real_time"] < best[r["name"]]["real_time"]:
                best[r["name"]] = r
    return [best[n] for n in order]


runs = fastest(sys.argv[1:])
enc = {r["name"].split("/iterations")[0]: r for r in runs if r["name"].startswith("encode/")}
dec = {r["name"].split("/min_time")[0]: r for r in runs if r["name"].startswith("decode/")}
print("| animation | setting | F | V | bpfv | KG | max err / diag | N_B | conn B | basis B | coef B | encode ms | decode ms |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for key, e in enc.items():
    _, name, setting = key.split("/")
    d = dec.get("decode/" + name + "/" + setting, {})
    print(f"| {name} | {setting} | {int(e['frames'])} | {int(e['vertices'])} | {e['bpfv']:.3f} | {e['KG']:.4f} | "
          f"{e['max_err_rel']:.2e} | {int(e['N_B'])} | {int(e['B_connectivity'])} | {int(e['B_basis'])} | "
          f"{int(e['B_coefficients'])} | {e['real_time']:.0f} | {d.get('real_time', float('nan')):.1f} |")
