// tests/ray/texture_ray_test.cpp — textures, bump and normal maps and vertex colours in the ray back ends.
//
// Owns: the ray caster's and path tracer's texture paths against analytic radiance (the same scenes as
// tests/raster/texture_raster_test.cpp), ray differentials against the rasterizer's derivatives, and the
// moiré measure with ray differentials. Must not touch: library code.
#include <gtest/gtest.h>

#include <cstdio>

#include "shadelab/ray/path_tracer.hpp"
#include "shadelab/ray/ray_caster.hpp"
#include "shading/texture_scenes.hpp"
#include "support/support.hpp"

namespace {

using namespace shadelab;
using namespace shadelab::texture_test;

TEST(TextureRay, BumpMappedSineRidgeShadesWithTheAnalyticNormal) {
  const Scene s = bump_ridge_scene(test::output_dir());
  const double worst = worst_bump_ridge_error(render_ray(s, s.settings));
  std::printf("[ bump     ] ray: worst |L − L_analytic| %.2e\n", worst);
  EXPECT_LT(worst, 2e-3 * lambert_radiance(Vec3(0, 1, 0)));
}

TEST(TextureRay, ConstantTiltedNormalMapShadesLikeATiltedPlane) {
  const auto dir = test::output_dir();
  Scene mapped = top_view_scene(64, kLightDirection);
  mapped.settings.lighting = LightingModel::blinn_phong;
  mapped.materials[0].front.specular = Vec3(0.5f);
  mapped.materials[0].front.shininess = 8.0f;
  mapped.materials[0].front.normal_map = write_map(dir, "tilted.pfm", 4, 4, [](int, int) {
    return (Vec3(0.5f, 0.0f, std::sqrt(3.0f) / 2.0f) + 1.0f) * 0.5f;
  });
  mapped.materials[0].back = mapped.materials[0].front;
  Scene tilted = mapped;
  tilted.materials[0].front.normal_map.clear();
  tilted.materials[0].back = tilted.materials[0].front;
  tilted.objects[0].transform = rotate(-30.0f, Vec3(0, 0, 1));
  const Image a = render_ray(mapped, mapped.settings), b = render_ray(tilted, tilted.settings);
  EXPECT_LT(glm::length(a.at(32, 32) - b.at(32, 32)), 1e-5f) << a.at(32, 32).r << " vs " << b.at(32, 32).r;
}

TEST(TextureRay, RayDifferentialsGiveTheExactFootprintOfAPlane) {
  // Seen straight down by an orthographic camera filling 128 pixels with the 2-unit plane, u moves by
  // 1/128 per pixel in x and v by 1/128 per pixel down the image (image y = world +z = +v).
  const Scene s = top_view_scene(128, kLightDirection);
  const WorldGeometry world = build_world_geometry(s);
  const CameraDifferentials camera = camera_differentials(s.camera, 128, 128);
  const TextureFootprint f = hit_footprint(camera, world, 0, world.position_at(0, Vec3(1.0f / 3.0f)));
  EXPECT_NEAR(f.duv_dx.x, 1.0f / 128.0f, 1e-7f);
  EXPECT_NEAR(f.duv_dx.y, 0.0f, 1e-7f);
  EXPECT_NEAR(f.duv_dy.x, 0.0f, 1e-7f);
  EXPECT_NEAR(f.duv_dy.y, 1.0f / 128.0f, 1e-7f);
  // Perspective: a plane facing the camera at distance d; a pixel spans 2·d·tan(fov/2)/H world units.
  Scene p = s;
  p.camera = Camera{};
  p.camera.eye = Vec3(0.0f, 4.0f, 0.0f);
  p.camera.up = Vec3(0.0f, 0.0f, -1.0f);
  p.camera.fov_y = 30.0f;
  const WorldGeometry w2 = build_world_geometry(p);
  const CameraDifferentials c2 = camera_differentials(p.camera, 100, 100);
  const TextureFootprint centre = hit_footprint(c2, w2, 0, Vec3(0.0f, 0.0f, 0.0f));
  const float texel = 2.0f * 4.0f * std::tan(radians(15.0f)) / 100.0f / 2.0f;  // world per pixel / plane size
  EXPECT_NEAR(centre.duv_dx.x, texel, 1e-6f);
  EXPECT_NEAR(centre.duv_dy.y, texel, 1e-6f);
}

TEST(TextureRay, ACheckerTextureWrapsTheSphereWithoutAStripAtTheSeam) {
  const std::filesystem::path dir = test::output_dir();
  const Scene s = seam_checker_scene(dir);
  const Image image = render_ray(s, s.settings, load_textures(s, {TextureFilter::nearest, {}}));
  write_image((dir / "seam.png").string(), image);
  expect_no_seam_strip(image);
}

TEST(TextureRay, TrilinearWithRayDifferentialsRemovesTheMoire) {
  const MoireFigures f = measure_moire(
      [](const Scene& s, const RenderSettings& settings, TextureFilter filter) {
        return render_ray(s, settings, load_textures(s, {filter, {}}));
      },
      test::output_dir());
  std::printf("[ moire    ] ray rows %d-%d: mean squared error vs 8x8 supersampled: nearest %.4f trilinear %.4f "
              "(ratio %.3f); Laplacian energy nearest %.4f trilinear %.4f\n",
              f.y0, f.y1, f.error_nearest, f.error_trilinear, f.error_trilinear / f.error_nearest, f.energy_nearest,
              f.energy_trilinear);
  EXPECT_LT(f.error_trilinear, f.error_nearest / 3.0);
  EXPECT_LT(f.energy_trilinear, f.energy_nearest / 3.0);
}

TEST(TextureRay, VertexColoursModulateDiffuseInTheRayCasterAndThePathTracer) {
  const Vec3 colour(1.0f, 0.5f, 0.25f);
  Scene coloured = top_view_scene(16, Vec3(0.0f, -1.0f, 0.0f));
  coloured.meshes[0].colors.assign(coloured.meshes[0].positions.size(), colour);
  Scene folded = top_view_scene(16, Vec3(0.0f, -1.0f, 0.0f));
  folded.materials[0].front.diffuse *= colour;
  folded.materials[0].back = folded.materials[0].front;
  for (ShadingModel shading : {ShadingModel::flat, ShadingModel::gouraud, ShadingModel::phong}) {
    coloured.settings.shading = folded.settings.shading = shading;
    const Image a = render_ray(coloured, coloured.settings), b = render_ray(folded, folded.settings);
    EXPECT_LT(glm::length(a.at(8, 8) - b.at(8, 8)), 1e-6f) << to_string(shading);
  }
  // The path tracer, direct light only: radiance ρd·c/π·E on a plane facing a directional light.
  RenderSettings path = coloured.settings;
  path.samples_per_pixel = 1;
  path.max_depth = 1;
  const Image traced = render_path(coloured, path).image;
  const Vec3 expected = 0.8f * colour / kPi;
  EXPECT_LT(glm::length(traced.at(8, 8) - expected), 1e-5f) << traced.at(8, 8).r << " " << traced.at(8, 8).g;
}

TEST(TextureRay, PathTracerReadsTheDiffuseMapAndTheNormalMap) {
  const auto dir = test::output_dir();
  Scene s = top_view_scene(16, kLightDirection);
  s.materials[0].front.diffuse_map = write_map(dir, "half.pfm", 2, 2, [](int, int) { return Vec3(0.5f); });
  s.materials[0].front.normal_map = write_map(dir, "tilted.pfm", 2, 2, [](int, int) {
    return (Vec3(0.5f, 0.0f, std::sqrt(3.0f) / 2.0f) + 1.0f) * 0.5f;
  });
  s.materials[0].back = s.materials[0].front;
  RenderSettings path = s.settings;
  path.samples_per_pixel = 1;
  path.max_depth = 1;
  const Image traced = render_path(s, path).image;
  // ρd·T/π·E·cos θ', with N' the tilted normal (sin 30°, cos 30°, 0).
  const float expected = 0.5f * lambert_radiance(Vec3(0.5f, std::sqrt(3.0f) / 2.0f, 0.0f));
  EXPECT_NEAR(traced.at(8, 8).r, expected, 1e-5f);
}

}  // namespace
