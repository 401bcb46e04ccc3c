#!/usr/bin/env python3
"""Turns cobra_codec_bench's JSON (--benchmark_out=FILE.json) into a markdown table: per animation and setting,
bpfv, KG, max error, N_B, section sizes, encode and decode time."""
import json, sys

runs = json.load(open(sys.argv[1]))["benchmarks"]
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
