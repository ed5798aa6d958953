// Golden images of the built-in scenes. Tolerance: a pixel fails when a channel of its 8-bit sRGB
// value differs by more than 2 steps, and at most 0.1% of the pixels may fail. On failure the actual
// render and a diff image (x8) are written to the test's output folder. Regenerate on purpose with
// SHADELAB_UPDATE_GOLDEN=1 (then look at every image before committing it).
#include <gtest/gtest.h>

#include "shadelab/render/render.hpp"
#include "shadelab/scene/load.hpp"
#include "support/support.hpp"

namespace {

using namespace shadelab;

struct GoldenCase {
  const char* scene;
  LightingModel lighting;
  ShadingModel shading;
};

class Golden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesTheReference) {
  const GoldenCase& c = GetParam();
  const Scene scene = make_builtin_scene(c.scene);
  RenderSettings settings = scene.settings;
  settings.width = 200;
  settings.height = 150;
  settings.lighting = c.lighting;
  settings.shading = c.shading;
  const std::string name =
      std::string(c.scene) + "-" + std::string(to_string(c.lighting)) + "-" + std::string(to_string(c.shading));
  EXPECT_TRUE(test::matches_golden(render(scene, settings), name));
}

INSTANTIATE_TEST_SUITE_P(
    BuiltinScenes, Golden,
    ::testing::Values(GoldenCase{"showcase", LightingModel::blinn_phong, ShadingModel::phong},
                      GoldenCase{"showcase", LightingModel::gl, ShadingModel::gouraud},
                      GoldenCase{"cornell", LightingModel::lambert, ShadingModel::flat},
                      GoldenCase{"cornell", LightingModel::phong, ShadingModel::phong},
                      GoldenCase{"spheres", LightingModel::blinn_phong, ShadingModel::gouraud},
                      GoldenCase{"spheres", LightingModel::phong, ShadingModel::phong}),
    [](const auto& info) {
      std::string n = std::string(info.param.scene) + "_" + std::string(to_string(info.param.lighting)) + "_" +
                      std::string(to_string(info.param.shading));
      for (char& ch : n)
        if (ch == '-') ch = '_';
      return n;
    });

}  // namespace
