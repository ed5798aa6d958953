#!/usr/bin/env python3
"""Writes the benchmark torus scenes (docs/performance.md, "The benchmark scene"):

  torus-8L.json             100k triangles (400 x 125 segments), 8 lights
  torus-8L-{10k,100k,1M}.json  the three sizes, 8 lights
  torus-1L-{10k,100k,1M}.json  the same with lights 1..7 "enabled": false (light 0 only)

The torus has radii [1, 0.4]; 10k = 100 x 50, 100k = 400 x 125, 1M = 1000 x 500 segments. Light k
(k = 0..7) is a `gl` light at (3 cos t, 2.5, 3 sin t, 1), t = pi/3 + k pi/4, no attenuation, ambient
0.05 c_k, diffuse and specular c_k. shadelab's benchmark_torus_scene() (tools/bench.hpp) builds the same
scene, and tests/tools/bench_scene_test.cpp holds the files to it. Run from this folder.
"""
import json
import math
import re

SIZES = {"10k": (100, 50), "100k": (400, 125), "1M": (1000, 500)}
COLOURS = [(1, 1, 1), (.25, .08, .08), (.08, .25, .08), (.08, .08, .25),
           (.25, .25, .08), (.25, .08, .25), (.08, .25, .25), (.25, .15, .05)]


def number(x):
    return float(f"{x:.9g}")


def scene(segments, lights):
    out = {
        "camera": {"eye": [0, 2, 3], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45, "near": 0.1, "far": 100},
        "settings": {"width": 1920, "height": 1080, "lighting": "gl", "shading": "gouraud", "backend": "raster",
                     "ambient": [0.1, 0.1, 0.1], "background": [0, 0, 0], "local_viewer": True,
                     "two_sided": False, "cull": "back"},
        "materials": {"torus": {"ambient": [0.8, 0.5, 0.25], "diffuse": [0.8, 0.5, 0.25],
                                "specular": [0.5, 0.5, 0.5], "shininess": 32}},
        "lights": [],
        "objects": [{"primitive": "torus", "radii": [1, 0.4], "segments": list(segments), "material": "torus"}],
    }
    for k, c in enumerate(COLOURS):
        t = math.pi / 3 + k * math.pi / 4
        light = {"type": "gl", "position": [number(3 * math.cos(t)), 2.5, number(3 * math.sin(t)), 1],
                 "ambient": [number(0.05 * v) for v in c], "diffuse": list(c), "specular": list(c),
                 "attenuation": [1, 0, 0]}
        if k >= lights:
            light["enabled"] = False
        out["lights"].append(light)
    return out


def write(name, data):
    text = json.dumps(data, indent=2)
    # Lists of numbers on one line each.
    text = re.sub(r"\[\s+([^\[\]{}]*?)\s+\]", lambda m: "[" + re.sub(r",\s+", ", ", m.group(1)) + "]", text)
    with open(name, "w") as f:
        f.write(text + "\n")


if __name__ == "__main__":
    write("torus-8L.json", scene(SIZES["100k"], 8))
    for size, segments in SIZES.items():
        write(f"torus-8L-{size}.json", scene(segments, 8))
        write(f"torus-1L-{size}.json", scene(segments, 1))
