#!/bin/sh
# Encodes and decodes a procedural animation (no download needed) and prints rate and error.
set -eu
cd "$(dirname "$0")/.."
out=build/demo
mkdir -p "$out"
build/tools/cobra_example -f -o "$out/sheet"
build/tools/cobra_enc "$out/sheet.pc2" --mesh "$out/sheet.obj" -o "$out/sheet.cobra" -f --stats "$out/sheet.json"
build/tools/cobra_dec "$out/sheet.cobra" -o "$out/sheet_decoded.pc2" --mesh "$out/sheet_decoded.obj" -f
echo "stream: $out/sheet.cobra  stats: $out/sheet.json  decoded: $out/sheet_decoded.pc2"
