// The built-in shaders through render_raster: flat, Gouraud and Phong shading, a user's shader against
// the built-in one, and images identical bit for bit whatever the number of threads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "raster_testing.hpp"
#include "shadelab/core/transform.hpp"
#include "shadelab/image/io.hpp"
#include "shadelab/raster/raster.hpp"
#include "shadelab/raster/shaders.hpp"
#include "shadelab/scene/primitives.hpp"
#include "shadelab/shading/lighting.hpp"
#include "support/support.hpp"

namespace {

using namespace raster_testing;

Material make_material(Vec3 diffuse, Vec3 specular, float shininess, Vec3 ambient = Vec3(0.0f)) {
  Material m;
  m.front.diffuse = diffuse;
  m.front.specular = specular;
  m.front.shininess = shininess;
  m.front.ambient = ambient;
  m.back = m.front;
  return m;
}

// Sphere, torus (10 000 triangles: several setup chunks), cube and floor under two lights.
Scene busy_scene() {
  Scene scene;
  scene.camera.eye = Vec3(0.5f, 2.5f, 6.0f);
  scene.camera.target = Vec3(0.0f, 0.3f, 0.0f);
  scene.materials = {make_material(Vec3(0.8f, 0.2f, 0.2f), Vec3(0.6f), 40, Vec3(0.2f)),
                     make_material(Vec3(0.2f, 0.7f, 0.3f), Vec3(0.3f), 10, Vec3(0.2f)),
                     make_material(Vec3(0.6f), Vec3(0.0f), 1, Vec3(0.2f))};
  scene.meshes = {make_sphere(0.8f, 32, 16), make_torus(1.0f, 0.3f, 100, 50), make_cube(0.8f), make_plane(Vec2(8.0f), 4, 4)};
  scene.objects = {Object{0, 0, translate(Vec3(-1.2f, 0.8f, 0.0f))},
                   Object{1, 1, translate(Vec3(1.0f, 0.6f, 0.0f)) * rotate(60, Vec3(1, 0, 0))},
                   Object{2, 0, translate(Vec3(0.0f, 0.4f, 1.5f)) * rotate(30, Vec3(0, 1, 0))},
                   Object{3, 2, Mat4(1.0f)}};
  scene.lights = {Light{PointLight{Vec3(-2, 4, 3), 400.0f, Vec3(1.0f)}},
                  Light{DirectionalLight{Vec3(1, -1, -0.5f), Vec3(0.3f, 0.3f, 0.4f), 1.0f}}};
  return scene;
}

TEST(RenderRaster, BitForBitIdenticalWhateverTheNumberOfThreads) {
  const Scene scene = busy_scene();
  for (ShadingModel shading : {ShadingModel::flat, ShadingModel::gouraud, ShadingModel::phong}) {
    RenderSettings settings;
    settings.width = 200;  // not a multiple of the tile size
    settings.height = 150;
    settings.shading = shading;
    settings.threads = 1;
    const Image reference = render_raster(scene, settings);
    for (int threads : {2, 3, 7}) {
      settings.threads = threads;
      const Image image = render_raster(scene, settings);
      ASSERT_EQ(image.pixels.size(), reference.pixels.size());
      EXPECT_EQ(std::memcmp(image.pixels.data(), reference.pixels.data(), image.pixels.size() * sizeof(Vec3)), 0)
          << to_string(shading) << " with " << threads << " threads";
    }
  }
}

// The lecture's quad: two triangles, a point light just above the centre, a strong, sharp highlight.
Scene highlight_quad() {
  Scene scene;
  scene.camera.eye = Vec3(0, 3, 0);
  scene.camera.target = Vec3(0.0f);
  scene.camera.up = Vec3(0, 0, -1);
  scene.materials = {make_material(Vec3(0.3f), Vec3(1.0f), 100)};
  scene.meshes = {make_plane(Vec2(2.0f))};
  scene.objects = {Object{0, 0, Mat4(1.0f)}};
  scene.lights = {Light{PointLight{Vec3(0, 0.3f, 0), 20.0f, Vec3(1.0f)}}};
  return scene;
}

TEST(RenderRaster, PhongShadingShowsTheHighlightGouraudMissesIt) {
  const Scene scene = highlight_quad();
  RenderSettings settings;
  settings.width = settings.height = 65;  // pixel 32 is sampled at the image centre
  settings.ambient = Vec3(0.0f);
  settings.shading = ShadingModel::phong;
  const Image phong = render_raster(scene, settings);
  settings.shading = ShadingModel::gouraud;
  const Image gouraud = render_raster(scene, settings);

  // The quad spans about ±25 pixels around the centre; (10, 10) is near a corner.
  const float centre = phong.at(32, 32).x, corner = phong.at(10, 10).x;
  EXPECT_GT(centre, 20.0f * corner) << "Phong shading: the highlight at the centre";
  // Gouraud: lit only at the four corners, which are lit alike; the centre is their interpolation.
  std::vector<ShadingLight> lights = prepare_lights(scene.lights);
  const ShadingContext context = make_shading_context(scene, settings, lights);
  const Vec3 at_vertex = shade(context, SurfacePoint{Vec3(1, 0, 1), Vec3(0, 1, 0), true}, scene.materials[0]);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(gouraud.at(32, 32)[i], at_vertex[i], 1e-4f * at_vertex[i]);
    EXPECT_NEAR(gouraud.at(10, 10)[i], at_vertex[i], 1e-4f * at_vertex[i]);
  }
  EXPECT_LT(gouraud.at(32, 32).x, 0.1f * centre);
}

