#!/usr/bin/env bash
# Renders the pictures of docs/lecture.md from the lecture scenes (scenes/lecture/) into
# docs/images/lecture/, small PNGs (320 × 240 unless a scene's shape asks otherwise), with the
# commands `render` and `sheet` only.
#   scripts/make-lecture-docs.sh [BUILD_DIR]     (default: build; the binary is BUILD_DIR/shadelab)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin="${1:-$root/build}/shadelab"
out="$root/docs/images/lecture"
mkdir -p "$out"
[ -x "$bin" ] || { echo "make-lecture-docs: no shadelab binary at $bin (build first)" >&2; exit 2; }

render() { "$bin" render "$@" -q; }
sheet() { "$bin" sheet "$@"; }

render lecture/inverse-square --width 320 --height 240 -o "$out/inverse-square.png"
render lecture/cosine-law --width 640 --height 240 -o "$out/cosine-law.png"
sheet lecture/lambert-phong-blinn --rows lambert phong blinn-phong --columns phong \
  --cell-width 240 --cell-height 180 -o "$out/lambert-phong-blinn.png"
sheet lecture/phong-blinn-highlight --rows phong blinn-phong --columns phong \
  --cell-width 320 --cell-height 240 -o "$out/phong-blinn-highlight.png"
sheet lecture/flat-gouraud-phong --rows blinn-phong --columns flat gouraud phong \
  --cell-width 240 --cell-height 180 -o "$out/flat-gouraud-phong.png"
render lecture/mach-bands --width 640 --height 200 -o "$out/mach-bands.png"
render lecture/two-sided -o "$out/two-sided.png"
render lecture/two-sided --one-sided -o "$out/one-sided.png"
render lecture/spot-cone -o "$out/spot-cone.png"
render lecture/gl-attenuation --width 720 --height 240 -o "$out/gl-attenuation.png"
render lecture/local-viewer --no-local-viewer -o "$out/infinite-viewer.png"
render lecture/local-viewer --local-viewer -o "$out/local-viewer.png"
render lecture/bump-normal-geometry -o "$out/bump-normal-geometry.png"
render lecture/cornell --width 240 --height 240 --backend raster --no-shadows -o "$out/cornell-raster.png"
render lecture/cornell --width 240 --height 240 --backend ray --shadows -o "$out/cornell-ray.png"
render lecture/cornell --width 240 --height 240 --backend path --spp 256 -o "$out/cornell-path.png"
render lecture/toon -o "$out/toon.png"
render lecture/toon --lighting blinn-phong --no-rim --no-outline -o "$out/toon-reference.png"
render lecture/gooch -o "$out/gooch.png"
render lecture/gooch --lighting blinn-phong --no-outline -o "$out/gooch-reference.png"
echo "make-lecture-docs: wrote $(ls "$out" | wc -l) pictures to $out"
