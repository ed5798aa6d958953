// tests/ray/accelerator_image_test.cpp — the ray back ends draw the same pictures on either accelerator.
//
// Owns: image-level agreement of Embree and the BVH through render_ray and render_path. Must not
// touch: library code. Skipped in a build without Embree (bvh_test.cpp holds each accelerator to
// brute force there).
#include <gtest/gtest.h>

#include "ray_test_helpers.hpp"
#include "shadelab/image/encode.hpp"
#include "shadelab/ray/embree_accel.hpp"
#include "shadelab/ray/path_tracer.hpp"
#include "shadelab/ray/ray_caster.hpp"
#include "shadelab/scene/load.hpp"

namespace {

using namespace shadelab;
using namespace shadelab::ray_test;

// The fraction of pixels whose 8-bit sRGB value differs by more than one step in some channel, apart
// from those marked in `excused` (if given).
double fraction_beyond_one_step(const Image& a, const Image& b, const std::vector<char>& excused = {}) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  long over = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      if (!excused.empty() && excused[i]) break;
      const int qa = quantize_8bit(linear_to_srgb(a.pixels[i][c])), qb = quantize_8bit(linear_to_srgb(b.pixels[i][c]));
      if (std::abs(qa - qb) > 1) {
        ++over;
        break;
      }
    }
  return static_cast<double>(over) / static_cast<double>(a.pixels.size());
}

// Every built-in scene through the ray caster, flat and Phong shaded, with shadow rays, with and
// without back-face culling:
// within one 8-bit step on at least 99.9% of the pixels (both accelerators find the same triangles, and
// their barycentrics differ in the last bits at most), flat-shaded pixel centres on shared edges apart.
TEST(AcceleratorImages, RayCasterDrawsTheBuiltInsAlikeOnEmbreeAndTheBvh) {
  if (!embree_available()) GTEST_SKIP() << "built without Embree";
  const auto dir = test::output_dir();
  for (const std::string& name : builtin_scene_names())
    for (ShadingModel shading : {ShadingModel::flat, ShadingModel::phong})
    for (CullMode cull : {CullMode::none, CullMode::back}) {
      const Scene scene = make_builtin_scene(name);
      RenderSettings settings = scene.settings;
      settings.shading = shading;
      settings.width = 240;
      settings.height = 180;
      settings.backend = Backend::ray;
      settings.shadows = true;
      settings.cull = cull;
      settings.threads = 2;
      settings.accelerator = Accelerator::bvh;
      const Image bvh = render_ray(scene, settings);
      settings.accelerator = Accelerator::embree;
      const Image embree = render_ray(scene, settings);
      const std::string label = name + "-" + std::string(to_string(shading)) + (cull == CullMode::back ? "-cull" : "");
      save(embree, dir, label + "-embree");
      save(bvh, dir, label + "-bvh");
      // Where a pixel centre lies exactly on a shared edge the two triangles tie: the BVH gives it to
      // the lower id (as brute force does), Embree to either, and flat shading shows which.
      const std::vector<char> ties =
          shading == ShadingModel::flat ? pixel_centres_on_edges(scene, settings) : std::vector<char>{};
      EXPECT_LE(fraction_beyond_one_step(embree, bvh, ties), 0.001) << label;
      EXPECT_LE(fraction_beyond_one_step(embree, bvh), 0.01) << label << ", edge ties included";
      float brightest = 0.0f;
      for (const Vec3& p : embree.pixels) brightest = std::max(brightest, max_component(p));
      EXPECT_GT(brightest, 0.1f) << label << " is lit (the comparison means something)";
    }
}

// The path tracer's hits, shadow rays and bounces through either accelerator: the same seed gives
// the same paths as long as every ray finds the same triangle, so a few samples already agree.
TEST(AcceleratorImages, PathTracerDrawsTheCornellBoxAlikeOnEmbreeAndTheBvh) {
  if (!embree_available()) GTEST_SKIP() << "built without Embree";
  const Scene scene = make_builtin_scene("cornell");
  RenderSettings settings = scene.settings;
  settings.width = 80;
  settings.height = 60;
  settings.backend = Backend::path;
  settings.samples_per_pixel = 4;
  settings.max_depth = 3;
  settings.threads = 2;
  settings.accelerator = Accelerator::bvh;
  const Image bvh = render_path(scene, settings).image;
  settings.accelerator = Accelerator::embree;
  const Image embree = render_path(scene, settings).image;
  EXPECT_LE(fraction_beyond_one_step(embree, bvh), 0.01);
}

}  // namespace
