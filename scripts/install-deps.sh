#!/bin/sh
# Installs what cobra builds, tests and benchmarks with, from Debian 12 packages. Run as root (or with sudo).
set -eu
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  cmake ninja-build g++ pkg-config \
  libeigen3-dev libopenmesh-dev libdraco-dev \
  libxxhash-dev libcli11-dev nlohmann-json3-dev \
  libgtest-dev libgmock-dev libbenchmark-dev libmeshoptimizer-dev libspectra-dev libomp-14-dev \
  clang libclang-rt-14-dev \
  python3 python3-numpy >/dev/null
