// tests/shading/texture_scenes.hpp — small textured scenes shared by the raster and ray texture tests.
//
// Owns: test-only scene builders and texture files written at test time (PFM for exact values, PNG
// where a user's 8-bit file matters). Must not touch: library code.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shadelab/core/transform.hpp"
#include "shadelab/image/io.hpp"
#include "shadelab/scene/primitives.hpp"
#include "shadelab/scene/scene.hpp"
#include "shadelab/shading/texture.hpp"

namespace shadelab::texture_test {

// h(u) = sin²(πu), one ridge across the plane, and its slope π·sin(2πu).
inline double ridge(double u) { return std::sin(kPiD * u) * std::sin(kPiD * u); }
inline double ridge_slope(double u) { return kPiD * std::sin(2.0 * kPiD * u); }

// Writes a W×H float image (PFM, exact) whose texel (i, j), j from the bottom, is f(i, j).
template <class F>
std::string write_map(const std::filesystem::path& dir, const std::string& name, int w, int h, F f) {
  Image image(w, h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) image.at(i, h - 1 - j) = f(i, j);
  const std::string path = (dir / name).string();
  write_image(path, image, EncodeSettings{0.0f, OutputEncoding::linear});
  return path;
}

inline std::string write_ridge_height(const std::filesystem::path& dir) {
  return write_map(dir, "ridge.pfm", 256, 4, [](int i, int) { return Vec3(static_cast<float>(ridge((i + 0.5) / 256.0))); });
}

// A checkerboard of `checks` × `checks` squares of `texels` texels each, black and white, 8-bit PNG.
inline std::string write_checker(const std::filesystem::path& dir, int checks, int texels) {
  const int n = checks * texels;
  return write_map(dir, "checker.png", n, n,
                   [&](int i, int j) { return Vec3(static_cast<float>((i / texels + j / texels) % 2)); });
}

// A 2×2 plane (uv = (x + 1, z + 1)/2) seen straight down by an orthographic camera that fills a
// size×size image with it (image x = world +x), under a directional light, no ambient, linear output.
inline Scene top_view_scene(int size, Vec3 light_direction) {
  Scene s;
  s.name = "texture test";
  s.settings.width = s.settings.height = size;
  s.settings.ambient = Vec3(0.0f);
  s.settings.output = OutputEncoding::linear;
  s.settings.lighting = LightingModel::lambert;
  s.settings.shading = ShadingModel::phong;
  s.settings.threads = 2;
  s.camera.projection_type = Projection::orthographic;
  s.camera.eye = Vec3(0.0f, 5.0f, 0.0f);
  s.camera.target = Vec3(0.0f);
  s.camera.up = Vec3(0.0f, 0.0f, -1.0f);
  s.camera.height = 2.0f;
  Material m;
  m.name = "plane";
  m.front.ambient = Vec3(0.0f);
  m.front.diffuse = Vec3(0.8f);
  m.back = m.front;
  s.materials.push_back(m);
  s.meshes.push_back(make_plane(Vec2(2.0f), 4, 4));
  s.objects.push_back(Object{0, 0, Mat4(1.0f)});
  s.lights.push_back(Light{DirectionalLight{light_direction, Vec3(1.0f), 1.0f}});
  return s;
}

// The world x of pixel column x in top_view_scene, and the plane's u there.
inline float top_view_u(int x, int size) { return ((static_cast<float>(x) + 0.5f) / static_cast<float>(size) * 2.0f - 1.0f + 1.0f) * 0.5f; }

// A large checkered floor seen at a grazing angle by a perspective camera, lit from above.
inline Scene grazing_checker_scene(const std::string& checker, int size) {
  Scene s;
  s.name = "grazing checker";
  s.settings.width = s.settings.height = size;
  s.settings.ambient = Vec3(0.0f);
  s.settings.output = OutputEncoding::linear;
  s.settings.lighting = LightingModel::lambert;
  s.settings.shading = ShadingModel::phong;
  s.settings.threads = 2;
  s.camera.eye = Vec3(0.0f, 0.6f, 10.0f);
  s.camera.target = Vec3(0.0f, 0.35f, 0.0f);
  s.camera.fov_y = 40.0f;
  s.camera.far = 200.0f;
  Material m;
  m.name = "floor";
  m.front.ambient = Vec3(0.0f);
  m.front.diffuse = Vec3(1.0f);
  m.front.diffuse_map = checker;
  m.back = m.front;
  s.materials.push_back(m);
  s.meshes.push_back(make_plane(Vec2(40.0f), 1, 1));
  s.objects.push_back(Object{0, 0, translate(Vec3(0.0f, 0.0f, -8.0f))});
  s.lights.push_back(Light{DirectionalLight{Vec3(0.0f, -1.0f, 0.0f), Vec3(1.0f), kPi}});  // radiance = ρ·texel
  return s;
}

// The mean over rows [y0, y1) of (a − b)² (first channel) and of the squared discrete Laplacian of a.
inline double mean_squared_difference(const Image& a, const Image& b, int y0, int y1) {
  double sum = 0.0;
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < a.width; ++x, ++n) sum += std::pow(double(a.at(x, y).r) - double(b.at(x, y).r), 2.0);
  return n ? sum / n : 0.0;
}
inline double laplacian_energy(const Image& a, int y0, int y1) {
  double sum = 0.0;
  int n = 0;
  for (int y = std::max(1, y0); y < std::min(a.height - 1, y1); ++y)
    for (int x = 1; x + 1 < a.width; ++x, ++n) {
      const double l = 4.0 * a.at(x, y).r - a.at(x - 1, y).r - a.at(x + 1, y).r - a.at(x, y - 1).r - a.at(x, y + 1).r;
      sum += l * l;
    }
  return n ? sum / n : 0.0;
}
// `big` box-filtered down by `factor` on each axis.
inline Image box_down(const Image& big, int factor) {
  Image small(big.width / factor, big.height / factor);
  for (int y = 0; y < small.height; ++y)
    for (int x = 0; x < small.width; ++x) {
      Vec3 sum(0.0f);
      for (int j = 0; j < factor; ++j)
        for (int i = 0; i < factor; ++i) sum += big.at(x * factor + i, y * factor + j);
      small.at(x, y) = sum / static_cast<float>(factor * factor);
    }
  return small;
}

