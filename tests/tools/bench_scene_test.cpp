// tests/tools/bench_scene_test.cpp — bench/scenes/ holds the benchmark scene of docs/performance.md:
// each file is benchmark_torus_scene() at its size and light count, field by field and pixel for pixel.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "shadelab/render/render.hpp"
#include "shadelab/scene/load.hpp"
#include "shadelab/tools/bench.hpp"
#include "support/support.hpp"

namespace shadelab {
namespace {

std::string bench_scene(const std::string& name) {
  return test::data_path("../../bench/scenes/" + name).lexically_normal().string();
}

int enabled_lights(const Scene& s) {
  int n = 0;
  for (const Light& l : s.lights) n += l.enabled ? 1 : 0;
  return n;
}

void expect_same_scene(const Scene& file, const Scene& code, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(file.triangle_count(), code.triangle_count());
  EXPECT_EQ(file.camera.eye, code.camera.eye);
  EXPECT_EQ(file.camera.target, code.camera.target);
  EXPECT_EQ(file.camera.fov_y, code.camera.fov_y);
  EXPECT_EQ(file.camera.near, code.camera.near);
  EXPECT_EQ(file.camera.far, code.camera.far);
  const RenderSettings &f = file.settings, &c = code.settings;
  EXPECT_EQ(f.width, 1920);
  EXPECT_EQ(f.height, 1080);
  EXPECT_EQ(f.lighting, LightingModel::gl);
  EXPECT_EQ(f.shading, c.shading);
  EXPECT_EQ(f.cull, CullMode::back);
  EXPECT_EQ(f.cull, c.cull);
  EXPECT_TRUE(f.local_viewer && c.local_viewer);
  EXPECT_FALSE(f.two_sided || c.two_sided);
  EXPECT_EQ(f.ambient, Vec3(0.1f));
  EXPECT_EQ(f.ambient, c.ambient);
  EXPECT_EQ(f.background, Vec3(0.0f));
  ASSERT_EQ(file.materials.size(), 1u);
  EXPECT_EQ(file.materials[0].front.diffuse, Vec3(0.8f, 0.5f, 0.25f));
  EXPECT_EQ(file.materials[0].front.ambient, code.materials[0].front.ambient);
  EXPECT_EQ(file.materials[0].front.specular, Vec3(0.5f));
  EXPECT_EQ(file.materials[0].front.shininess, 32.0f);
  ASSERT_EQ(file.lights.size(), 8u);
  EXPECT_EQ(enabled_lights(file), enabled_lights(code));
  for (std::size_t k = 0; k < 8; ++k) {
    const auto& a = std::get<GlLight>(file.lights[k].source);
    const auto& b = std::get<GlLight>(code.lights[k].source);
    EXPECT_EQ(file.lights[k].enabled, code.lights[k].enabled) << k;
    // θk = π/3 + kπ/4 on a circle of radius 3 at height 2.5.
    const double theta = std::acos(-1.0) / 3.0 + static_cast<double>(k) * std::acos(-1.0) / 4.0;
    EXPECT_NEAR(a.position.x, 3.0 * std::cos(theta), 1e-6) << k;
    EXPECT_NEAR(a.position.z, 3.0 * std::sin(theta), 1e-6) << k;
    EXPECT_EQ(a.position.y, 2.5f);
    EXPECT_EQ(a.position.w, 1.0f);
    EXPECT_LT(glm::length(Vec4(a.position - b.position)), 1e-6f) << k;
    EXPECT_EQ(a.diffuse, b.diffuse) << k;
    EXPECT_EQ(a.specular, a.diffuse) << k;
    EXPECT_LT(glm::length(a.ambient - 0.05f * a.diffuse), 1e-7f) << k;
    EXPECT_EQ(a.attenuation, Vec3(1.0f, 0.0f, 0.0f)) << k;
  }
  EXPECT_EQ(std::get<GlLight>(file.lights[0].source).diffuse, Vec3(1.0f));
  // And the same picture (small, both shading models), up to the last bits of the lights' numbers (the
  // files write 9 digits of cos θk, and 0.0125 where the code has 0.05f · 0.25f).
  for (ShadingModel shading : {ShadingModel::gouraud, ShadingModel::phong}) {
    RenderSettings s = c;
    s.width = 96;
    s.height = 54;
    s.shading = shading;
    const Image a = render(file, s), b = render(code, s);
    float worst = 0.0f;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) worst = std::max(worst, max_component(glm::abs(a.pixels[i] - b.pixels[i])));
    EXPECT_LT(worst, 1e-5f) << to_string(shading);
  }
}

TEST(BenchScenes, EachFileIsTheBenchmarkTorus) {
  for (const TorusSize& size : kBenchTorusSizes)
    for (int lights : {1, 8}) {
      const std::string name = "torus-" + std::to_string(lights) + "L-" + size.name + ".json";
      const Scene file = load_scene_file(bench_scene(name));
      EXPECT_EQ(file.triangle_count(), 2u * static_cast<std::size_t>(size.segments_u) * static_cast<std::size_t>(size.segments_v));
      expect_same_scene(file, benchmark_torus_scene(size.segments_u, size.segments_v, lights), name);
    }
  const Scene headline = load_scene_file(bench_scene("torus-8L.json"));
  EXPECT_EQ(headline.triangle_count(), 100000u);
  expect_same_scene(headline, benchmark_torus_scene(400, 125, 8), "torus-8L.json");
}

TEST(BenchScenes, SizesAreTenThousandToAMillionTriangles) {
  EXPECT_EQ(benchmark_torus_scene(100, 50).triangle_count(), 10000u);
  EXPECT_EQ(benchmark_torus_scene(400, 125).triangle_count(), 100000u);
  EXPECT_EQ(benchmark_torus_scene(1000, 500).triangle_count(), 1000000u);
}

}  // namespace
}  // namespace shadelab
