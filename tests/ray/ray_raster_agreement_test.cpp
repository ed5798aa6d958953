// tests/ray/ray_raster_agreement_test.cpp — the ray back end against the rasterizer, picture for picture.
//
// Owns: the cross-check of render_ray against render_raster on every built-in scene and every
// lighting × shading combination. Must not touch: library code.
//
// Both back ends sample pixel centres through the same pinhole and call the same shade(); they must
// agree to one 8-bit step on at least 99.5% of the pixels. The rest may differ only on silhouettes,
// where the two decide coverage of a pixel centre lying (numerically) on an edge differently; each
// mismatching pixel is checked to be next to a change of object or of depth in the ray image (or, with
// flat shading, of triangle).
//
// The image is 96×73, not 96×72, on purpose: the Cornell box's camera looks straight down the middle
// of a symmetric room, so its wall/ceiling creases and the walls' quad diagonals project to 45° lines
// through the image centre, x − W/2 = ±(y − H/2). With W − H even those lines run exactly through pixel
// centres (at 96×72, (13.5, 1.5), (14.5, 2.5), ...), where the ray meets both surfaces at the same t and
// the rasterizer's fill rule and the ray's nearest-hit order legitimately choose different sides
// (34 pixels of 6912 there). With W − H odd no pixel centre lies on them.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "ray_test_helpers.hpp"
#include "shadelab/image/encode.hpp"
#include "shadelab/raster/raster.hpp"
#include "shadelab/ray/ray_caster.hpp"
#include "shadelab/ray/world.hpp"
#include "shadelab/scene/load.hpp"

namespace {

using namespace shadelab;
using namespace shadelab::ray_test;

struct Agreement {
  double fraction = 0.0;  // pixels within one step in every channel
  int mismatches = 0;
  int off_silhouette = 0;  // mismatches not next to an object or depth discontinuity
  Image diff;
  std::string examples;  // the first few mismatching pixels, for the failure message
};

// Which object and triangle each pixel centre sees (-1: background) and at what distance.
struct IdBuffer {
  std::vector<int> object;
  std::vector<int> triangle;
  std::vector<float> depth;
};
IdBuffer trace_ids(const Scene& scene, const RenderSettings& settings) {
  const WorldGeometry world = build_world_geometry(scene, settings.threads, settings.accelerator);
  IdBuffer ids;
  for (int y = 0; y < settings.height; ++y)
    for (int x = 0; x < settings.width; ++x) {
      const Ray r = camera_ray(scene.camera, settings.width, settings.height, x + 0.5f, y + 0.5f);
      const TriangleHit hit = world.accelerator.intersect(r, {settings.cull == CullMode::back});
      ids.object.push_back(hit.found() ? static_cast<int>(world.triangle_object[hit.triangle]) : -1);
      ids.triangle.push_back(hit.found() ? static_cast<int>(hit.triangle) : -1);
      ids.depth.push_back(hit.found() ? hit.t : 0.0f);
    }
  return ids;
}

Agreement compare(const Scene& scene, const RenderSettings& settings, const Image& ray, const Image& raster) {
  const EncodeSettings encoding{settings.exposure, OutputEncoding::srgb};
  const Image a = apply_encoding(ray, encoding), b = apply_encoding(raster, encoding);
  const IdBuffer ids = trace_ids(scene, settings);
  const std::vector<char> on_edge = pixel_centres_on_edges(scene, settings);
  const int w = settings.width, h = settings.height;
  Agreement result;
  result.diff = Image(w, h);
  int good = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int worst = 0;
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(int(quantize_8bit(a.at(x, y)[c])) - int(quantize_8bit(b.at(x, y)[c]))));
      // A flat-shaded pixel whose centre lies exactly on an edge may take either triangle's colour.
      if (worst <= 1 || (settings.shading == ShadingModel::flat && on_edge[static_cast<std::size_t>(y * w + x)])) {
        ++good;
        continue;
      }
      ++result.mismatches;
      result.diff.at(x, y) = Vec3(1.0f);
      const std::size_t i = static_cast<std::size_t>(y * w + x);
      if (result.mismatches <= 6) {
        char line[200];
        std::snprintf(line, sizeof line, "  (%d,%d) ray %d %d %d raster %d %d %d object %d t %.4f\n", x, y,
                      quantize_8bit(a.at(x, y).r), quantize_8bit(a.at(x, y).g), quantize_8bit(a.at(x, y).b),
                      quantize_8bit(b.at(x, y).r), quantize_8bit(b.at(x, y).g), quantize_8bit(b.at(x, y).b),
                      ids.object[i], ids.depth[i]);
        result.examples += line;
      }
      bool silhouette = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const std::size_t j = static_cast<std::size_t>(ny * w + nx);
          // With flat shading every triangle edge is a colour edge too.
          silhouette |= ids.object[j] != ids.object[i] ||
                        (settings.shading == ShadingModel::flat && ids.triangle[j] != ids.triangle[i]) ||
                        std::abs(ids.depth[j] - ids.depth[i]) > 0.05f * std::max(ids.depth[i], ids.depth[j]);
        }
      result.off_silhouette += !silhouette;
    }
  result.fraction = static_cast<double>(good) / (w * h);
  return result;
}