// The lecture's vertex and pixel shader, written out as a user would, without shade(): Blinn-Phong with
// L = (ρd/π)·max(N·L, 0)·I/d² + (ρs/π)·(N·H)^32·I/d² (where N·L > 0), I = Φ/4π.
struct LectureBlinnPhongShader {
  static constexpr int varying_count = 6;  // world position, world normal
  Mat4 model_view_projection;
  Mat4 model;
  Mat3 normal_matrix;
  Vec3 light_position, light_intensity, eye;  // I = Φ/4π
  Vec3 diffuse, specular;

  Vec4 vertex(const VertexInput& in, Varyings<6>& out) const {
    out.set(0, Vec3(model * Vec4(in.position, 1.0f)));
    out.set(3, glm::normalize(normal_matrix * in.normal));
    return model_view_projection * Vec4(in.position, 1.0f);
  }
  Vec3 fragment(const Varyings<6>& in, const FragmentContext&) const {
    const Vec3 p = in.vec3(0);
    const Vec3 n = glm::normalize(in.vec3(3));
    const Vec3 to_light = light_position - p;
    const float d2 = glm::dot(to_light, to_light);
    const Vec3 l = to_light / std::sqrt(d2);
    const Vec3 v = glm::normalize(eye - p);
    const Vec3 h = glm::normalize(l + v);
    const float n_dot_l = glm::dot(n, l);
    const Vec3 irradiance_scale = light_intensity / d2;
    Vec3 colour = diffuse / kPi * std::max(n_dot_l, 0.0f) * irradiance_scale;
    if (n_dot_l > 0.0f) colour += specular / kPi * std::pow(std::max(glm::dot(n, h), 0.0f), 32.0f) * irradiance_scale;
    return colour;
  }
};

