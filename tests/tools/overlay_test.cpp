// tests/tools/overlay_test.cpp — overlays on tiny images, pixel by pixel: an orthographic camera one
// world unit per pixel, so that every projected point is known by hand. World (X, Y) on the plane z = 0
// lands at window (X + W/2, H/2 − Y); pixel (x, y) has its centre at window (x + ½, y + ½).
#include <cmath>

#include <gtest/gtest.h>

#include "shadelab/core/error.hpp"
#include "shadelab/tools/overlay.hpp"

namespace shadelab {
namespace {

constexpr Vec3 kPicture{0.1f, 0.1f, 0.1f};

// The world point of the plane z = 0 at window (wx, wy) of a size × size picture.
Vec3 at_window(int size, float wx, float wy, float z = 0.0f) {
  return Vec3(wx - 0.5f * size, 0.5f * size - wy, z);
}

Scene pixel_scene(int size) {
  Scene s;
  s.camera.projection_type = Projection::orthographic;
  s.camera.eye = Vec3(0.0f, 0.0f, 5.0f);
  s.camera.target = Vec3(0.0f);
  s.camera.height = static_cast<float>(size);
  s.settings.width = s.settings.height = size;
  s.materials = {Material{}};
  return s;
}

// One triangle with its corners at the given window positions, normals `normal`.
Mesh triangle(int size, std::array<Vec2, 3> window, Vec3 normal = Vec3(0.0f, 0.0f, 1.0f), float z = 0.0f) {
  Mesh m;
  for (Vec2 w : window) m.positions.push_back(at_window(size, w.x, w.y, z));
  m.normals.assign(3, normal);
  m.indices = {0, 1, 2};
  return m;
}

// A 16 × 16 picture with one triangle whose corners are the centres of pixels (2, 2), (12, 2), (2, 12).
Scene one_triangle() {
  Scene s = pixel_scene(16);
  s.meshes = {triangle(16, {Vec2(2.5f, 2.5f), Vec2(12.5f, 2.5f), Vec2(2.5f, 12.5f)})};
  s.objects = {Object{0, 0, Mat4(1.0f)}};
  return s;
}

Image overlaid(const Scene& scene, const std::string& list) {
  Image picture(scene.settings.width, scene.settings.height, kPicture);
  draw_overlays(picture, scene, scene.settings, parse_overlay_list(list));
  return picture;
}

TEST(Overlay, WireframeEdgesLandOnTheirPixels) {
  const Image image = overlaid(one_triangle(), "wireframe");
  for (int k = 2; k <= 12; ++k) {
    EXPECT_EQ(image.at(k, 2), overlay_colour::wireframe) << "top edge through the centres of row 2, x = " << k;
    EXPECT_EQ(image.at(2, k), overlay_colour::wireframe) << "left edge, y = " << k;
    EXPECT_EQ(image.at(14 - k, k), overlay_colour::wireframe) << "the diagonal, x = " << 14 - k;
  }
  // A pixel whose centre is a whole pixel or more from every edge keeps the picture.
  for (auto [x, y] : {std::pair{5, 5}, std::pair{4, 6}, std::pair{0, 0}, std::pair{15, 15}, std::pair{13, 13}, std::pair{2, 14}})
    EXPECT_EQ(image.at(x, y), kPicture) << x << "," << y;
  // Half a pixel off an edge: half covered (anti-aliased).
  const Vec3 half = kPicture + 0.5f * (overlay_colour::wireframe - kPicture);
  Image line(8, 4, kPicture);
  draw_line(line, Vec2(0.5f, 2.0f), Vec2(7.5f, 2.0f), overlay_colour::wireframe);
  EXPECT_NEAR(glm::length(line.at(3, 1) - half), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(line.at(3, 2) - half), 0.0f, 1e-6f);
  EXPECT_EQ(line.at(3, 0), kPicture);
  // Over a transparent pixel (coverage 0) a line makes the pixel as opaque as the line covers it.
  line.alpha.assign(line.pixels.size(), 0.0f);
  draw_line(line, Vec2(0.5f, 0.5f), Vec2(7.5f, 0.5f), overlay_colour::wireframe);
  EXPECT_EQ(line.alpha[line.index(3, 0)], 1.0f);
  EXPECT_EQ(line.at(3, 0), overlay_colour::wireframe);
}

TEST(Overlay, HiddenEdgesAreNotDrawn) {
  Scene scene = one_triangle();
  // A nearer triangle covering every pixel right of window x = 8, its only edge in the picture at x = 8.
  scene.meshes.push_back(triangle(16, {Vec2(8.0f, -100.0f), Vec2(8.0f, 100.0f), Vec2(200.0f, 0.0f)}, Vec3(0, 0, 1), 1.0f));
  scene.objects.push_back(Object{1, 0, Mat4(1.0f)});
  const Image image = overlaid(scene, "wireframe");
  for (int x = 2; x <= 6; ++x) EXPECT_EQ(image.at(x, 2), overlay_colour::wireframe) << x;
  for (int x = 10; x <= 12; ++x) EXPECT_EQ(image.at(x, 2), kPicture) << "behind the nearer triangle: " << x;
  for (int y = 0; y < 16; ++y) EXPECT_GT(image.at(7, y).b, 0.5f) << "the nearer triangle's own edge: " << y;
}

TEST(Overlay, VerticesAreDots) {
  const Image image = overlaid(one_triangle(), "vertices");
  EXPECT_EQ(image.at(2, 2), overlay_colour::vertex);
  EXPECT_EQ(image.at(12, 2), overlay_colour::vertex);
  EXPECT_EQ(image.at(2, 12), overlay_colour::vertex);
  EXPECT_EQ(image.at(3, 2), overlay_colour::vertex) << "a dot of radius 2.5";
  EXPECT_EQ(image.at(6, 2), kPicture);
  EXPECT_EQ(image.at(7, 7), kPicture);
}

// Whiskers run along the vertex normals: +X goes right on the screen, +Y up.
TEST(Overlay, NormalWhiskersPointAlongTheNormals) {
  for (const auto& [normal, step] : {std::pair{Vec3(1, 0, 0), std::pair{1, 0}}, std::pair{Vec3(0, 1, 0), std::pair{0, -1}}}) {
    Scene scene = pixel_scene(64);
    scene.meshes = {triangle(64, {Vec2(20.5f, 20.5f), Vec2(60.5f, 20.5f), Vec2(20.5f, 60.5f)}, normal)};
    scene.objects = {Object{0, 0, Mat4(1.0f)}};
    const Image image = overlaid(scene, "normals");
    // 0.04 of the scene's diagonal (56.6): 2.26 pixels from (20, 20).
    const auto [dx, dy] = step;
    EXPECT_EQ(image.at(20 + 2 * dx, 20 + 2 * dy), overlay_colour::normal) << normal.x << normal.y;
    EXPECT_EQ(image.at(20 - 2 * dx, 20 - 2 * dy), kPicture) << "not the other way";
    EXPECT_EQ(image.at(20 + 2 * dy, 20 + 2 * dx), kPicture) << "not sideways";
    EXPECT_EQ(image.at(20 + 5 * dx, 20 + 5 * dy), kPicture) << "short";
  }
}

TEST(Overlay, ALightMarkerAtTheLightsProjection) {
  Scene scene = one_triangle();
  scene.lights = {Light{PointLight{at_window(16, 8.5f, 8.5f, 2.0f)}}};  // over the centre of pixel (8, 8)
  const Image image = overlaid(scene, "lights");
  EXPECT_EQ(image.at(8, 8), overlay_colour::light) << "the cross's centre";
  EXPECT_EQ(image.at(10, 8), overlay_colour::light) << "its arm";
  EXPECT_EQ(image.at(8, 6), overlay_colour::light);
  EXPECT_EQ(image.at(14, 8), overlay_colour::light) << "the ring, radius 6";
  EXPECT_EQ(image.at(8, 14), overlay_colour::light);
  EXPECT_EQ(image.at(11, 11), kPicture) << "between cross and ring";
  EXPECT_EQ(image.at(1, 1), kPicture);

  // A light behind the camera has no marker.
  scene.lights = {Light{PointLight{Vec3(0.0f, 0.0f, 50.0f)}}};
  const Image behind = overlaid(scene, "lights");
  for (const Vec3& p : behind.pixels) EXPECT_EQ(p, kPicture);
}

TEST(Overlay, ASpotLightsConeIsOutlined) {
  Scene scene = pixel_scene(33);
  scene.camera.eye = Vec3(0.0f, 10.0f, 0.0f);  // from above, looking down the cone: world +X is right
  scene.camera.up = Vec3(0.0f, 0.0f, -1.0f);
  Mesh floor;
  floor.positions = {Vec3(-16, -2, -16), Vec3(16, -2, -16), Vec3(0, -2, 16)};
  floor.normals.assign(3, Vec3(0, 1, 0));
  floor.indices = {0, 1, 2};
  scene.meshes = {floor};
  scene.objects = {Object{0, 0, Mat4(1.0f)}};
  SpotLight spot;
  spot.position = Vec3(0.0f, 4.0f, 0.0f);
  spot.direction = Vec3(0.0f, -1.0f, 0.0f);
  spot.cutoff = 45.0f;
  scene.lights = {Light{spot}};
  const Image image = overlaid(scene, "lights");
  // The base circle at the scene's centre, (0, −2, 0), 6 below the light: radius 6·tan 45° = 6 around the
  // window centre (16.5, 16.5). Pixel (21, 19) is 0.17 from it, on no line from the apex.
  const Vec3 rim = image.at(21, 19);
  EXPECT_LT(glm::length(rim - overlay_colour::light), glm::length(rim - kPicture)) << "on the rim";
  EXPECT_EQ(image.at(22, 16), overlay_colour::light) << "where a line from the apex meets the rim";
  EXPECT_EQ(image.at(18, 18), kPicture) << "inside the rim, off the lines";
  EXPECT_EQ(image.at(5, 20), kPicture) << "outside the rim";
}

// A plane facing the camera, a light up and to the right at 45°: N = V = +Z, L = (1, 0, 1)/√2,
// R = (−1, 0, 1)/√2, H = normalize(L + V).
TEST(Overlay, PixelVectorsAtAPointOfAPlane) {
  Scene scene = pixel_scene(64);
  scene.meshes = {triangle(64, {Vec2(-10, -10), Vec2(140, -10), Vec2(-10, 140)})};
  scene.objects = {Object{0, 0, Mat4(1.0f)}};
  const Vec3 p = at_window(64, 20.5f, 30.5f);
  scene.lights = {Light{PointLight{p + Vec3(3.0f, 0.0f, 3.0f)}}};
  scene.settings.lighting = LightingModel::phong;
  const PixelVectors at = pixel_vectors(scene, scene.settings, 20, 30);
  const float r = 1.0f / std::sqrt(2.0f);
  EXPECT_NEAR(glm::length(at.position - p), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::length(at.normal - Vec3(0, 0, 1)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(at.to_eye - Vec3(0, 0, 1)), 0.0f, 1e-6f);
  ASSERT_EQ(at.lights.size(), 1u);
  EXPECT_NEAR(glm::length(at.lights[0].to_light - Vec3(r, 0, r)), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::length(at.lights[0].reflected - Vec3(-r, 0, r)), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::length(at.lights[0].half - glm::normalize(Vec3(r, 0, r + 1))), 0.0f, 1e-5f);

  // Drawn 0.15 of the view's height long (9.6 pixels): L goes right on the screen by 9.6·cos 45° = 6.8
  // pixels, R as far left; N and V point straight at the camera (a point on the screen).
  Image picture(64, 64, kPicture);
  draw_overlays(picture, scene, scene.settings, parse_overlay_list("light-vectors=20,30"));
  // H lies in the plane of L and V, so on the screen it runs along L, shorter (9.6·0.383 = 3.7 pixels),
  // drawn over it.
  int l_right = 0, l_left = 0;
  for (int y = 28; y <= 32; ++y)
    for (int x = 0; x < 64; ++x) (x > 22 ? l_right : l_left) += picture.at(x, y) == overlay_colour::arrow_l;
  EXPECT_GT(l_right, 0);
  EXPECT_EQ(l_left, 0);
  EXPECT_LT(glm::length(picture.at(22, 30) - overlay_colour::arrow_h), 0.1f) << "H, by the pixel's white ring";
  EXPECT_EQ(picture.at(15, 30), overlay_colour::arrow_r);
  EXPECT_EQ(picture.at(20, 20), kPicture);
  EXPECT_THROW(pixel_vectors(scene, scene.settings, 64, 0), InputError) << "outside the picture";
  scene.meshes = {triangle(64, {Vec2(0, 0), Vec2(4, 0), Vec2(0, 4)})};
  EXPECT_THROW(pixel_vectors(scene, scene.settings, 40, 40), InputError) << "a pixel that sees the background";
}

TEST(Overlay, ParsesTheOverlayList) {
  const OverlayRequest r = parse_overlay_list("wireframe,light-vectors=3,4,lights");
  EXPECT_TRUE(r.wireframe && r.lights && !r.vertices && !r.normals);
  ASSERT_TRUE(r.light_vectors);
  EXPECT_EQ(*r.light_vectors, std::pair(3, 4));
  for (const char* bad : {"wire", "light-vectors=3", "light-vectors=3,x", "wireframe,", ""})
    EXPECT_THROW(parse_overlay_list(bad), InputError) << bad;
  RenderSettings s;
  s.width = 10, s.height = 5;
  EXPECT_THROW(check_overlay(parse_overlay_list("light-vectors=3,5"), s), InputError);
  EXPECT_NO_THROW(check_overlay(parse_overlay_list("light-vectors=9,4"), s));
}

}  // namespace
}  // namespace shadelab