// Renders `settings` through both back ends and holds them to each other: at least 99.5% of pixels
// within 1/255 in every channel, and every other pixel on a silhouette. The images are saved when they
// disagree (or always, with SHADELAB_SAVE_IMAGES set). Returns the agreement for the caller to report.
// The ray side runs on the project's BVH, the reference (accelerator_image_test.cpp holds Embree to it).
Agreement expect_back_ends_agree(const Scene& scene, const RenderSettings& requested, const std::string& name,
                                 const std::filesystem::path& dir) {
  RenderSettings settings = requested;
  settings.accelerator = Accelerator::bvh;
  const Image ray = render_ray(scene, settings);
  const Image raster = render_raster(scene, settings);
  const Agreement agreement = compare(scene, settings, ray, raster);
  if (agreement.fraction < 0.995 || agreement.off_silhouette > 0 || std::getenv("SHADELAB_SAVE_IMAGES")) {
    save(ray, dir, name + "_ray");
    save(raster, dir, name + "_raster");
    save(agreement.diff, dir, name + "_diff");
  }
  EXPECT_GE(agreement.fraction, 0.995) << name << "; images in " << dir << "\n" << agreement.examples;
  EXPECT_EQ(agreement.off_silhouette, 0) << name << "; images in " << dir << "\n" << agreement.examples;
  return agreement;
}

class RayRasterAgreement : public ::testing::TestWithParam<std::string> {};

