#!/usr/bin/env python3
"""Stream bytes of every shared animation encoded at fixed knobs, so that two builds' coders can be compared with
nothing else moving (rate control would pick other knobs). KNOBS holds lines "animation N_B coefficient-step
basis-step" (docs/results/knobs_kg0.3.txt, knobs_kg0.1.txt); '#' starts a comment.
Usage: COBRA_DATA=../shared/data scripts/fixed_knob_bytes.py KNOBS [--build build]
Prints each animation's section bytes, then the totals of the coefficient sections and of the streams."""
import argparse, json, os, subprocess, sys, tempfile
from pathlib import Path


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("knobs")
    parser.add_argument("--build", default="build")
    args = parser.parse_args()
    data = Path(os.environ.get("COBRA_DATA", Path(__file__).resolve().parents[1] / ".." / "shared" / "data"))
    if not data.is_dir():
        sys.exit(f"fixed_knob_bytes: COBRA_DATA={data} is not a directory (the shared animations)")
    encoder = Path(args.build) / "tools" / "cobra_enc"
    totals = {"coefficients": 0, "total": 0}
    with tempfile.TemporaryDirectory() as work:
        stream, stats = Path(work) / "s.cobra", Path(work) / "s.json"
        for line in open(args.knobs):
            fields = line.split("#")[0].split()
            if not fields:
                continue
            name, bases, coefficient_step, basis_step = fields
            source = data / name / name
            subprocess.run([str(encoder), f"{source}.pc2", "--mesh", f"{source}.obj", "--bases", bases,
                            "--coef-step", coefficient_step, "--basis-step", basis_step, "-o", str(stream), "-f",
                            "-q", "--stats", str(stats)], check=True)
            report = json.load(open(stats))
            sections = report["section_bytes"]
            print(name, " ".join(f"{k}={v}" for k, v in sorted(sections.items())), f"total={report['total_bytes']}")
            totals["coefficients"] += sections["coefficients"]
            totals["total"] += report["total_bytes"]
    print(f"coefficients {totals['coefficients']} total {totals['total']}")


if __name__ == "__main__":
    main()
