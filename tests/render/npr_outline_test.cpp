// The outline pass (image/outline.hpp) on tiny pictures whose edges are known pixel by pixel, the raster
// and ray back ends' outlines against each other, and the NPR models through every shading model and
// both back ends.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "shadelab/core/transform.hpp"
#include "shadelab/image/outline.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/scene/primitives.hpp"
#include "shadelab/shading/lighting.hpp"

namespace shadelab {
namespace {

const Vec3 kRed(1.0f, 0.0f, 0.0f);

void add(Scene& s, Mesh mesh, const Mat4& transform) {
  s.meshes.push_back(std::move(mesh));
  s.objects.push_back(Object{static_cast<std::uint32_t>(s.meshes.size() - 1), 0, transform});
}

// A cube of edge 2 at the origin, seen by an orthographic camera from +Z with a view volume 5 units tall
// on a 10 × 10 picture: pixel centres at world −2.25, −1.75, … 2.25, so the cube's front face covers the
// centres of columns and rows 3..6 exactly (none falls on its edge). No lights, black background, and a
// red outline: the only red pixels are the outline's.
Scene cube_scene(Backend backend, const Mat4& turn = Mat4(1.0f)) {
  Scene s;
  s.name = "cube";
  s.camera.projection_type = Projection::orthographic;
  s.camera.eye = Vec3(0, 0, 5);
  s.camera.target = Vec3(0);
  s.camera.height = 5.0f;
  s.settings.width = s.settings.height = 10;
  s.settings.backend = backend;
  s.settings.ambient = Vec3(0.0f);
  s.settings.outline.enabled = true;
  s.settings.outline.colour = kRed;
  s.materials.push_back(Material{});
  add(s, make_cube(2.0f), turn);
  return s;
}

std::set<std::pair<int, int>> red_pixels(const Image& image) {
  std::set<std::pair<int, int>> out;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.at(x, y) == kRed) out.insert({x, y});
  return out;
}

std::set<std::pair<int, int>> ring(int lo, int hi) {
  std::set<std::pair<int, int>> out;
  for (int y = lo; y <= hi; ++y)
    for (int x = lo; x <= hi; ++x)
      if (x == lo || x == hi || y == lo || y == hi) out.insert({x, y});
  return out;
}

TEST(Outline, ACubesSilhouetteLandsOnItsBorderPixels) {
  // The square's border pixels — the ones that see the cube beside one that does not — and nothing else:
  // the front face is one plane with one normal, so no crease.
  for (Backend backend : {Backend::raster, Backend::ray}) {
    const Image image = render(cube_scene(backend), cube_scene(backend).settings);
    EXPECT_EQ(red_pixels(image), ring(3, 6)) << to_string(backend);
  }
}

TEST(Outline, WidthGrowsEachEdgePixelToASquare) {
  // Width 3: offsets −1..1 around each border pixel of the ring 3..6, which covers the whole square 2..7
  // (the inner pixels 4..5 are one pixel from the border).
  for (Backend backend : {Backend::raster, Backend::ray}) {
    Scene s = cube_scene(backend);
    s.settings.outline.width = 3;
    std::set<std::pair<int, int>> expected;
    for (int y = 2; y <= 7; ++y)
      for (int x = 2; x <= 7; ++x) expected.insert({x, y});
    EXPECT_EQ(red_pixels(render(s, s.settings)), expected) << to_string(backend);
    // Width 2: offsets 0..1, the ring and its copy one pixel right and down.
    s.settings.outline.width = 2;
    std::set<std::pair<int, int>> two;
    for (auto [x, y] : ring(3, 6))
      for (int dy = 0; dy <= 1; ++dy)
        for (int dx = 0; dx <= 1; ++dx) two.insert({x + dx, y + dy});
    EXPECT_EQ(red_pixels(render(s, s.settings)), two) << to_string(backend);
  }
}

TEST(Outline, ACreaseBetweenTwoFacesAtRightAngles) {
  // The cube turned 45° about +Y shows two faces meeting in a vertical edge at x = 0, between columns 4
  // and 5 (centres −0.25 and 0.25): the crease marks column 4 — the left pixel of each pair — on the rows
  // the cube covers. Its outline spans x = ±√2 (columns 2..7) and rows 3..6.
  for (Backend backend : {Backend::raster, Backend::ray}) {
    Scene s = cube_scene(backend, rotate(45.0f, Vec3(0, 1, 0)));
    const std::set<std::pair<int, int>> red = red_pixels(render(s, s.settings));
    for (int y = 4; y <= 5; ++y) {
      EXPECT_TRUE(red.count({4, y})) << to_string(backend) << " crease at row " << y;
      EXPECT_FALSE(red.count({5, y})) << to_string(backend) << " right of the crease, row " << y;
      EXPECT_FALSE(red.count({3, y})) << to_string(backend) << " left of the crease, row " << y;
    }
    std::set<std::pair<int, int>> expected;
    for (int y = 3; y <= 6; ++y)
      for (int x = 2; x <= 7; ++x)
        if (x == 2 || x == 7 || y == 3 || y == 6 || x == 4) expected.insert({x, y});
    EXPECT_EQ(red, expected) << to_string(backend);
    // A crease angle above 90° lets that edge go: only the silhouette stays.
    s.settings.outline.crease_angle = 95.0f;
    EXPECT_FALSE(red_pixels(render(s, s.settings)).count({4, 4})) << to_string(backend);
  }
}

TEST(EdgePixels, ADepthStepAgainstAPlaneMarksTheNearerPixel) {
  // A 6 × 1 orthographic buffer: a tilted plane (depth 5.0, 5.1, 5.2) then a nearer one (2.0, 2.1, 2.2) —
  // the step at 2|3 is far above the steps beside it, so pixel 3 (the nearer) is an edge; equal steps
  // are not.
  SurfaceBuffer s(6, 1, false);
  s.depth = {5.0f, 5.1f, 5.2f, 2.0f, 2.1f, 2.2f};
  std::fill(s.normal.begin(), s.normal.end(), Vec3(0, 0, 1));
  EXPECT_EQ(edge_pixels(s, 40.0f), (std::vector<std::uint8_t>{0, 0, 0, 1, 0, 0}));
  // A plane steep on screen (steps of 1) has no edge at all.
  s.depth = {1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f};
  EXPECT_EQ(edge_pixels(s, 40.0f), (std::vector<std::uint8_t>(6, 0)));
  // A curved surface near its nearest point (steps 0.001, 0.003: a ratio of 3, but a depth change far
  // under 1%) is no edge either — the torus's and sphere's false dots.
  s.depth = {5.004f, 5.001f, 5.0f, 5.001f, 5.004f, 5.009f};
  EXPECT_EQ(edge_pixels(s, 40.0f), (std::vector<std::uint8_t>(6, 0)));
  // Nothing beside something: the pixel that sees it.
  s.depth = {0.0f, 0.0f, 3.0f, 3.0f, 3.0f, 0.0f};
  EXPECT_EQ(edge_pixels(s, 40.0f), (std::vector<std::uint8_t>{0, 0, 1, 0, 1, 0}));
}

// A sphere in front of a cube on a floor, in perspective: silhouettes against the background and against
// other surfaces, and the cube's creases.
Scene perspective_scene(Backend backend) {
  Scene s;
  s.name = "sphere, cube, floor";
  s.camera.eye = Vec3(0.5f, 2.5f, 6.0f);
  s.camera.target = Vec3(0, 0.5f, 0);
  s.settings.width = 160;
  s.settings.height = 120;
  s.settings.backend = backend;
  s.settings.ambient = Vec3(0.0f);
  s.settings.outline.enabled = true;
  s.settings.outline.colour = kRed;
  s.materials.push_back(Material{});
  add(s, make_plane(Vec2(8.0f)), Mat4(1.0f));
  add(s, make_cube(1.5f), translate(Vec3(1.0f, 0.75f, -1.0f)) * rotate(30.0f, Vec3(0, 1, 0)));
  add(s, make_sphere(0.8f, 48, 24), translate(Vec3(-0.6f, 0.8f, 0.6f)));
  return s;
}

TEST(Outline, RasterAndRayDrawTheSameLines) {
  // Both back ends' lines from their own depth and normals: they may differ only where a pixel centre
  // sits on an edge to rounding, which we hold to 1% of the lines' pixels.
  const Scene raster = perspective_scene(Backend::raster), ray = perspective_scene(Backend::ray);
  const std::set<std::pair<int, int>> a = red_pixels(render(raster, raster.settings));
  const std::set<std::pair<int, int>> b = red_pixels(render(ray, ray.settings));
  ASSERT_GT(a.size(), 300u) << "the lines are drawn";
  std::size_t differ = 0;
  for (const auto& p : a) differ += b.count(p) ? 0 : 1;
  for (const auto& p : b) differ += a.count(p) ? 0 : 1;
  EXPECT_LE(static_cast<double>(differ), 0.01 * static_cast<double>(a.size()))
      << differ << " of " << a.size() << " line pixels differ";
}

// A sphere lit by one white OpenGL directional light (ambient 0, no specular): under toon with per-pixel
// lighting each covered pixel is k/bands·ρd exactly.
Scene toon_sphere(Backend backend, ShadingModel shading) {
  Scene s;
  s.name = "toon sphere";
  s.camera.eye = Vec3(0, 0, 4);
  s.settings.width = s.settings.height = 48;
  s.settings.backend = backend;
  s.settings.shading = shading;
  s.settings.lighting = LightingModel::toon;
  s.settings.toon_bands = 3;
  s.settings.ambient = Vec3(0.0f);
  Material m;
  m.front.ambient = Vec3(0.0f);
  m.front.diffuse = Vec3(0.9f, 0.6f, 0.3f);
  m.front.specular = Vec3(0.0f);
  m.back = m.front;
  s.materials.push_back(m);
  GlLight g;
  g.position = Vec4(1, 1, 1, 0);
  g.diffuse = Vec3(1.0f);
  s.lights.push_back(Light{g});
  add(s, make_sphere(1.0f, 32, 16), Mat4(1.0f));
  return s;
}

TEST(NprRender, ToonBandsThroughEveryShadingModelAndBackEnd) {
  for (Backend backend : {Backend::raster, Backend::ray})
    for (ShadingModel shading : {ShadingModel::flat, ShadingModel::gouraud, ShadingModel::phong}) {
      const Scene s = toon_sphere(backend, shading);
      const Image image = render(s, s.settings);
      std::set<int> levels;
      bool off_band = false;
      for (const Vec3& p : image.pixels) {
        const float k = p.r / 0.9f * 3.0f;
        levels.insert(static_cast<int>(std::lround(k)));
        if (std::abs(k - std::round(k)) > 1e-4f) off_band = true;
      }
      const std::string what = std::string(to_string(backend)) + " " + std::string(to_string(shading));
      // Flat and Phong light a point at a time: only the band values. Gouraud interpolates the vertices'
      // band values, so it shows colours between them — the lecture's point about where shade() runs.
      if (shading == ShadingModel::gouraud) EXPECT_TRUE(off_band) << what;
      else EXPECT_FALSE(off_band) << what;
      EXPECT_GE(levels.size(), 4u) << what << ": black and the three lit bands";
    }
}

TEST(NprRender, GoochThroughBothBackEndsAgrees) {
  Scene raster = toon_sphere(Backend::raster, ShadingModel::phong);
  raster.settings.lighting = LightingModel::gooch;
  Scene ray = raster;
  ray.settings.backend = Backend::ray;
  const Image a = render(raster, raster.settings), b = render(ray, ray.settings);
  // The sphere's centre pixel faces the viewer: N = +Z, N·L = 1/√3.
  const Vec3 expected = gooch_tone(Vec3(0.9f, 0.6f, 0.3f), 1.0f / std::sqrt(3.0f));
  for (const Image* image : {&a, &b})
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(image->at(24, 24)[c], expected[c], 0.02f);
}

}  // namespace
}  // namespace shadelab
