// tests/scene/framing_test.cpp — frame_camera fills the picture: for an elongated box, a sphere and a
// flat plane, seen from many directions through perspective and orthographic cameras, every vertex
// projects inside the 5% margin, the extent touches it on the tighter axis, and it is centred; the
// named views look from the directions framing.hpp states.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scene_test_helpers.hpp"
#include "shadelab/core/transform.hpp"
#include "shadelab/scene/framing.hpp"
#include "shadelab/scene/primitives.hpp"

namespace shadelab {
namespace {

Scene scene_of(Mesh mesh, const Mat4& transform, int width, int height, Projection projection) {
  Scene s;
  s.name = "framing test";
  s.settings.width = width;
  s.settings.height = height;
  s.camera.projection_type = projection;
  s.materials.push_back(Material{});
  s.meshes.push_back(std::move(mesh));
  s.objects.push_back(Object{0, 0, transform});
  return s;
}

// Where the vertices land: their NDC extent, and whether all lie between the near and far planes.
struct Extent {
  double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x, min_y = min_x, max_y = -min_x;
  bool between_planes = true;
  double largest() const { return std::max({-min_x, max_x, -min_y, max_y}); }
};

Extent ndc_extent(const Scene& scene) {
  const Camera& c = scene.camera;
  const float aspect = static_cast<float>(scene.settings.width) / static_cast<float>(scene.settings.height);
  const Mat4 view = c.view(), projection = c.projection(aspect);
  Extent e;
  for (const Vec3& p : scene.meshes[0].positions) {
    const Vec4 eye = view * Vec4(transform_point(scene.objects[0].transform, p), 1.0f);
    const Vec4 clip = projection * eye;
    const double x = clip.x / clip.w, y = clip.y / clip.w;
    e.min_x = std::min(e.min_x, x);
    e.max_x = std::max(e.max_x, x);
    e.min_y = std::min(e.min_y, y);
    e.max_y = std::max(e.max_y, y);
    e.between_planes = e.between_planes && -eye.z > c.near && -eye.z < c.far;
  }
  return e;
}

struct Model {
  std::string name;
  Mesh mesh;
  Mat4 transform;
};

std::vector<Model> models() {
  // Off the origin and turned, so the bounds' centre is not the projected extent's centre.
  const Mat4 box = translate(Vec3(5.0f, -3.0f, 2.0f)) * rotate(20.0f, Vec3(0.0f, 1.0f, 0.0f)) *
                   scale(Vec3(4.0f, 0.5f, 1.0f));
  return {{"elongated box", make_cube(2.0f), box},
          {"sphere", make_sphere(3.0f, 32, 16), translate(Vec3(10.0f, -2.0f, 4.0f))},
          {"flat plane", make_plane(Vec2(3.0f, 1.0f)), translate(Vec3(-1.0f, 0.5f, 0.0f))}};
}

std::vector<ViewDirection> directions() {
  return {kThreeQuarterView, {0, 0}, {90, 10}, {0, 90}, {0, -90}, {45, 35.264}, {200, -40}, {-120, 70}};
}

constexpr double kTolerance = 1e-4;  // float matrices and a bisection

TEST(FrameCamera, EveryVertexInsideTheMarginTouchingItAndCentred) {
  for (const Projection projection : {Projection::perspective, Projection::orthographic})
    for (const auto& [width, height] : {std::pair{800, 600}, std::pair{300, 600}, std::pair{640, 160}})
      for (const Model& m : models())
        for (const ViewDirection& d : directions()) {
          Scene scene = scene_of(m.mesh, m.transform, width, height, projection);
          frame_camera(scene, d);
          const Extent e = ndc_extent(scene);
          SCOPED_TRACE(m.name + (projection == Projection::orthographic ? ", orthographic" : ", perspective") + ", " +
                       std::to_string(width) + "x" + std::to_string(height) + ", azimuth " +
                       std::to_string(d.azimuth) + ", elevation " + std::to_string(d.elevation));
          EXPECT_TRUE(e.between_planes);
          EXPECT_LE(e.largest(), kFramingFill + kTolerance);  // inside the margin ...
          EXPECT_NEAR(e.largest(), kFramingFill, kTolerance);  // ... and touching it on one axis
          EXPECT_NEAR(e.max_x + e.min_x, 0.0, 2 * kTolerance);  // centred
          EXPECT_NEAR(e.max_y + e.min_y, 0.0, 2 * kTolerance);
          EXPECT_EQ(scene.camera.projection_type, projection);
        }
}

TEST(FrameCamera, NearAndFarHugTheModel) {
  Scene scene = scene_of(make_sphere(1.0f), Mat4(1.0f), 800, 600, Projection::perspective);
  frame_camera(scene);
  const double distance = glm::length(scene.camera.eye - scene.camera.target);
  EXPECT_GT(scene.camera.near, 0.9 * (distance - 1.0));
  EXPECT_LT(scene.camera.far, 1.1 * (distance + 1.0));
}

TEST(FrameCamera, SceneWithoutGeometryKeepsItsCamera) {
  Scene scene;
  const Camera before = scene.camera;
  frame_camera(scene, {0, 90});
  EXPECT_EQ(scene.camera.eye, before.eye);
  EXPECT_EQ(scene.camera.target, before.target);
}

// The eye's direction from the target and the picture's up and right, as framing.hpp states them.
struct Expected {
  const char* name;
  Vec3 to_eye, up, right;
};

TEST(NamedViews, LookFromTheStatedDirections) {
  const float s = 1.0f / std::sqrt(3.0f);
  const Vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  const Expected views[] = {{"front", z, y, x},   {"back", -z, y, -x},  {"right", x, y, -z},        {"left", -x, y, z},
                            {"top", y, -z, x},    {"bottom", -y, z, x}, {"iso", Vec3(s, s, s), {}, {}}};
  for (const Expected& v : views) {
    SCOPED_TRACE(v.name);
    const std::optional<ViewDirection> d = named_view(v.name);
    ASSERT_TRUE(d.has_value());
    Scene scene = scene_of(make_cube(), Mat4(1.0f), 800, 600, Projection::perspective);
    frame_camera(scene, *d);
    const Camera& c = scene.camera;
    EXPECT_TRUE(test::near_vec(glm::normalize(c.eye - c.target), v.to_eye, 1e-5f));
    if (v.up == Vec3(0.0f)) continue;
    EXPECT_TRUE(test::near_vec(glm::normalize(c.up), v.up, 1e-5f));
    EXPECT_TRUE(test::near_vec(glm::normalize(glm::cross(c.target - c.eye, c.up)), v.right, 1e-5f));
  }
  EXPECT_NEAR(named_view("iso")->azimuth, 45.0, 1e-12);
  EXPECT_NEAR(named_view("iso")->elevation, 35.264, 1e-3);
  EXPECT_FALSE(named_view("x").has_value());
  EXPECT_FALSE(named_view("Front").has_value());
}

TEST(NamedViews, AzimuthAndElevationPlaceTheEye) {
  Scene scene = scene_of(make_cube(), Mat4(1.0f), 800, 600, Projection::perspective);
  frame_camera(scene, ViewDirection{90.0, 10.0});
  const Vec3 to_eye = glm::normalize(scene.camera.eye - scene.camera.target);
  EXPECT_TRUE(test::near_vec(to_eye, Vec3(std::cos(radians(10.0f)), std::sin(radians(10.0f)), 0.0f), 1e-5f));
}

}  // namespace
}  // namespace shadelab
