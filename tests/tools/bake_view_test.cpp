// A bake is view-independent light: drawn from a camera the bake never saw, the baked vertex colours give
// the same picture as the scene lit with the same (diffuse) model and Gouraud shading from that camera.
#include <gtest/gtest.h>

#include <cmath>

#include "shadelab/image/encode.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/scene/load.hpp"
#include "shadelab/tools/bake.hpp"

namespace shadelab {
namespace {

TEST(BakeView, TheBakedSceneFromANewCameraEqualsTheLitDiffuseRenderWithinOneStep) {
  Scene lit = make_builtin_scene("showcase");
  RenderSettings settings = lit.settings;
  settings.width = 160;
  settings.height = 120;
  settings.lighting = LightingModel::lambert;  // S = 0: all of it is view-independent
  settings.shading = ShadingModel::gouraud;
  settings.two_sided = false;
  settings.cull = CullMode::back;
  BakeOptions options;
  options.max_depth = 0;  // the scene's own vertices: Gouraud lights exactly these
  const BakeResult baked = bake_lighting(lit, settings, options);
  ASSERT_GT(baked.mesh.triangle_count(), 0u);
  ASSERT_EQ(baked.mesh.colors.size(), baked.mesh.positions.size());

  // A camera the bake never saw: turned 70° about the target and raised.
  const Vec3 offset = lit.camera.eye - lit.camera.target;
  const float turn = 70.0f * 3.14159265f / 180.0f;
  lit.camera.eye = lit.camera.target + Vec3(std::cos(turn) * offset.x + std::sin(turn) * offset.z, offset.y * 1.3f,
                                            -std::sin(turn) * offset.x + std::cos(turn) * offset.z);

  Scene drawn;
  drawn.camera = lit.camera;
  drawn.meshes.push_back(baked.mesh);
  drawn.materials.push_back(Material{});
  drawn.objects.push_back(Object{0, 0, Mat4(1.0f)});
  RenderSettings baked_settings = settings;
  baked_settings.lighting = LightingModel::baked;

  const Image a = render(lit, settings), b = render(drawn, baked_settings);
  long within = 0, hits = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int va = static_cast<int>(std::lround(255.0f * std::clamp(linear_to_srgb(a.pixels[i][c]), 0.0f, 1.0f)));
      const int vb = static_cast<int>(std::lround(255.0f * std::clamp(linear_to_srgb(b.pixels[i][c]), 0.0f, 1.0f)));
      worst = std::max(worst, std::abs(va - vb));
    }
    within += worst <= 1;
    hits += a.pixels[i] != settings.background;
  }
  EXPECT_GT(hits, static_cast<long>(a.pixels.size() / 4));  // the camera sees the scene
  // Every pixel within one 8-bit step.
  EXPECT_EQ(within, static_cast<long>(a.pixels.size()))
      << (a.pixels.size() - static_cast<std::size_t>(within)) << " pixels differ by more than 1/255";
}

}  // namespace
}  // namespace shadelab
