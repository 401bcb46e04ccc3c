#!/bin/sh
# Builds the library, tools and tests with AddressSanitizer + UndefinedBehaviorSanitizer in build-asan and runs the
# whole suite there (the real-data tests then run the sanitized tools too).
set -eu
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCOBRA_SANITIZE=ON -DCOBRA_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-asan
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j2
