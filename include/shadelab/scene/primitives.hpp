// shadelab/scene/primitives.hpp — the analytic primitives of SCENE_FORMAT.md.
//
// Centred at the origin, counter-clockwise front faces seen from outside, exact analytic normals,
// values computed in double and stored as float. Tessellation and index order are part of the scene
// format's contract (flat shading and the benchmarks depend on them).
#pragma once

#include "shadelab/scene/mesh.hpp"

namespace shadelab {

// XZ plane, normal +Y; `segments` nx × nz quads.
Mesh make_plane(Vec2 size = Vec2(2.0f), int segments_x = 1, int segments_z = 1);
// UV sphere: U segments around +Y, V from the south pole (−Y) to the north pole; (U+1)(V+1)
// vertices, column U the texture seam (column 0 again with texture u = 1).
Mesh make_sphere(float radius = 1.0f, int segments_u = 32, int segments_v = 16);
// Axis-aligned cube of edge `size`, 24 vertices (4 per face, face normals).
Mesh make_cube(float size = 2.0f);
// Torus around +Y with major radius R and minor radius r; (U+1)(V+1) vertices, column U and row V
// the texture seams (column 0 and row 0 again with texture u = 1 and v = 1).
Mesh make_torus(float major_radius = 1.0f, float minor_radius = 0.4f, int segments_u = 64, int segments_v = 32);

}  // namespace shadelab
