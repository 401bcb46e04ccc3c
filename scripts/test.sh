#!/bin/sh
# Builds (if needed) and runs the whole test suite. COBRA_DATA points at the shared animations (default ../shared/data).
set -eu
cd "$(dirname "$0")/.."
[ -f build/build.ninja ] || cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build
ctest --test-dir build --output-on-failure -j2
