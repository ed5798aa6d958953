#!/usr/bin/env python3
"""Writes the lecture scenes' small assets (scenes/lecture/textures, scenes/lecture/models), from one
height field so that bump map, normal map and geometry show the same surface:

  D(x, z) = A * h(u, v),  h = 0.5 + 0.5 * cos(2*pi*k*u) * cos(2*pi*k*v),  u = x/S + 1/2, v = z/S + 1/2

on a panel of side S = 2 with A = 0.08 world units (the bump map's bump_scale) and k = 3 bumps a side.
The normal map holds the displaced surface's normal in the tangent frame (T = +x along u, B = +z along
v, N = +y): n = normalize(-dD/dx, -dD/dz, 1), stored as (n + 1)/2. Image row 0 is the top of the
picture, v = 1 (shading/texture.hpp). Also the open half-tube of the two-sided scene.
Standard library only (zlib for PNG). Run from anywhere: python3 scripts/make-lecture-assets.py
"""
import math
import os
import struct
import zlib

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenes", "lecture")
S, A, K = 2.0, 0.08, 3
SIZE = 128  # texels a side


def h(u, v):
    return 0.5 + 0.5 * math.cos(2 * math.pi * K * u) * math.cos(2 * math.pi * K * v)


def dh(u, v):  # (dh/du, dh/dv)
    w = 2 * math.pi * K
    return (-0.5 * w * math.sin(w * u) * math.cos(w * v), -0.5 * w * math.cos(w * u) * math.sin(w * v))


def normal_at(u, v):  # the displaced panel's unit normal in (x, y, z) world = (T, N, B)
    du, dv = dh(u, v)
    ddx, ddz = A * du / S, A * dv / S  # du/dx = dv/dz = 1/S
    n = (-ddx, 1.0, -ddz)
    length = math.sqrt(sum(c * c for c in n))
    return tuple(c / length for c in n)


def write_png(path, width, height, rows, channels):
    raw = b"".join(b"\x00" + bytes(row) for row in rows)
    colour_type = {1: 0, 3: 2}[channels]

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


def byte(x):
    return max(0, min(255, int(round(255 * x))))


def textures():
    height_rows, normal_rows = [], []
    for y in range(SIZE):
        v = (SIZE - 1 - y + 0.5) / SIZE
        hr, nr = [], []
        for x in range(SIZE):
            u = (x + 0.5) / SIZE
            hr.append(byte(h(u, v)))
            nx, ny, nz = normal_at(u, v)
            nr += [byte((nx + 1) / 2), byte((nz + 1) / 2), byte((ny + 1) / 2)]  # (T, B, N)
        height_rows.append(hr)
        normal_rows.append(nr)
    write_png(os.path.join(ROOT, "textures", "bumps-height.png"), SIZE, SIZE, height_rows, 1)
    write_png(os.path.join(ROOT, "textures", "bumps-normal.png"), SIZE, SIZE, normal_rows, 3)


def displaced_panel(segments=40):
    lines = ["# The lecture's bumpy panel as real geometry (scripts/make-lecture-assets.py)"]
    for i in range(segments + 1):
        for k in range(segments + 1):
            u, v = i / segments, k / segments
            lines.append("v %.4f %.4f %.4f" % (S * (u - 0.5), A * h(u, v), S * (v - 0.5)))
    for i in range(segments + 1):
        for k in range(segments + 1):
            lines.append("vn %.4f %.4f %.4f" % normal_at(i / segments, k / segments))
    for i in range(segments):
        for k in range(segments):
            a = i * (segments + 1) + k + 1
            b, d = a + segments + 1, a + 1
            c = b + 1
            for tri in ((a, d, c), (a, c, b)):  # the plane primitive's order: counter-clockwise from +y
                lines.append("f " + " ".join("%d//%d" % (t, t) for t in tri))
    with open(os.path.join(ROOT, "models", "bumps-geometry.obj"), "w") as f:
        f.write("\n".join(lines) + "\n")


def half_tube(segments=32):
    """An open half-cylinder, radius 1, height 2, the half at x <= 0: outward normals, counter-clockwise
    seen from outside, open toward +x, so a camera in front and to the right sees its outside and,
    through the opening, its inside (back faces)."""
    lines = ["# An open half-tube for the two-sided lighting scene (scripts/make-lecture-assets.py)"]
    angles = [math.pi / 2 + math.pi * i / segments for i in range(segments + 1)]
    for t in angles:
        for y in (-1.0, 1.0):
            lines.append("v %.5f %.5f %.5f" % (math.cos(t), y, math.sin(t)))
    for t in angles:
        for _ in (0, 1):
            lines.append("vn %.5f 0 %.5f" % (math.cos(t), math.sin(t)))
    for i in range(segments):
        a, b = 2 * i + 1, 2 * i + 2           # (i, bottom), (i, top)
        c, d = 2 * i + 4, 2 * i + 3           # (i+1, top), (i+1, bottom)
        for tri in ((a, b, c), (a, c, d)):    # cross(dy, dθ) points outward
            lines.append("f " + " ".join("%d//%d" % (t, t) for t in tri))
    with open(os.path.join(ROOT, "models", "half-tube.obj"), "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    os.makedirs(os.path.join(ROOT, "textures"), exist_ok=True)
    os.makedirs(os.path.join(ROOT, "models"), exist_ok=True)
    textures()
    displaced_panel()
    half_tube()
