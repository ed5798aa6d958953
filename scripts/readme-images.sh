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
# Seeing why: a profile across a Gouraud-shaded sphere (Mach bands), a comparison along three axes,
# and the difference of the raster and path-traced Cornell boxes.
"$bin" profile "$root/examples/scenes/mach-bands.json" --line 125,150,355,150 -q -o "$out/profile-mach-bands.png"
"$bin" compare spheres --width 320 --height 180 --vary material.shininess=5,40,200 --shading gouraud,phong \
  -q -o "$out/compare-shininess.png"
tmp=$(mktemp -d)
"$bin" render cornell --width 200 --height 200 -q -o "$tmp/raster.pfm"
"$bin" render cornell --width 200 --height 200 --backend path --spp "${CORNELL_DIFF_SPP:-256}" -q -o "$tmp/path.pfm"
"$bin" diff "$tmp/raster.pfm" "$tmp/path.pfm" --scale 0.5 -q -o "$out/diff-cornell.png"
rm -r "$tmp"
# The Cornell box three ways: local raster Phong with ambient, ray cast with shadows, path traced.
"$bin" render cornell --width 360 --height 360 -o "$out/cornell-raster.png"
"$bin" render cornell --width 360 --height 360 --backend ray --shadows -o "$out/cornell-ray-shadows.png"
"$bin" render cornell --width 360 --height 360 --backend path --spp "${CORNELL_SPP:-1024}" -o "$out/cornell-path.png"
# Thumbnails of model files straight from the command line (Debian's assimp-testmodels corpus):
# framed to fill the picture, 16 samples per pixel, on a neutral grey that reads on light and dark pages.
models="${SHADELAB_MODELS:-/usr/share/assimp/models}"
thumbs="$out/thumbnails"
mkdir -p "$thumbs"
thumb=(--width 256 --height 192 --samples 16 --background 0.2 0.2 0.22 -q)
"$bin" render "$models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb" "${thumb[@]}" -o "$thumbs/2CylinderEngine-glb.png"
"$bin" render "$models/glTF/CesiumMilkTruck/CesiumMilkTruck.gltf" "${thumb[@]}" -o "$thumbs/CesiumMilkTruck-gltf.png"
"$bin" render "$models/PLY/Wuson.ply" "${thumb[@]}" --azimuth 215 -o "$thumbs/Wuson-ply.png"
"$bin" render "$models/STL/Spider_binary.stl" "${thumb[@]}" --azimuth 215 --elevation 30 -o "$thumbs/Spider-stl.png"
# Where shading is computed: the coarse sphere of examples/scenes/gouraud-lesson.json under Gouraud with its
# wireframe and the vertices it is lit at, beside Phong with the vectors of one pixel (side_by_side.py).
lesson="$root/examples/scenes/gouraud-lesson.json"
tmp=$(mktemp -d)
"$bin" render "$lesson" --width 320 --height 240 --samples 4 -q -o "$tmp/gouraud.pfm" --overlay wireframe,vertices,lights
"$bin" render "$lesson" --width 320 --height 240 --samples 4 -q --shading phong -o "$tmp/phong.pfm" \
  --overlay lights,light-vectors=92,120
python3 "$root/scripts/side_by_side.py" "$out/gouraud-overlay.png" "$tmp/gouraud.pfm" "$tmp/phong.pfm"
rm -r "$tmp"
