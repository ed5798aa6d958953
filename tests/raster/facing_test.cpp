// Facing and culling: clockwise on screen is a back face; cull = back drops it; the fragment's
// front_facing flag says which side is seen; row 0 is the top of the picture.
#include <gtest/gtest.h>

#include "raster_testing.hpp"
#include "shadelab/raster/raster.hpp"
#include "shadelab/scene/primitives.hpp"

namespace {

using namespace raster_testing;

// Red for a front face, green for a back face.
struct FacingShader {
  static constexpr int varying_count = 0;
  Vec4 vertex(const VertexInput& in, Varyings<0>&) const { return Vec4(in.position, 1.0f); }
  Vec3 fragment(const Varyings<0>&, const FragmentContext& ctx) const {
    return ctx.front_facing ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  }
};

constexpr int kSize = 16;
const Vec3 kFront(1, 0, 0), kBack(0, 1, 0), kNone(0.0f);

Image draw_facing(const TriangleSoup& soup, CullMode cull) {
  RenderTarget target(kSize, kSize);
  DrawOptions options;
  options.cull = cull;
  draw(FacingShader{}, soup.view(), target, options);
  return target.colour;
}

int count(const Image& image, Vec3 colour) {
  int n = 0;
  for (const Vec3& c : image.pixels) n += c == colour;
  return n;
}

TEST(Facing, CounterClockwiseIsFrontClockwiseIsBack) {
  // Counter-clockwise in NDC (y up): a front face.
  TriangleSoup ccw, cw;
  ccw.add(Vec3(-0.8f, -0.8f, 0), Vec3(0.8f, -0.8f, 0), Vec3(0.0f, 0.8f, 0));
  cw.add(Vec3(-0.8f, -0.8f, 0), Vec3(0.0f, 0.8f, 0), Vec3(0.8f, -0.8f, 0));
  for (CullMode cull : {CullMode::none, CullMode::back}) {
    const Image front = draw_facing(ccw, cull);
    EXPECT_GT(count(front, kFront), 50);
    EXPECT_EQ(count(front, kBack), 0);
  }
  const Image back = draw_facing(cw, CullMode::none);
  EXPECT_GT(count(back, kBack), 50);
  EXPECT_EQ(count(back, kFront), 0);
  EXPECT_EQ(count(draw_facing(cw, CullMode::back), kNone), kSize * kSize);  // culled: nothing drawn
  // Same pixels either way.
  const Image front = draw_facing(ccw, CullMode::none);
  for (std::size_t i = 0; i < front.pixels.size(); ++i) EXPECT_EQ(front.pixels[i] == kNone, back.pixels[i] == kNone);
}

TEST(Facing, RowZeroIsTheTopAndNdcYPointsUp) {
  // A triangle in the upper half of NDC (y > 0) lands in the upper rows of the image.
  TriangleSoup soup;
  soup.add(Vec3(-0.5f, 0.25f, 0), Vec3(0.5f, 0.25f, 0), Vec3(0.0f, 0.75f, 0));
  const Image image = draw_facing(soup, CullMode::none);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      if (image.at(x, y) != kNone) {
        EXPECT_LT(y, kSize / 2) << "pixel (" << x << ", " << y << ")";
      }
  EXPECT_EQ(image.at(8, 4), kFront);  // NDC (0.0625, 0.4375)
}

Scene plane_scene(Vec3 eye) {
  Scene scene;
  scene.camera.eye = eye;
  scene.camera.target = Vec3(0.0f);
  scene.camera.up = Vec3(0, 0, -1);
  scene.materials.push_back(Material{});
  scene.meshes.push_back(make_plane(Vec2(2.0f)));
  scene.objects.push_back(Object{0, 0, Mat4(1.0f)});
  scene.lights.push_back(Light{PointLight{Vec3(0, 3, 0), 100.0f, Vec3(1.0f)}});
  return scene;
}

TEST(Facing, ScenePlaneSeenFromBelowIsABackFace) {
  RenderSettings settings;
  settings.width = settings.height = kSize;
  settings.background = Vec3(0.25f);
  settings.cull = CullMode::back;
  const Image above = render_raster(plane_scene(Vec3(0, 3, 0)), settings);
  const Image below = render_raster(plane_scene(Vec3(0, -3, 0)), settings);
  EXPECT_NE(above.at(kSize / 2, kSize / 2), settings.background);
  EXPECT_EQ(count(below, settings.background), kSize * kSize);
  settings.cull = CullMode::none;
  EXPECT_NE(render_raster(plane_scene(Vec3(0, -3, 0)), settings).at(kSize / 2, kSize / 2), settings.background);
}

}  // namespace
