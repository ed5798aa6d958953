// src/scene/primitives.cpp — the analytic primitives, tessellated exactly as SCENE_FORMAT.md says.
//
// The vertex, index and triangle orders below are the contract (flat shading and the benchmarks
// depend on them): change them only together with the format.
#include "shadelab/scene/primitives.hpp"

#include <cassert>
#include <cmath>

namespace shadelab {
namespace {

void add_vertex(Mesh& mesh, DVec3 position, DVec3 normal, double u, double v) {
  mesh.positions.emplace_back(position);
  mesh.normals.emplace_back(normal);
  mesh.uvs.emplace_back(static_cast<float>(u), static_cast<float>(v));
}

void add_triangle(Mesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

// N = (cos v cos u, sin v, cos v sin u): the sphere's normal, and the torus's tube normal.
DVec3 angular_normal(double u, double v) { return {std::cos(v) * std::cos(u), std::sin(v), std::cos(v) * std::sin(u)}; }

}  // namespace

Mesh make_plane(Vec2 size, int segments_x, int segments_z) {
  assert(segments_x >= 1 && segments_z >= 1);
  const auto nx = static_cast<std::uint32_t>(segments_x), nz = static_cast<std::uint32_t>(segments_z);
  const double sx = size.x, sz = size.y;
  Mesh mesh;
  for (std::uint32_t i = 0; i <= nx; ++i)
    for (std::uint32_t k = 0; k <= nz; ++k) {
      const double s = double(i) / nx, t = double(k) / nz;
      add_vertex(mesh, {sx * (s - 0.5), 0.0, sz * (t - 0.5)}, {0.0, 1.0, 0.0}, s, t);
    }
  for (std::uint32_t i = 0; i < nx; ++i)
    for (std::uint32_t k = 0; k < nz; ++k) {
      const std::uint32_t a = i * (nz + 1) + k, b = (i + 1) * (nz + 1) + k, c = b + 1, d = a + 1;
      add_triangle(mesh, a, d, c);
      add_triangle(mesh, a, c, b);
    }
  return mesh;
}

Mesh make_sphere(float radius, int segments_u, int segments_v) {
  assert(segments_u >= 3 && segments_v >= 2);
  const auto nu = static_cast<std::uint32_t>(segments_u), nv = static_cast<std::uint32_t>(segments_v);
  const double r = radius;
  Mesh mesh;
  // Columns i = 0..U: column U is the seam, column 0's positions and normals (computed at u = 0,
  // so they are bit-identical) with texture u = 1, so the texture wraps once without running back.
  for (std::uint32_t i = 0; i <= nu; ++i)
    for (std::uint32_t j = 0; j <= nv; ++j) {
      const double u = 2.0 * kPiD * (i % nu) / nu, v = kPiD * j / nv - kPiD / 2.0;
      const DVec3 n = angular_normal(u, v);
      add_vertex(mesh, r * n, n, double(i) / nu, double(j) / nv);
    }
  for (std::uint32_t i = 0; i < nu; ++i)
    for (std::uint32_t j = 0; j < nv; ++j) {
      const std::uint32_t a = i * (nv + 1) + j, b = (i + 1) * (nv + 1) + j, c = b + 1, d = a + 1;
      // At the poles one triangle of the quad collapses to a line: leave it out.
      if (j != nv - 1) add_triangle(mesh, a, d, c);
      if (j != 0) add_triangle(mesh, a, c, b);
    }
  return mesh;
}

Mesh make_cube(float size) {
  // Face normal n and in-face axes (u, v) with u × v = n, in the order +X, −X, +Y, −Y, +Z, −Z.
  struct Face {
    DVec3 n, u, v;
  };
  static const Face kFaces[6] = {
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
  };
  const double h = 0.5 * static_cast<double>(size);
  Mesh mesh;
  for (std::uint32_t f = 0; f < 6; ++f) {
    const Face& face = kFaces[f];
    add_vertex(mesh, h * (face.n - face.u - face.v), face.n, 0.0, 0.0);
    add_vertex(mesh, h * (face.n + face.u - face.v), face.n, 1.0, 0.0);
    add_vertex(mesh, h * (face.n + face.u + face.v), face.n, 1.0, 1.0);
    add_vertex(mesh, h * (face.n - face.u + face.v), face.n, 0.0, 1.0);
    add_triangle(mesh, 4 * f, 4 * f + 1, 4 * f + 2);
    add_triangle(mesh, 4 * f, 4 * f + 2, 4 * f + 3);
  }
  return mesh;
}

Mesh make_torus(float major_radius, float minor_radius, int segments_u, int segments_v) {
  assert(segments_u >= 3 && segments_v >= 3);
  const auto nu = static_cast<std::uint32_t>(segments_u), nv = static_cast<std::uint32_t>(segments_v);
  const double big_r = major_radius, small_r = minor_radius;
  Mesh mesh;
  // (U+1)·(V+1) vertices: column U and row V are the seams, computed at u = 0 and v = 0 exactly
  // (the same positions and normals as column 0 and row 0) with texture u = 1 and v = 1.
  for (std::uint32_t i = 0; i <= nu; ++i)
    for (std::uint32_t j = 0; j <= nv; ++j) {
      const double u = 2.0 * kPiD * (i % nu) / nu, v = 2.0 * kPiD * (j % nv) / nv;
      const double ring = big_r + small_r * std::cos(v);
      add_vertex(mesh, {ring * std::cos(u), small_r * std::sin(v), ring * std::sin(u)}, angular_normal(u, v),
                 double(i) / nu, double(j) / nv);
    }
  for (std::uint32_t i = 0; i < nu; ++i)
    for (std::uint32_t j = 0; j < nv; ++j) {
      const std::uint32_t a = i * (nv + 1) + j, b = (i + 1) * (nv + 1) + j, c = b + 1, d = a + 1;
      add_triangle(mesh, a, d, c);
      add_triangle(mesh, a, c, b);
    }
  return mesh;
}

}  // namespace shadelab
