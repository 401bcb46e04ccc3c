#!/bin/sh
# Builds the library, tools and tests with AddressSanitizer + UndefinedBehaviorSanitizer in build-asan and runs the
# whole suite there (the real-data tests then run the sanitized tools too). GCC, as the release build, so that the
# OpenBLAS paths are checked too (clang builds use Eigen's products: see the README); at -O1 with line tables only,
# which keeps the reports' file:line stacks and compiles in 60% of the time -O2 -g takes (trajectory_pca.cpp: 53 s
# against 88), the bulk of this script's time.
set -eu
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCOBRA_SANITIZE=ON -DCOBRA_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-asan
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j2