TEST_P(RayRasterAgreement, SamePictureForEveryLightingAndShadingModel) {
  const Scene scene = make_builtin_scene(GetParam());
  const auto dir = test::output_dir();
  double worst = 1.0;
  for (LightingModel lighting : {LightingModel::lambert, LightingModel::phong, LightingModel::blinn_phong, LightingModel::gl})
    for (ShadingModel shading : {ShadingModel::flat, ShadingModel::gouraud, ShadingModel::phong}) {
      RenderSettings settings = scene.settings;
      settings.width = 96;
      settings.height = 73;
      settings.lighting = lighting;
      settings.shading = shading;
      settings.threads = 2;
      const std::string name = std::string(to_string(lighting)) + "_" + std::string(to_string(shading));
      const Agreement agreement = expect_back_ends_agree(scene, settings, name, dir);
      std::printf("[ agree    ] %-8s %-22s %.4f of pixels within 1/255 (%d differ, %d off silhouettes)\n",
                  GetParam().c_str(), name.c_str(), agreement.fraction, agreement.mismatches, agreement.off_silhouette);
      worst = std::min(worst, agreement.fraction);
    }
  RecordProperty("worst_fraction", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(BuiltinScenes, RayRasterAgreement, ::testing::ValuesIn(builtin_scene_names()),
                         [](const auto& info) { return info.param; });

}  // namespace

namespace {

// What the built-in scenes do not show: a mirrored object (negative determinant: its triangles run
// clockwise on screen, so they are back faces), faces seen from behind with two-sided lighting and a
// back material, and back-face culling — both back ends must draw them alike.
TEST(RayRasterAgreementFaces, MirroredTwoSidedAndCulled) {
  Scene s = small_scene(96, 73);
  s.camera.eye = Vec3(0.5f, 0.6f, 4.0f);
  s.camera.target = Vec3(0.0f, 0.0f, 0.0f);
  s.settings.ambient = Vec3(0.1f);
  const auto two_tone = add_material(s, Vec3(0.8f, 0.7f, 0.2f), Vec3(0.4f), 20.0f, Vec3(0.0f), Vec3(0.2f));
  s.materials[two_tone].back.diffuse = Vec3(0.1f, 0.3f, 0.9f);
  s.materials[two_tone].back.ambient = Vec3(0.0f, 0.1f, 0.3f);
  // A torus mirrored in x (and turned so that its inside shows), and a tilted plane seen partly from below.
  add_object(s, make_torus(0.8f, 0.3f, 32, 16), two_tone,
             translate(Vec3(-0.9f, 0.2f, 0.0f)) * rotate(60.0f, Vec3(1, 0, 0)) * scale(Vec3(-1.0f, 1.0f, 1.0f)));
  add_object(s, make_plane(Vec2(1.6f), 3, 3), two_tone, translate(Vec3(0.9f, 0.1f, 0.0f)) * rotate(-100.0f, Vec3(1, 0.3f, 0)));
  add_object(s, make_sphere(0.5f, 16, 8), two_tone, translate(Vec3(0.2f, -0.6f, 0.8f)) * scale(Vec3(1.0f, -1.0f, 1.0f)));
  add_point_light(s, Vec3(1.0f, 3.0f, 3.0f), 400.0f);
  add_point_light(s, Vec3(-1.0f, -2.0f, 1.0f), 150.0f);
  const auto dir = test::output_dir();
  for (bool two_sided : {false, true})
    for (CullMode cull : {CullMode::none, CullMode::back})
      for (LightingModel lighting : {LightingModel::blinn_phong, LightingModel::gl})
        for (ShadingModel shading : {ShadingModel::flat, ShadingModel::gouraud, ShadingModel::phong}) {
          RenderSettings settings = s.settings;
          settings.two_sided = two_sided;
          settings.cull = cull;
          settings.lighting = lighting;
          settings.shading = shading;
          const std::string name = std::string(two_sided ? "two_sided_" : "one_sided_") + std::string(to_string(cull)) +
                                   "_" + std::string(to_string(lighting)) + "_" + std::string(to_string(shading));
          expect_back_ends_agree(s, settings, name, dir);
        }
}

}  // namespace

namespace {

// Brick-like maps, written as 8-bit PNGs at test time: a colour map (sRGB), a height map (grey, bevelled
// bricks) and the tangent-space normal map of that height (green up).
struct BrickMaps {
  std::string colour, height, normal;
};
BrickMaps write_brick_maps(const std::filesystem::path& dir) {
  constexpr int kSize = 64;
  // Height: 1 on a brick, falling smoothly to 0 in the mortar; bricks 16×8 texels, rows offset by half.
  auto height = [](float x, float y) {
    const float row = std::floor(y / 8.0f);
    const float bx = std::fmod(x + (std::fmod(row, 2.0f) != 0.0f ? 8.0f : 0.0f), 16.0f);
    const float by = std::fmod(y, 8.0f);
    const float edge = std::min(std::min(bx, 16.0f - bx), std::min(by, 8.0f - by));
    const float t = glm::clamp((edge - 0.5f) / 1.5f, 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
  };
  Image colour(kSize, kSize), grey(kSize, kSize), normal(kSize, kSize);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const float fx = x + 0.5f, fy = y + 0.5f;
      const float h = height(fx, fy);
      const float shade = 0.85f + 0.15f * std::sin(3.0f * std::floor(fx / 16.0f) + 7.0f * std::floor(fy / 8.0f));
      colour.at(x, y) = glm::mix(Vec3(0.75f, 0.72f, 0.65f), shade * Vec3(0.62f, 0.24f, 0.16f), h);
      grey.at(x, y) = Vec3(h);
      // Image rows run down, v runs up: ∂h/∂v = −∂h/∂row.
      const float dhdu = (height(fx + 1.0f, fy) - height(fx - 1.0f, fy)) * 0.5f;
      const float dhdv = -(height(fx, fy + 1.0f) - height(fx, fy - 1.0f)) * 0.5f;
      const Vec3 n = glm::normalize(Vec3(-2.0f * dhdu, -2.0f * dhdv, 1.0f));
      normal.at(x, y) = (n + 1.0f) * 0.5f;
    }
  BrickMaps maps{(dir / "bricks.png").string(), (dir / "bricks_height.png").string(), (dir / "bricks_normal.png").string()};
  write_image(maps.colour, colour);  // sRGB-encoded, as a painted texture is
  write_image(maps.height, grey, EncodeSettings{0.0f, OutputEncoding::linear});
  write_image(maps.normal, normal, EncodeSettings{0.0f, OutputEncoding::linear});
  return maps;
}

// Textures, bump and normal maps and vertex colours: the two back ends sample the same texels at the same
// mip levels (the rasterizer's exact screen derivatives, the ray caster's ray differentials) and must
// agree as closely as on untextured scenes.
TEST(RayRasterAgreementTextures, TexturedBumpMappedAndNormalMapped) {
  const auto dir = test::output_dir();
  const BrickMaps maps = write_brick_maps(dir);
  Scene s = small_scene(96, 73);
  s.camera.eye = Vec3(0.6f, 1.4f, 3.6f);
  s.camera.target = Vec3(0.0f, -0.1f, 0.0f);
  s.settings.ambient = Vec3(0.15f);
  const auto bumped = add_material(s, Vec3(0.9f), Vec3(0.3f), 24.0f, Vec3(0.0f), Vec3(0.3f));
  s.materials[bumped].front.diffuse_map = maps.colour;
  s.materials[bumped].front.bump_map = maps.height;
  s.materials[bumped].front.bump_scale = 0.01f;
  s.materials[bumped].back = s.materials[bumped].front;
  const auto normal_mapped = add_material(s, Vec3(0.8f), Vec3(0.5f), 40.0f, Vec3(0.0f), Vec3(0.2f));
  s.materials[normal_mapped].front.diffuse_map = maps.colour;
  s.materials[normal_mapped].front.normal_map = maps.normal;
  s.materials[normal_mapped].back = s.materials[normal_mapped].front;
  const auto plain = add_material(s, Vec3(0.7f), Vec3(0.2f), 16.0f, Vec3(0.0f), Vec3(0.2f));
  add_object(s, make_plane(Vec2(3.0f), 2, 2), bumped, translate(Vec3(0.0f, -0.6f, 0.0f)));
  add_object(s, make_sphere(0.55f, 32, 16), normal_mapped, translate(Vec3(-0.35f, 0.0f, 0.0f)) * rotate(90.0f, Vec3(0, 1, 0)));
  Mesh cube = make_cube(0.6f);  // vertex colours, no maps
  for (std::size_t v = 0; v < cube.positions.size(); ++v) cube.colors.push_back(glm::abs(cube.normals[v]) * 0.7f + 0.3f);
  add_object(s, cube, plain, translate(Vec3(0.75f, -0.3f, 0.2f)) * rotate(30.0f, Vec3(0, 1, 0)));
  // A mirrored, normal-mapped torus: tangents turn around with the mirror.
  add_object(s, make_torus(0.3f, 0.1f, 32, 16), normal_mapped,
             translate(Vec3(0.5f, 0.35f, -0.5f)) * rotate(70.0f, Vec3(1, 0, 0)) * scale(Vec3(-1.0f, 1.0f, 1.0f)));
  add_point_light(s, Vec3(1.5f, 3.0f, 2.5f), 300.0f);
  s.lights.push_back(Light{DirectionalLight{Vec3(0.5f, -1.0f, -0.3f), Vec3(1.0f), 0.8f}});
  for (LightingModel lighting : {LightingModel::lambert, LightingModel::phong, LightingModel::blinn_phong, LightingModel::gl})
    for (ShadingModel shading : {ShadingModel::flat, ShadingModel::gouraud, ShadingModel::phong}) {
      RenderSettings settings = s.settings;
      settings.lighting = lighting;
      settings.shading = shading;
      const std::string name = std::string(to_string(lighting)) + "_" + std::string(to_string(shading));
      const Agreement agreement = expect_back_ends_agree(s, settings, name, dir);
      std::printf("[ agree    ] textured %-22s %.4f of pixels within 1/255 (%d differ, %d off silhouettes)\n",
                  name.c_str(), agreement.fraction, agreement.mismatches, agreement.off_silhouette);
    }
}

}  // namespace
