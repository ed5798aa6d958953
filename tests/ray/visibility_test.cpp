// tests/ray/visibility_test.cpp — the one visibility predicate (ray/visibility.hpp): a 2 × 2 square one
// unit above the origin of a 10 × 10 floor shadows what lies straight above, not what lies off to the side.
#include <gtest/gtest.h>

#include <array>

#include "ray_test_helpers.hpp"
#include "shadelab/ray/visibility.hpp"

namespace shadelab {
namespace {

using ray_test::add_material;
using ray_test::add_object;
using ray_test::small_scene;

WorldGeometry floor_under_square() {
  Scene s = small_scene();
  const std::uint32_t grey = add_material(s, Vec3(0.5f));
  add_object(s, make_plane(Vec2(10.0f)), grey);
  add_object(s, make_plane(Vec2(2.0f)), grey, translate(Vec3(0.0f, 1.0f, 0.0f)));
  return build_world_geometry(s, 1);
}

ShadingLight point_light_at(Vec3 p) {
  ShadingLight l;
  l.position = Vec4(p, 1.0f);
  l.diffuse = l.specular = Vec3(1.0f);
  return l;
}

TEST(Visibility, ALightIsOccludedExactlyWhereTheSegmentCrossesTheSquare) {
  const WorldGeometry world = floor_under_square();
  const ShadowOrigin origin = flat_shadow_origin(Vec3(0.0f), Vec3(0.0f, 1.0f, 0.0f));
  // Straight above: the segment crosses y = 1 at x = 0, inside the square.
  EXPECT_FALSE(unoccluded(world, origin, 1.0f, point_light_at(Vec3(0.0f, 3.0f, 0.0f))));
  // Towards (4, 3, 0): it crosses y = 1 at x = 4/3, past the square's edge at x = 1.
  EXPECT_TRUE(unoccluded(world, origin, 1.0f, point_light_at(Vec3(4.0f, 3.0f, 0.0f))));
  // Under the floor: the surface itself is in the way.
  EXPECT_FALSE(unoccluded(world, origin, 1.0f, point_light_at(Vec3(0.0f, -3.0f, 0.0f))));
  // A point: one on the square's underside is seen; one above it is not (the square blocks the segment).
  EXPECT_TRUE(unoccluded(world, origin, 1.0f, Vec3(0.0f, 1.0f, 0.0f), Vec3(0.0f, -1.0f, 0.0f), 1.0f));
  EXPECT_FALSE(unoccluded(world, origin, 1.0f, Vec3(0.0f, 2.0f, 0.0f), Vec3(0.0f, -1.0f, 0.0f), 1.0f));
  EXPECT_TRUE(unoccluded(world, origin, 1.0f, Vec3(3.0f, 0.5f, 0.0f), Vec3(0.0f, 1.0f, 0.0f), 1.0f));
}

TEST(Visibility, LightVisibilityCastsNoRayForALightThatAddsNothing) {
  const WorldGeometry world = floor_under_square();
  const Vec3 p(0.0f), up(0.0f, 1.0f, 0.0f);
  const ShadowOrigin origin = flat_shadow_origin(p, up);
  const std::array<ShadingLight, 3> lights{point_light_at(Vec3(0.0f, 3.0f, 0.0f)), point_light_at(Vec3(4.0f, 3.0f, 0.0f)),
                                           point_light_at(Vec3(0.0f, -3.0f, 0.0f))};
  std::array<float, 3> visibility{};
  // Facing up: the light under the floor is behind the lit normal, so it stays 1 and casts no ray.
  EXPECT_EQ(light_visibility(world, origin, 1.0f, p, &up, lights, visibility), 2u);
  EXPECT_EQ(visibility, (std::array<float, 3>{0.0f, 1.0f, 1.0f}));
  // Without a normal to face, every light is tested, and the floor shadows the one under it.
  EXPECT_EQ(light_visibility(world, origin, 1.0f, p, nullptr, lights, visibility), 3u);
  EXPECT_EQ(visibility, (std::array<float, 3>{0.0f, 1.0f, 0.0f}));
}

}  // namespace
}  // namespace shadelab
