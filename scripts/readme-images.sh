#!/usr/bin/env bash
# Makes the README's pictures with the project's own command (run after a build).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin="${SHADELAB_BIN:-$root/build/shadelab}"
out="$root/docs/images"
mkdir -p "$out"
"$bin" render showcase --width 640 --height 480 -o "$out/showcase.png"
"$bin" sheet spheres --rows lambert phong blinn-phong --columns flat gouraud phong \
  --cell-width 320 --cell-height 240 -o "$out/spheres-sheet.png"
"$bin" sheet showcase --rows lambert phong blinn-phong gl --columns flat gouraud phong \
  --cell-width 320 --cell-height 240 -o "$out/showcase-sheet.png"
# The Cornell box three ways: local raster Phong with ambient, ray cast with shadows, path traced.
"$bin" render cornell --width 360 --height 360 -o "$out/cornell-raster.png"
"$bin" render cornell --width 360 --height 360 --backend ray --shadows -o "$out/cornell-ray-shadows.png"
"$bin" render cornell --width 360 --height 360 --backend path --spp "${CORNELL_SPP:-1024}" -o "$out/cornell-path.png"