// The light of the top-view scenes, travelling down and to −x, and the Lambert radiance
// ρd/π·E·max(N·L, 0) (E = 1, ρd = 0.8) it gives a surface of normal n.
inline const Vec3 kLightDirection = glm::normalize(Vec3(-1.0f, -1.0f, 0.0f));
inline float lambert_radiance(Vec3 n) { return 0.8f / kPi * std::max(glm::dot(n, -kLightDirection), 0.0f); }

// The top-view plane bump-mapped with the sine ridge (bump_scale 0.15), for either back end.
inline Scene bump_ridge_scene(const std::filesystem::path& dir) {
  Scene s = top_view_scene(128, kLightDirection);
  s.materials[0].front.bump_map = write_ridge_height(dir);
  s.materials[0].front.bump_scale = 0.15f;
  s.materials[0].back = s.materials[0].front;
  return s;
}

// The largest |L − L_analytic| over the ridge scene's image: with y = s·h(u) and x = 2(u − ½), the
// displaced surface's normal is normalize(−s·h'(u)/2, 1, 0).
inline double worst_bump_ridge_error(const Image& image) {
  double worst = 0.0;
  for (int y = 4; y < 124; y += 8)
    for (int x = 2; x < 126; ++x) {
      const double u = top_view_u(x, 128);
      const Vec3 n = glm::normalize(Vec3(static_cast<float>(-0.15 * ridge_slope(u) / 2.0), 1.0f, 0.0f));
      worst = std::max(worst, static_cast<double>(std::abs(image.at(x, y).r - lambert_radiance(n))));
    }
  return worst;
}

// The moiré measure of a back end: the grazing checkerboard rendered with nearest-texel and with
// trilinear filtering, against an 8×8-supersampled bilinear reference, over the first rows of the far
// (minified) floor. `render(scene, settings, filter)` is the back end. The images are written to `dir`.
struct MoireFigures {
  int y0 = 0, y1 = 0;
  double error_nearest = 0, error_trilinear = 0;        // mean squared difference to the reference
  double energy_nearest = 0, energy_trilinear = 0, energy_reference = 0;  // Laplacian (high-frequency) energy
};

