#!/bin/sh
# Installs cobra into a temporary prefix, builds examples/ against the installed package twice (find_package(cobra)
# and pkg-config), and runs both programs on a stream. Needs a build in ./build (scripts/build.sh).
set -eu
cd "$(dirname "$0")/.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
cmake --install build --prefix "$prefix" >/dev/null
build/tools/cobra_example -f -o "$work/sheet" 2>/dev/null
build/tools/cobra_enc -q "$work/sheet.pc2" --mesh "$work/sheet.obj" -o "$work/sheet.cobra"

echo "== find_package(cobra)"
cmake -S examples -B "$work/cmake" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_RPATH="$prefix/lib" >/dev/null
cmake --build "$work/cmake" >/dev/null
"$work/cmake/play_stream" "$work/sheet.cobra" | tail -n 1
"$work/cmake/roundtrip" "$work/sheet.pc2" "$work/sheet.obj"

echo "== pkg-config"
export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
cc -std=c99 -Wall -Wextra -o "$work/play_stream_pc" examples/play_stream.c $(pkg-config --cflags --libs cobra) \
  -Wl,-rpath,"$prefix/lib"
c++ -std=c++17 -Wall -Wextra -o "$work/roundtrip_pc" examples/roundtrip.cpp $(pkg-config --cflags --libs cobra) \
  -Wl,-rpath,"$prefix/lib"
"$work/play_stream_pc" "$work/sheet.cobra" --preview 2 | tail -n 1
"$work/roundtrip_pc" "$work/sheet.pc2" "$work/sheet.obj"
echo "package test passed"
