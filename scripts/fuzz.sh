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
for target in decode_stream read_pc2 read_mdd read_obj roundtrip; do
  # Inputs that once failed (fuzz/regressions/TARGET/) must keep passing.
  if [ -d "fuzz/regressions/$target" ]; then
    build-fuzz/fuzz/${target}_fuzzer fuzz/regressions/$target/* >build-fuzz/$target-regressions.log 2>&1 ||
      { echo "fuzz $target: a regression input fails again"; tail -n 40 build-fuzz/$target-regressions.log; status=1; }
  fi
  log=build-fuzz/$target.log
  if build-fuzz/fuzz/${target}_fuzzer -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix=build-fuzz/${target}- "$corpus/$target" >"$log" 2>&1; then
    echo "fuzz $target: $(grep -E '^Done' "$log")"
  else
    echo "fuzz $target: FAILED"; tail -n 40 "$log"; status=1
  fi
done
exit $status
