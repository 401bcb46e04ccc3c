#!/bin/sh
# Builds the libFuzzer targets with clang in build-fuzz, generates seed corpora from procedural animations, and runs
# every target for SECONDS (default 60) from its corpus. Any crash, leak, sanitizer report or timeout fails.
#   scripts/fuzz.sh [SECONDS]
set -eu
cd "$(dirname "$0")/.."
seconds=${1:-60}
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCOBRA_BUILD_FUZZERS=ON -DCOBRA_BUILD_TESTS=OFF -DCOBRA_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-fuzz
corpus=build-fuzz/corpus
mkdir -p "$corpus"
build-fuzz/fuzz/cobra_fuzz_corpus "$corpus"
status=0
# Inputs that once failed (fuzz/regressions/TARGET/) must keep passing.
for target in decode_stream read_pc2 read_mdd read_obj read_gltf roundtrip; do
  if [ -d "fuzz/regressions/$target" ]; then
    build-fuzz/fuzz/${target}_fuzzer fuzz/regressions/$target/* >build-fuzz/$target-regressions.log 2>&1 ||
      { echo "fuzz $target: a regression input fails again"; tail -n 40 build-fuzz/$target-regressions.log; status=1; }
  fi
done
run() {
  build-fuzz/fuzz/${1}_fuzzer -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2048 \
    -artifact_prefix=build-fuzz/${1}- "$corpus/$1" >"build-fuzz/$1.log" 2>&1
}
report() {
  if [ "$2" -eq 0 ]; then echo "fuzz $1: $(grep -E '^Done' "build-fuzz/$1.log")"; else
    echo "fuzz $1: FAILED"; tail -n 40 "build-fuzz/$1.log"; status=1; fi
}
# Two at a time: one per core.
for pair in "decode_stream read_pc2" "read_mdd read_obj" "read_gltf roundtrip"; do
  pids=""
  for target in $pair; do run "$target" & pids="$pids $!"; done
  set -- $pair
  for pid in $pids; do
    if wait "$pid"; then report "$1" 0; else report "$1" 1; fi
    shift
  done
done
exit $status
