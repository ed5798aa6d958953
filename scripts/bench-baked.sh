#!/usr/bin/env bash
# Frames per second of a baked scene against the lit one (run after a build): the 100k-triangle torus
# of bench/scenes under its 8 gl lights, Phong shading (per-pixel lighting), against the same torus
# baked (`shadelab bake`, the gl model's diffuse light at the vertices) drawn with `--lighting baked`.
# Both through `shadelab bench` (one prepared scene, the median frame), same camera, size and culling.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin="${SHADELAB_BIN:-$root/build/shadelab}"
lit="$root/bench/scenes/torus-8L-100k.json"
size=(--width "${WIDTH:-960}" --height "${HEIGHT:-540}")
frames=(--frames "${FRAMES:-15}" --threads "${THREADS:-0}")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# --subdivisions 0: the baked mesh keeps the torus's own triangles, so both draw the same geometry.
"$bin" bake "$lit" --subdivisions 0 -q -o "$tmp/torus-baked.ply"
# The lit scene file with its objects replaced by the baked, world-space mesh.
python3 - "$lit" "$tmp/torus-baked.ply" "$tmp/baked.json" <<'PY'
import json, sys
scene = json.load(open(sys.argv[1]))
scene["settings"]["lighting"] = "baked"
scene["objects"] = [{"mesh": sys.argv[2]}]
json.dump(scene, open(sys.argv[3], "w"))
PY
echo "lit: gl lighting, 8 lights, phong shading"
"$bin" bench "$lit" --lighting gl --shading phong "${size[@]}" "${frames[@]}"
echo "baked: the same torus's stored light, gouraud (vertex colours interpolated)"
"$bin" bench "$tmp/baked.json" --shading gouraud "${size[@]}" "${frames[@]}"