TEST(RenderRaster, UserLectureShaderMatchesBuiltInBlinnPhong) {
  Scene scene;
  scene.camera.eye = Vec3(0.0f, 1.5f, 4.0f);
  scene.camera.target = Vec3(0.0f, 0.2f, 0.0f);
  scene.materials = {make_material(Vec3(0.7f, 0.4f, 0.2f), Vec3(0.5f), 32)};
  scene.meshes = {make_sphere(1.0f, 24, 12), make_plane(Vec2(5.0f), 2, 2)};
  scene.objects = {Object{0, 0, translate(Vec3(0, 0.5f, 0)) * scale(Vec3(1.0f, 0.8f, 1.2f))},
                   Object{1, 0, translate(Vec3(0, -0.5f, 0))}};
  const PointLight light{Vec3(1.5f, 3.0f, 2.0f), 60.0f, Vec3(1.0f, 0.9f, 0.8f)};
  scene.lights = {Light{light}};
  RenderSettings settings;
  settings.width = 96;
  settings.height = 72;
  settings.ambient = Vec3(0.0f);
  settings.lighting = LightingModel::blinn_phong;
  settings.shading = ShadingModel::phong;
  const Image built_in = render_raster(scene, settings);

  RenderTarget target(settings.width, settings.height, settings.background);
  const Mat4 view_projection = scene.camera.projection(96.0f / 72.0f) * scene.camera.view();
  for (const Object& object : scene.objects) {
    const LectureBlinnPhongShader shader{view_projection * object.transform, object.transform,
                                         normal_matrix(object.transform), light.position,
                                         light.power / (4.0f * kPi) * light.color, scene.camera.eye,
                                         scene.materials[0].front.diffuse, scene.materials[0].front.specular};
    draw(shader, view_of(scene.meshes[object.mesh]), target);
  }
  int lit = 0;
  for (int y = 0; y < settings.height; ++y)
    for (int x = 0; x < settings.width; ++x) {
      for (int i = 0; i < 3; ++i)
        ASSERT_NEAR(target.colour.at(x, y)[i], built_in.at(x, y)[i], 1e-4f) << "pixel (" << x << ", " << y << ")";
      lit += built_in.at(x, y).x > 0.05f;
    }
  EXPECT_GT(lit, settings.width * settings.height / 4);
}

// One triangle with three different vertex normals, facing the camera on +z.
Scene tilted_normal_triangle(LightingModel lighting) {
  Scene scene;
  scene.camera.eye = Vec3(0, 0, 3);
  scene.camera.target = Vec3(0.0f);
  Mesh mesh;
  mesh.positions = {Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(0, 1, 0)};
  mesh.normals = {glm::normalize(Vec3(-0.5f, -0.3f, 1)), glm::normalize(Vec3(0.6f, -0.2f, 1)),
                  glm::normalize(Vec3(0.1f, 0.7f, 1))};
  mesh.indices = {0, 1, 2};
  scene.meshes = {mesh};
  Material material = make_material(Vec3(0.6f, 0.5f, 0.4f), Vec3(0.4f), 8, Vec3(0.1f));
  material.back.diffuse = Vec3(0.1f, 0.2f, 0.9f);
  scene.materials = {material};
  scene.objects = {Object{0, 0, Mat4(1.0f)}};
  if (lighting == LightingModel::gl) {
    GlLight gl;
    gl.position = Vec4(-1, 2, 2, 1);
    gl.diffuse = Vec3(0.9f);
    gl.specular = Vec3(1.0f);
    scene.lights = {Light{gl}};
  } else {
    scene.lights = {Light{PointLight{Vec3(-1, 2, 2), 50.0f, Vec3(1.0f)}}};
  }
  return scene;
}

// Every covered pixel is `expected` (within float rounding); returns how many were covered.
int expect_all_pixels(const Image& image, Vec3 background, Vec3 expected) {
  int covered = 0;
  for (const Vec3& c : image.pixels) {
    if (c == background) continue;
    ++covered;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i], expected[i], 1e-6f);
    EXPECT_EQ(c, image.pixels[image.index(16, 18)]);  // one colour, exactly
  }
  return covered;
}

