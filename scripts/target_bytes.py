#!/usr/bin/env python3
"""Stream bytes of every shared animation encoded at one KG target through rate control, end to end: what an
encoder change (a rounding, a search rule) is worth once rate control has chosen its knobs around it. Arguments
after '--' go to cobra_enc as they are (e.g. -- --coefficient-rounding nearest).
Usage: COBRA_DATA=../shared/data scripts/target_bytes.py [--kg 0.3] [--build build] [-- cobra_enc options]
Prints per animation the stream bytes, bpfv, KG and trial encodes, and how far above its start the N_B search went
(the N_B chosen and the highest weighed, over the start: the largest over the segments), then the total bytes."""
import argparse, json, os, subprocess, sys, tempfile
from pathlib import Path


def main():
    argv = sys.argv[1:]
    split = argv.index("--") if "--" in argv else len(argv)
    own, passed = argv[:split], argv[split + 1:]
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--kg", default="0.3")
    parser.add_argument("--build", default="build")
    args = parser.parse_args(own)
    data = Path(os.environ.get("COBRA_DATA", Path(__file__).resolve().parents[1] / ".." / "shared" / "data"))
    if not data.is_dir():
        sys.exit(f"target_bytes: COBRA_DATA={data} is not a directory (the shared animations)")
    encoder = Path(args.build) / "tools" / "cobra_enc"
    total = 0
    with tempfile.TemporaryDirectory() as work:
        stream, stats = Path(work) / "s.cobra", Path(work) / "s.json"
        for folder in sorted(p for p in data.iterdir() if (p / f"{p.name}.pc2").exists()):
            source = folder / folder.name
            subprocess.run([str(encoder), f"{source}.pc2", "--mesh", f"{source}.obj", "--kg", args.kg, "-o",
                            str(stream), "-f", "-q", "--stats", str(stats)] + passed, check=True)
            report = json.load(open(stats))
            searched = [s for s in report["segments"] if s["search_start_bases"]]
            reach = (f" chosen/start={max(s['bases'] / s['search_start_bases'] for s in searched):.2f}"
                     f" highest/start={max(s['highest_bases_weighed'] / s['search_start_bases'] for s in searched):.2f}"
                     if searched else "")
            print(f"{folder.name} {report['total_bytes']} bpfv={report['bpfv']:.4f} kg={report['kg_error']:.4f} "
                  f"trials={report['search']['trial_encodes']}{reach}")
            total += report["total_bytes"]
    print(f"total {total}")


if __name__ == "__main__":
    main()
