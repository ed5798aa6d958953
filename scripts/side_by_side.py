#!/usr/bin/env python3
"""side_by_side.py OUT.png A.pfm B.pfm ... — linear PFM renders of one height, side by side with a 4-pixel
gap, sRGB-encoded (IEC 61966-2-1) and rounded to 8 bits as shadelab writes PNG. Standard library only."""
import struct
import sys
import zlib


def read_pfm(path):
    with open(path, "rb") as f:
        assert f.readline().strip() == b"PF", path + ": not an RGB PFM"
        width, height = map(int, f.readline().split())
        scale = float(f.readline())
        data = f.read()
    endian = "<" if scale < 0 else ">"
    values = struct.unpack(endian + "%df" % (width * height * 3), data[: width * height * 12])
    rows = [values[(height - 1 - y) * width * 3:(height - y) * width * 3] for y in range(height)]  # bottom row first
    return width, height, rows


def encode(c):
    c = min(max(c, 0.0), 1.0)
    c = 12.92 * c if c <= 0.0031308 else 1.055 * c ** (1 / 2.4) - 0.055
    return int(round(255 * c))


def write_png(path, width, height, rows):
    raw = b"".join(b"\0" + bytes(row) for row in rows)
    chunk = lambda kind, data: struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def main():
    out, panels = sys.argv[1], [read_pfm(p) for p in sys.argv[2:]]
    height, gap = panels[0][1], 4
    assert all(p[1] == height for p in panels), "the panels differ in height"
    width = sum(p[0] for p in panels) + gap * (len(panels) - 1)
    rows = []
    for y in range(height):
        row = []
        for i, (w, _, pixels) in enumerate(panels):
            if i:
                row += [255] * (3 * gap)
            row += [encode(c) for c in pixels[y]]
        rows.append(row)
    write_png(out, width, height, rows)


if __name__ == "__main__":
    main()