TEST(RenderRaster, FlatShadingLightsTheCentroidWithTheGeometricNormal) {
  const Scene scene = tilted_normal_triangle(LightingModel::blinn_phong);
  RenderSettings settings;
  settings.width = settings.height = 32;
  settings.background = Vec3(-1.0f);
  settings.shading = ShadingModel::flat;
  const Image image = render_raster(scene, settings);
  std::vector<ShadingLight> lights = prepare_lights(scene.lights);
  const ShadingContext context = make_shading_context(scene, settings, lights);
  const Vec3 centroid = (scene.meshes[0].positions[0] + scene.meshes[0].positions[1] + scene.meshes[0].positions[2]) / 3.0f;
  const Vec3 expected = shade(context, SurfacePoint{centroid, Vec3(0, 0, 1), true}, scene.materials[0]);
  EXPECT_GT(expect_all_pixels(image, settings.background, expected), 100);
  // Not what the vertex normals would give.
  const Vec3 at_vertex = shade(context, SurfacePoint{centroid, scene.meshes[0].normals[2], true}, scene.materials[0]);
  EXPECT_GT(glm::length(at_vertex - expected), 1e-3f);
}

TEST(RenderRaster, GlFlatShadingTakesTheColourOfTheLastVertex) {
  Scene scene = tilted_normal_triangle(LightingModel::gl);
  RenderSettings settings;
  settings.width = settings.height = 32;
  settings.background = Vec3(-1.0f);
  settings.lighting = LightingModel::gl;
  settings.shading = ShadingModel::flat;
  settings.local_viewer = true;
  const Mesh& mesh = scene.meshes[0];
  std::vector<ShadingLight> lights = prepare_lights(scene.lights);
  ShadingContext context = make_shading_context(scene, settings, lights);
  const Vec3 last = shade(context, SurfacePoint{mesh.positions[2], mesh.normals[2], true}, scene.materials[0]);
  const Vec3 first = shade(context, SurfacePoint{mesh.positions[0], mesh.normals[0], true}, scene.materials[0]);
  ASSERT_GT(glm::length(last - first), 1e-3f);
  EXPECT_GT(expect_all_pixels(render_raster(scene, settings), settings.background, last), 100);

  // Seen from behind with two-sided lighting: the back colour of the last vertex.
  scene.camera.eye = Vec3(0, 0, -3);
  settings.two_sided = true;
  context = make_shading_context(scene, settings, lights);
  const Vec3 back = shade(context, SurfacePoint{mesh.positions[2], mesh.normals[2], false}, scene.materials[0]);
  ASSERT_GT(glm::length(back - last), 1e-3f);
  EXPECT_GT(expect_all_pixels(render_raster(scene, settings), settings.background, back), 100);
}

TEST(RenderRaster, PicturesAreUprightAndWrittenForALook) {
  Scene scene = busy_scene();
  // A small red marker up and to the right: +y appears up, +x to the right.
  Material marker_material = make_material(Vec3(1, 0, 0), Vec3(0.0f), 1);
  marker_material.front.emission = marker_material.back.emission = Vec3(1, 0, 0);
  scene.materials.push_back(marker_material);
  scene.meshes.push_back(make_cube(0.3f));
  scene.objects.push_back(Object{4, 3, translate(Vec3(1.6f, 2.2f, 0.0f))});
  RenderSettings settings;
  settings.width = 320;
  settings.height = 240;
  settings.background = Vec3(0.05f, 0.05f, 0.1f);
  const std::filesystem::path dir = shadelab::test::output_dir();
  for (ShadingModel shading : {ShadingModel::flat, ShadingModel::gouraud, ShadingModel::phong}) {
    settings.shading = shading;
    const Image image = render_raster(scene, settings);
    write_image((dir / ("busy_" + std::string(to_string(shading)) + ".png")).string(), image);
    int marker = 0;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) {
        const Vec3 c = image.at(x, y);
        if (c.x > 0.5f && c.y < 0.05f && c.z < 0.05f && c.x > 5 * (c.y + c.z + 0.01f)) {
          ++marker;
          EXPECT_LT(y, image.height / 3) << "the marker above the scene must be in the top rows";
          EXPECT_GT(x, image.width / 2) << "the marker at +x must be right of centre";
        }
      }
    EXPECT_GT(marker, 20);
  }
}

}  // namespace
