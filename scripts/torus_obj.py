#!/usr/bin/env python3
"""Writes the benchmark torus (the `torus` primitive's layout) as a Wavefront OBJ, for timing the
whole command: torus_obj.py OUT.obj [U V] (defaults 400 125: 100k triangles).

Radii 1 and 0.4; (U+1)(V+1) vertices with seam column/row duplicated (texture u = 1, v = 1),
`v`, `vt`, `vn` lines and `f a/a/a` faces, two triangles per quad, as make_torus() builds them."""
import math
import sys

out = sys.argv[1]
nu = int(sys.argv[2]) if len(sys.argv) > 2 else 400
nv = int(sys.argv[3]) if len(sys.argv) > 3 else 125
big_r, small_r = 1.0, 0.4
lines = [f"# torus R={big_r} r={small_r} segments {nu}x{nv}: {2 * nu * nv} triangles"]
v_lines, vt_lines, vn_lines = [], [], []
for i in range(nu + 1):
    for j in range(nv + 1):
        u = 2 * math.pi * (i % nu) / nu
        v = 2 * math.pi * (j % nv) / nv
        ring = big_r + small_r * math.cos(v)
        v_lines.append(f"v {ring * math.cos(u):.6f} {small_r * math.sin(v):.6f} {ring * math.sin(u):.6f}")
        vn_lines.append(f"vn {math.cos(v) * math.cos(u):.6f} {math.sin(v):.6f} {math.cos(v) * math.sin(u):.6f}")
        vt_lines.append(f"vt {i / nu:.6f} {j / nv:.6f}")
lines += v_lines + vt_lines + vn_lines
for i in range(nu):
    for j in range(nv):
        a = i * (nv + 1) + j + 1
        b = (i + 1) * (nv + 1) + j + 1
        c, d = b + 1, a + 1
        lines.append(f"f {a}/{a}/{a} {d}/{d}/{d} {c}/{c}/{c}")
        lines.append(f"f {a}/{a}/{a} {c}/{c}/{c} {b}/{b}/{b}")
with open(out, "w") as f:
    f.write("\n".join(lines) + "\n")
