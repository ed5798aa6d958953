// tests/raster/texture_raster_test.cpp — textures, bump and normal maps and vertex colours in the rasterizer.
//
// Owns: rendered checks against analytic radiance — a bump-mapped sine ridge, a normal-mapped plane
// against a tilted plane, vertex colours and diffuse maps under every shading model — and the moiré
// measure of trilinear against unfiltered sampling on a grazing checkerboard. Must not touch: library code.
#include <gtest/gtest.h>

#include <cstdio>

#include "shadelab/core/error.hpp"
#include "shadelab/raster/raster.hpp"
#include "shading/texture_scenes.hpp"
#include "support/support.hpp"

namespace {

using namespace shadelab;
using namespace shadelab::texture_test;

TEST(TextureRaster, BumpMappedSineRidgeShadesWithTheAnalyticNormal) {
  const auto dir = test::output_dir();
  const Scene s = bump_ridge_scene(dir);
  const Image image = render_raster(s, s.settings);
  const double worst = worst_bump_ridge_error(image);
  std::printf("[ bump     ] raster: worst |L − L_analytic| %.2e (L flat %.4f)\n", worst, lambert_radiance(Vec3(0, 1, 0)));
  EXPECT_LT(worst, 2e-3 * lambert_radiance(Vec3(0, 1, 0)));
  // The geometry is untouched: the unbumped render differs only in shading, never in coverage.
  Scene flat = s;
  flat.materials[0].front.bump_map.clear();
  flat.materials[0].back = flat.materials[0].front;
  const Image plain = render_raster(flat, flat.settings);
  EXPECT_FLOAT_EQ(plain.at(64, 64).r, lambert_radiance(Vec3(0, 1, 0)));
}

TEST(TextureRaster, ConstantTiltedNormalMapShadesLikeATiltedPlane) {
  const auto dir = test::output_dir();
  for (LightingModel lighting : {LightingModel::lambert, LightingModel::phong, LightingModel::blinn_phong}) {
    Scene mapped = top_view_scene(64, kLightDirection);
    mapped.settings.lighting = lighting;
    mapped.materials[0].front.specular = Vec3(0.5f);
    mapped.materials[0].front.shininess = 8.0f;
    // n_ts = (sin 30°, 0, cos 30°): tilted 30° toward the tangent (+u = +x).
    mapped.materials[0].front.normal_map = write_map(dir, "tilted.pfm", 4, 4, [](int, int) {
      return (Vec3(0.5f, 0.0f, std::sqrt(3.0f) / 2.0f) + 1.0f) * 0.5f;
    });
    mapped.materials[0].back = mapped.materials[0].front;
    Scene tilted = mapped;
    tilted.materials[0].front.normal_map.clear();
    tilted.materials[0].back = tilted.materials[0].front;
    tilted.objects[0].transform = rotate(-30.0f, Vec3(0, 0, 1));  // +Y turns to (sin 30°, cos 30°, 0)
    const Image a = render_raster(mapped, mapped.settings), b = render_raster(tilted, tilted.settings);
    // Orthographic: V is the same everywhere, so both planes are uniform; compare the middle pixels.
    double worst = 0.0;
    for (int y = 24; y < 40; ++y)
      for (int x = 24; x < 40; ++x)
        worst = std::max(worst, static_cast<double>(glm::length(a.at(x, y) - b.at(x, y))));
    std::printf("[ normal   ] %-12s mapped %.5f tilted %.5f worst difference %.2e\n", std::string(to_string(lighting)).c_str(),
                a.at(32, 32).r, b.at(32, 32).r, worst);
    EXPECT_LT(worst, 1e-5) << to_string(lighting);
    EXPECT_GT(std::abs(a.at(32, 32).r - lambert_radiance(Vec3(0, 1, 0))), 0.01f);  // the map does tilt it
  }
}

// The same height field as a bump map and as the tangent-space normal map it implies must shade alike:
// this pins the tangent frame's orientation (a flipped bitangent or tangent would mirror the bumps).
TEST(TextureRaster, BumpMapAndTheNormalMapOfTheSameHeightAgree) {
  const auto dir = test::output_dir();
  constexpr int kTexels = 256;
  const float s_bump = 0.1f, extent = 2.0f;  // |∂P/∂u| = |∂P/∂v| = 2 on the top-view plane
  auto h = [](double u, double v) { return 0.5 + 0.25 * std::sin(2 * kPiD * u) * std::cos(4 * kPiD * v); };
  auto hu = [](double u, double v) { return 0.5 * kPiD * std::cos(2 * kPiD * u) * std::cos(4 * kPiD * v); };
  auto hv = [](double u, double v) { return -kPiD * std::sin(2 * kPiD * u) * std::sin(4 * kPiD * v); };
  for (float turn : {0.0f, 90.0f}) {
    Scene bumped = top_view_scene(128, glm::normalize(Vec3(-1.0f, -1.5f, -0.7f)));
    bumped.materials[0].front.bump_map = write_map(dir, "h.pfm", kTexels, kTexels, [&](int i, int j) {
      return Vec3(static_cast<float>(h((i + 0.5) / kTexels, (j + 0.5) / kTexels)));
    });
    bumped.materials[0].front.bump_scale = s_bump;
    bumped.materials[0].back = bumped.materials[0].front;
    bumped.objects[0].transform = rotate(turn, Vec3(0, 1, 0));
    Scene mapped = bumped;
    // n_ts = normalize(−s·∂h/∂u/|Pu|, −s·∂h/∂v/|Pv|, 1) in (T, B, N), stored as (n + 1)/2.
    mapped.materials[0].front.bump_map.clear();
    mapped.materials[0].front.normal_map = write_map(dir, "n.pfm", kTexels, kTexels, [&](int i, int j) {
      const double u = (i + 0.5) / kTexels, v = (j + 0.5) / kTexels;
      const Vec3 n = glm::normalize(Vec3(static_cast<float>(-s_bump * hu(u, v) / extent),
                                         static_cast<float>(-s_bump * hv(u, v) / extent), 1.0f));
      return (n + 1.0f) * 0.5f;
    });
    mapped.materials[0].back = mapped.materials[0].front;
    const Image a = render_raster(bumped, bumped.settings), b = render_raster(mapped, mapped.settings);
    double worst = 0.0, contrast = 0.0;
    for (int y = 8; y < 120; ++y)
      for (int x = 8; x < 120; ++x) {
        worst = std::max(worst, static_cast<double>(std::abs(a.at(x, y).r - b.at(x, y).r)));
        contrast = std::max(contrast, static_cast<double>(std::abs(a.at(x, y).r - a.at(64, 64).r)));
      }
    std::printf("[ bump=nmap] turned %.0f: worst difference %.5f against a contrast of %.4f\n", turn, worst, contrast);
    EXPECT_LT(worst, 0.02 * contrast) << "turned " << turn;
  }
}

TEST(TextureRaster, VertexColoursAndDiffuseMapsModulateDiffuseUnderEveryShadingModel) {
  const auto dir = test::output_dir();
  const Vec3 colour(1.0f, 0.5f, 0.25f);
  for (LightingModel lighting : {LightingModel::lambert, LightingModel::blinn_phong, LightingModel::gl})
    for (ShadingModel shading : {ShadingModel::flat, ShadingModel::gouraud, ShadingModel::phong}) {
      Scene base = top_view_scene(32, kLightDirection);
      base.settings.lighting = lighting;
      base.settings.shading = shading;
      base.settings.ambient = Vec3(0.2f);
      base.materials[0].front.ambient = Vec3(0.3f);
      base.materials[0].back = base.materials[0].front;
      // Coloured vertices against the same colour folded into ρa and ρd.
      Scene coloured = base;
      coloured.meshes[0].colors.assign(coloured.meshes[0].positions.size(), colour);
      Scene folded = base;
      folded.materials[0].front.diffuse *= colour;
      folded.materials[0].front.ambient *= colour;
      folded.materials[0].back = folded.materials[0].front;
      // A constant diffuse map of the same colour (linear PFM), and both together.
      Scene mapped = base;
      mapped.materials[0].front.diffuse_map = write_map(dir, "colour.pfm", 2, 2, [&](int, int) { return colour; });
      mapped.materials[0].back = mapped.materials[0].front;
      const Image a = render_raster(coloured, coloured.settings), b = render_raster(folded, folded.settings);
      const Image c = render_raster(mapped, mapped.settings);
      const std::string name = std::string(to_string(lighting)) + "/" + std::string(to_string(shading));
      for (int y = 2; y < 30; y += 3)
        for (int x = 2; x < 30; x += 3) {
          EXPECT_LT(glm::length(a.at(x, y) - b.at(x, y)), 2e-6f) << name << " vertex colours at " << x << "," << y;
          EXPECT_LT(glm::length(c.at(x, y) - b.at(x, y)), 2e-6f) << name << " diffuse map at " << x << "," << y;
        }
    }
}

TEST(TextureRaster, ACheckerTextureWrapsTheSphereWithoutAStripAtTheSeam) {
  const std::filesystem::path dir = test::output_dir();
  const Scene s = seam_checker_scene(dir);
  const Image image = render_raster(s, s.settings, load_textures(s, {TextureFilter::nearest, {}}));
  write_image((dir / "seam.png").string(), image);
  expect_no_seam_strip(image);
}

TEST(TextureRaster, TrilinearFilteringRemovesTheMoireOfUnfilteredSampling) {
  const MoireFigures f = measure_moire(
      [](const Scene& s, const RenderSettings& settings, TextureFilter filter) {
        return render_raster(s, settings, load_textures(s, {filter, {}}));
      },
      test::output_dir());
  std::printf("[ moire    ] raster rows %d-%d: mean squared error vs 8x8 supersampled: nearest %.4f trilinear %.4f "
              "(ratio %.3f); Laplacian energy nearest %.4f trilinear %.4f reference %.4f\n",
              f.y0, f.y1, f.error_nearest, f.error_trilinear, f.error_trilinear / f.error_nearest, f.energy_nearest,
              f.energy_trilinear, f.energy_reference);
  EXPECT_LT(f.error_trilinear, f.error_nearest / 3.0);
  EXPECT_LT(f.energy_trilinear, f.energy_nearest / 3.0);
}

TEST(TextureRaster, AMissingTextureFailsBeforeRenderingNamingFileAndMaterial) {
  Scene s = top_view_scene(8, kLightDirection);
  s.materials[0].front.diffuse_map = "/nonexistent/bricks.png";
  try {
    render_raster(s, s.settings);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/bricks.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("material \"plane\""), std::string::npos) << e.what();
  }
}

}  // namespace
