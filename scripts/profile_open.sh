#!/bin/sh
# Where one stream's open goes, on one thread: builds cobra_stream_decode_bench with frame pointers in build-prof,
# samples its open with `perf record --call-graph fp`, and prints each part's share of Decoder::Decoder (the time
# spent in it and in what it calls). The parts are the functions named below; they nest as printed.
#   scripts/profile_open.sh STREAM.cobra
# Needs perf (Debian: linux-perf) and permission to sample (kernel.perf_event_paranoid <= 2).
set -eu
stream=${1:?usage: scripts/profile_open.sh STREAM.cobra}
root=$(cd "$(dirname "$0")/.." && pwd)
command -v perf >/dev/null || { echo "profile_open.sh: perf is not installed (apt-get install linux-perf)" >&2; exit 1; }
cmake -S "$root" -B "$root/build-prof" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS=-fno-omit-frame-pointer >/dev/null
cmake --build "$root/build-prof" --target cobra_stream_decode_bench >/dev/null
data=$(mktemp)
trap 'rm -f "$data"' EXIT
COBRA_STREAMS="$stream" perf record -q --call-graph fp -o "$data" "$root/build-prof/bench/cobra_stream_decode_bench" \
  --benchmark_filter='^open//' --benchmark_min_time=3s >/dev/null 2>&1
perf report -i "$data" --children --stdio -g none 2>/dev/null | python3 -c '
import re, sys
parts = [  # (label, symbol prefix), as they nest
    ("open", "cobra::Decoder::Decoder"),
    ("  coefficients and cluster labels", "cobra::decode_segment_coefficients"),
    ("    residuals range decoded", "cobra::decode_coefficients(cobra::CoefficientBytes const&"),
    ("    fitted predictions and values", "cobra::settle_values<"),
    ("    clusters: layout and walks", "cobra::cluster_layout"),
    ("  bases and, beside them, the mesh", "cobra::decode_segment_basis"),
    ("    bases: residuals range decoded", "cobra::decode_basis_residuals"),
    ("    mesh: connectivity, half-edges, walk", "cobra::decode_prelude_mesh"),
    ("      half-edges", "cobra::HalfEdgeMesh::HalfEdgeMesh"),
    ("      whole mesh walk", "cobra::plan_traversal"),
    ("  every walk (PlanBuilder)", "cobra::(anonymous namespace)::PlanBuilder::build"),
]
share = {}
for line in sys.stdin:
    m = re.match(r"\s+([\d.]+)%\s+[\d.]+%\s+\S+\s+\S+\s+\[\.\]\s+(.*)", line)
    if not m:
        continue
    for label, prefix in parts:
        if m.group(2).startswith(prefix) and label not in share:
            share[label] = float(m.group(1))
total = share.get("open")
if not total:
    sys.exit("profile_open.sh: no samples in Decoder::Decoder")
for label, _ in parts:
    print(f"{label:44s} {100 * share.get(label, 0) / total:5.1f}%")
'
