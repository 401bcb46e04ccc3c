#!/bin/sh
# Installs what cobra builds, tests and benchmarks with, from Debian 12 packages. Run as root (or with sudo).
# For the WebAssembly decoder (web/) it also fetches Debian's sources of Draco and OpenMesh into
# build-wasm/deps/src, which scripts/build-wasm.sh compiles with Emscripten.
set -eu
cd "$(dirname "$0")/.."
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
# Source packages (apt-get source) need a deb-src entry for bookworm.
if ! grep -rqs '^Types:.*deb-src\|^deb-src ' /etc/apt/sources.list /etc/apt/sources.list.d/; then
  printf 'Types: deb-src\nURIs: http://deb.debian.org/debian\nSuites: bookworm\nComponents: main\nSigned-By: %s\n' \
    /usr/share/keyrings/debian-archive-keyring.gpg | $SUDO tee /etc/apt/sources.list.d/cobra-deb-src.sources >/dev/null
fi
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  cmake ninja-build g++ pkg-config dpkg-dev \
  libeigen3-dev libopenmesh-dev libdraco-dev \
  libxxhash-dev libcli11-dev nlohmann-json3-dev libtinygltf-dev \
  libgtest-dev libgmock-dev libbenchmark-dev libmeshoptimizer-dev libspectra-dev libomp-14-dev \
  libopenblas-openmp-dev \
  clang libclang-rt-14-dev \
  emscripten chromium \
  python3 python3-numpy >/dev/null
if [ ! -d build-wasm/deps/src ] || [ -z "$(ls build-wasm/deps/src/ 2>/dev/null)" ]; then
  mkdir -p build-wasm/deps/src
  (cd build-wasm/deps/src && apt-get source -qq draco openmesh >/dev/null 2>&1) ||
    { echo "install-deps: apt-get source draco openmesh failed" >&2; exit 1; }
fi
