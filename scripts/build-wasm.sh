#!/bin/sh
# Builds the WebAssembly decoder into web/dist (what `npm run build` in web/ runs):
#  1. once, Draco and OpenMesh from Debian's source packages (fetched by scripts/install-deps.sh into
#     build-wasm/deps/src), compiled with Emscripten into build-wasm/deps/prefix;
#  2. libcobra's decoder sources and the C ABI into web/dist/cobra_decoder.{mjs,wasm};
#  3. the demo's default stream, web/demo/example.cobra: the procedural example encoded by the native tools (build/,
#     built first if missing).
set -eu
script=$(cd "$(dirname "$0")" && pwd)/$(basename "$0")  # before the cd: $0 may be relative
cd "$(dirname "$0")/.."
top=$(pwd)
# Debian's emscripten runs its JavaScript passes with the machine's node, which must find Debian's node modules.
export NODE_PATH=/usr/share/nodejs EMSCRIPTEN=/usr/share/emscripten
command -v emcmake >/dev/null || { echo "build-wasm: emscripten is not installed (run scripts/install-deps.sh)" >&2; exit 1; }
deps=$top/build-wasm/deps

# The dependencies are rebuilt when this recipe (the lines between the markers) changes.
recipe=$(sed -n '/^# deps-recipe-begin/,/^# deps-recipe-end/p' "$script" | md5sum | cut -d' ' -f1)
if [ "$(cat "$deps/prefix/.complete" 2>/dev/null)" != "$recipe" ]; then
# deps-recipe-begin
  draco=$(ls -d "$deps"/src/draco-*/ 2>/dev/null | head -n 1)
  openmesh=$(ls -d "$deps"/src/openmesh-*/ 2>/dev/null | head -n 1)
  if [ -z "$draco" ] || [ -z "$openmesh" ]; then
    echo "build-wasm: no Draco/OpenMesh sources in $deps/src (run scripts/install-deps.sh)" >&2
    exit 1
  fi
  echo "build-wasm: compiling Draco and OpenMesh for WebAssembly (once)"
  rm -rf "$deps/prefix" "$deps/draco" "$deps/openmesh"
  # -O2 (-Os made opening a stream 2-4x slower for 11% less code), with WebAssembly exceptions throughout (Draco's
  # throws unwind into the decoder's handlers). Draco without what cobra's streams never hold: legacy bitstreams and
  # the predictive edgebreaker (point clouds stay: the vertex attributes are one).
  common="-G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE=-O2 -DCMAKE_INSTALL_PREFIX=$deps/prefix"
  common="$common -DCMAKE_CXX_FLAGS=-fwasm-exceptions"
  emcmake cmake -S "$draco" -B "$deps/draco" $common -DDRACO_JS_GLUE=OFF -DDRACO_BACKWARDS_COMPATIBILITY=OFF \
    -DDRACO_PREDICTIVE_EDGEBREAKER=OFF >/dev/null
  cmake --build "$deps/draco" >/dev/null
  cmake --install "$deps/draco" >/dev/null
  emcmake cmake -S "$openmesh" -B "$deps/openmesh" $common -DBUILD_APPS=OFF -DOPENMESH_DOCS=OFF \
    -DOPENMESH_BUILD_SHARED=OFF >/dev/null
  cmake --build "$deps/openmesh" >/dev/null
  cmake --install "$deps/openmesh" >/dev/null
# deps-recipe-end
  echo "$recipe" > "$deps/prefix/.complete"
fi

emcmake cmake -S . -B build-wasm/cobra -G Ninja -DCMAKE_BUILD_TYPE=Release -DCOBRA_WASM_PREFIX="$deps/prefix" >/dev/null
cmake --build build-wasm/cobra

[ -x build/tools/cobra_enc ] || scripts/build.sh
build/tools/cobra_example -o build-wasm/example -f 2>/dev/null
build/tools/cobra_enc build-wasm/example.pc2 --mesh build-wasm/example.obj -o web/demo/example.cobra -f -q
