#!/usr/bin/env bash
# docs/images/cornell-local-radiosity-path.png: the Cornell box three ways, side by side (run after a build):
# local illumination (raster, blinn-phong with the global ambient 0.2: no colour bleeding, an even
# ambient fill), progressive radiosity (diffuse interreflection, so the red and green walls tint the
# blocks and the floor), and the path tracer (the reference; the blocks' faint specular kept).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin="${SHADELAB_BIN:-$root/build/shadelab}"
size="${FIGURE_SIZE:-240}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin" render cornell --width "$size" --height "$size" -q -o "$tmp/local.ppm"
"$bin" render cornell --width "$size" --height "$size" --backend radiosity -q -o "$tmp/radiosity.ppm"
"$bin" render cornell --width "$size" --height "$size" --backend path --spp "${CORNELL_SPP:-256}" -q -o "$tmp/path.ppm"
# Side by side with a 4-pixel gap, written as PNG (Python's standard library only: binary PPM in, PNG out).
python3 - "$tmp/local.ppm" "$tmp/radiosity.ppm" "$tmp/path.ppm" "$root/docs/images/cornell-local-radiosity-path.png" <<'PY'
import struct, sys, zlib

def read_ppm(path):
    data = open(path, "rb").read()
    fields, pos = [], 0
    while len(fields) < 4:  # P6, width, height, maxval (no comments: shadelab writes none)
        while data[pos:pos + 1].isspace(): pos += 1
        end = pos
        while not data[end:end + 1].isspace(): end += 1
        fields.append(data[pos:end]); pos = end
    w, h = int(fields[1]), int(fields[2])
    return w, h, data[pos + 1:pos + 1 + 3 * w * h]

images = [read_ppm(p) for p in sys.argv[1:4]]
gap, h = 4, images[0][1]
width = sum(w for w, _, _ in images) + gap * (len(images) - 1)
rows = bytearray()
for y in range(h):
    rows.append(0)  # filter: none
    for i, (w, _, pixels) in enumerate(images):
        rows += pixels[3 * w * y:3 * w * (y + 1)]
        if i < len(images) - 1: rows += b"\xff" * (3 * gap)
def chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xffffffff)
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, h, 8, 2, 0, 0, 0)) + \
      chunk(b"IDAT", zlib.compress(bytes(rows), 9)) + chunk(b"IEND", b"")
open(sys.argv[4] + ".tmp", "wb").write(png)
import os; os.replace(sys.argv[4] + ".tmp", sys.argv[4])
PY
echo "wrote $root/docs/images/cornell-local-radiosity-path.png"
