#!/usr/bin/env python3
"""Time of encoding one long point cache with cobra.distributed on 1 and 2 local Dask workers, against one process.

    python3 bench/distributed_bench.py [--frames 4000] [--out docs/results/distributed.md]   (after scripts/test-python.sh)

The clip: pdance (COBRA_DATA) looped to 4000 frames (back and forth, so it does not jump), written as a PC2 in a
temporary folder; each worker is a process with one thread (cobra then uses one core per worker)."""
import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

here = Path(__file__).resolve().parent
import cobra  # noqa: E402
import cobra.distributed as cd  # noqa: E402
from dask.distributed import Client, LocalCluster  # noqa: E402

lines = []


def say(line=""):
    print(line, flush=True)
    lines.append(line)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--frames", type=int, default=4000)
    parser.add_argument("--kg", type=float, default=0.1)
    parser.add_argument("--out")
    args = parser.parse_args()
    data = Path(os.environ.get("COBRA_DATA", here.parent.parent / "shared" / "data"))
    source = data / "pdance" / "pdance"

    frames = cobra.read_pc2(f"{source}.pc2")
    vertices = frames.shape[1]
    looped = np.concatenate([frames, frames[::-1]])
    looped = np.concatenate([looped] * (args.frames // len(looped) + 1))[:args.frames]

    with tempfile.TemporaryDirectory() as work:
        pc2 = Path(work) / "long.pc2"
        cobra.write_pc2(pc2, looped)
        mesh = f"{source}.obj"
        windows = cobra.encode_windows(len(looped), vertices)
        say("# Encoding one long cache on a Dask cluster")
        say()
        say(f"Made by `bench/distributed_bench.py` on {time.strftime('%Y-%m-%d')}: pdance ({vertices:,} vertices) looped "
            f"to {len(looped):,} frames, KG {args.kg}, {len(windows)} windows; this machine's {os.cpu_count()} cores.")
        say()
        say("| run | seconds | stream bytes | same bytes as one process |")
        say("|---|---|---|---|")
        start = time.perf_counter()
        reference = cobra.encode_file(pc2, mesh, kg=args.kg)
        say(f"| one process (cobra.encode_file, every core) | {time.perf_counter() - start:.1f} | {len(reference):,} | - |")
        for workers in (1, 2):
            with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
                    Client(cluster) as client:
                start = time.perf_counter()
                stream = cd.encode(str(pc2), client, mesh=mesh, kg=args.kg)
                seconds = time.perf_counter() - start
            say(f"| cobra.distributed.encode, {workers} worker{'s' if workers > 1 else ''} | {seconds:.1f} | {len(stream):,} | "
                f"{'yes' if stream == reference else 'NO'} |")
        say()
        say("Per window the scheduler sends a worker two small tasks: a scan (the path, the first frame and the count; it "
            "returns the window's per-frame spreads, 8 bytes a frame, and a bounding box) and an encode (the same, the "
            "targets and the whole's statistics, about 60 bytes; it returns the window's stream). The frames themselves "
            "never cross the network: each worker reads its window of the file.")
    if args.out:
        Path(args.out).write_text("\n".join(lines) + "\n")


# Dask's worker processes import this file again: only the parent runs the benchmark.
if __name__ == "__main__":
    main()