template <class Render>
MoireFigures measure_moire(Render render, const std::filesystem::path& dir) {
  constexpr int kSize = 128, kSuper = 8;
  Scene s = grazing_checker_scene(write_checker(dir, 64, 8), kSize);
  s.settings.background = Vec3(1.0f, 0.0f, 0.0f);
  const Image nearest = render(s, s.settings, TextureFilter::nearest);
  const Image trilinear = render(s, s.settings, TextureFilter::trilinear);
  RenderSettings big = s.settings;
  big.width = big.height = kSize * kSuper;
  const Image reference = box_down(render(s, big, TextureFilter::bilinear), kSuper);
  int top = 0;
  while (top < kSize && reference.at(kSize / 2, top) == s.settings.background) ++top;
  MoireFigures f;
  f.y0 = top + 1;
  f.y1 = top + kSize / 8;
  f.error_nearest = mean_squared_difference(nearest, reference, f.y0, f.y1);
  f.error_trilinear = mean_squared_difference(trilinear, reference, f.y0, f.y1);
  f.energy_nearest = laplacian_energy(nearest, f.y0, f.y1);
  f.energy_trilinear = laplacian_energy(trilinear, f.y0, f.y1);
  f.energy_reference = laplacian_energy(reference, f.y0, f.y1);
  write_image((dir / "nearest.png").string(), nearest);
  write_image((dir / "trilinear.png").string(), trilinear);
  write_image((dir / "reference.png").string(), reference);
  return f;
}

// A unit sphere (segments [16, 8]) wearing a 16 × 16 checkerboard, seen by an orthographic camera on
// the +X axis: the texture seam (u = 0, toward +X) runs down the middle of the picture, and one check
// spans one column of triangles. Lit along the view, no ambient, linear output.
inline constexpr int kSeamImageSize = 128;
inline Scene seam_checker_scene(const std::filesystem::path& dir) {
  Scene s = top_view_scene(kSeamImageSize, Vec3(-1.0f, 0.0f, 0.0f));
  s.camera.eye = Vec3(5.0f, 0.0f, 0.0f);
  s.camera.up = Vec3(0.0f, 1.0f, 0.0f);
  s.camera.height = 2.4f;
  s.materials[0].front.diffuse = Vec3(1.0f);
  s.materials[0].front.diffuse_map = write_checker(dir, 16, 4);
  s.materials[0].back = s.materials[0].front;
  s.meshes[0] = make_sphere(1.0f, 16, 8);
  return s;
}

// The screen widths, in pixels, of the checks that one picture row a little above the equator
// crosses within 0.75 of the radius of the seam (where foreshortening changes a check's width by less
// than 1.2×): runs of bright or dark pixels, less the two the window cuts.
inline std::vector<int> seam_check_widths(const Image& image) {
  const int row = kSeamImageSize / 2 - 6;  // latitude ≈ 6°: inside one row of checks (11.25° tall)
  const float pixels_per_unit = kSeamImageSize / 2.4f;
  const int half_window = static_cast<int>(0.75f * pixels_per_unit);
  float brightest = 0.0f;
  for (int x = 0; x < image.width; ++x) brightest = std::max(brightest, image.at(x, row).r);
  std::vector<int> widths;
  bool bright = false;
  for (int x = kSeamImageSize / 2 - half_window; x < kSeamImageSize / 2 + half_window; ++x) {
    const bool b = image.at(x, row).r > 0.5f * brightest;
    if (widths.empty() || b != bright) widths.push_back(0);
    bright = b;
    ++widths.back();
  }
  if (widths.size() >= 2) widths = std::vector<int>(widths.begin() + 1, widths.end() - 1);
  return widths;
}

// The checks beside the seam are as wide on screen as their neighbours, within 2×: the last column of
// triangles does not squeeze the whole texture into a strip.
inline void expect_no_seam_strip(const Image& image) {
  const std::vector<int> widths = seam_check_widths(image);
  std::string listed;
  for (int w : widths) {
    listed += ' ';  // appended apart: GCC 12's -Wrestrict misfires on " " + std::string&&
    listed += std::to_string(w);
  }
  ASSERT_GE(widths.size(), 4u) << "check widths:" << listed;
  for (std::size_t k = 1; k < widths.size(); ++k) {
    EXPECT_LE(widths[k], 2 * widths[k - 1]) << "check widths:" << listed;
    EXPECT_LE(widths[k - 1], 2 * widths[k]) << "check widths:" << listed;
  }
}

}  // namespace shadelab::texture_test
