#!/bin/sh
# The web package's tests: builds the WebAssembly decoder (scripts/build-wasm.sh, via npm run build) and runs Node's
# test runner over web/ (the decoder against cobra_dec, bad streams, the heap; the demo page in headless Chromium).
# Needs the native build (scripts/build.sh) for the tools the tests encode and compare with.
set -eu
cd "$(dirname "$0")/../web"
npm ci --no-audit --no-fund --loglevel=error
npm run build
npm test
