#!/bin/sh
# Installs the Python binding (bundling build/src/libcobra.so) with numpy and pytest from PyPI, and runs its tests.
set -eu
cd "$(dirname "$0")/.."
python3 -m pip install -q --disable-pip-version-check numpy pytest "dask[distributed]==2026.8.0" ./python 2>&1 | grep -v "Running pip as the 'root' user" || true
cd python/tests && python3 -m pytest -q .
