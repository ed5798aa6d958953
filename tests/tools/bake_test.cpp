// tests/tools/bake_test.cpp — bake_lighting's indirect light (tools/bake.hpp).
//
// Owns: library tests of the bake. Must not touch: library code.
#include <gtest/gtest.h>

#include "shadelab/scene/load.hpp"
#include "shadelab/tools/bake.hpp"

namespace {

using namespace shadelab;

// The light stored at the vertex nearest to p.
Vec3 baked_near(const Mesh& mesh, Vec3 p) {
  std::size_t best = 0;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    if (glm::length(mesh.positions[v] - p) < glm::length(mesh.positions[best] - p)) best = v;
  return mesh.colors[best];
}

// The Cornell box's ceiling faces away from the downward light: under lambert with no ambient it is black,
// and only the light bounced off the floor and the walls (the path tracer's indirect light) reaches it.
TEST(Bake, IndirectLightReachesTheCeilingThatTheLightCannot) {
  Scene scene = make_builtin_scene("cornell");
  RenderSettings settings = scene.settings;
  settings.lighting = LightingModel::lambert;
  settings.ambient = Vec3(0.0f);
  settings.threads = 2;
  BakeOptions options;
  options.shadows = true;
  options.max_depth = 0;
  const Vec3 ceiling(0.75f, 2.0f, 0.75f), floor(0.0f, 0.0f, 0.0f);
  const Mesh direct = bake_lighting(scene, settings, options).mesh;
  options.indirect = true;
  options.indirect_samples = 256;
  const Mesh both = bake_lighting(scene, settings, options).mesh;
  EXPECT_EQ(baked_near(direct, ceiling), Vec3(0.0f));
  EXPECT_GT(baked_near(both, ceiling).r, 0.02f);
  // The floor under the light is lit directly, and a little more with the bounces.
  EXPECT_GT(baked_near(direct, floor).r, 0.1f);
  EXPECT_GT(baked_near(both, floor).r, baked_near(direct, floor).r);
  EXPECT_EQ(both.triangle_count(), direct.triangle_count());  // the indirect light cuts nothing
}

}  // namespace
