// tests/render/renderer_test.cpp — the prepared scene: its frames equal the back ends' one-shot renders
// across camera moves, light and material edits and back-end switches, and it builds each piece of
// per-scene work once, again only after an edit that invalidates it.
//
// The reference is each back end called directly on the edited scene as it was given (render_raster,
// render_ray, render_path: each completes the meshes, loads the textures and builds its BVH or shadow
// maps itself), so a Renderer that kept stale data — maps of the old lights, a world without the new
// normal map's tangents — draws a different picture.
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "ray/ray_test_helpers.hpp"
#include "shadelab/core/error.hpp"
#include "shadelab/raster/raster.hpp"
#include "shadelab/ray/path_tracer.hpp"
#include "shadelab/ray/ray_caster.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/ray/radiosity.hpp"
#include "shadelab/render/renderer.hpp"
#include "shadelab/scene/load.hpp"

namespace shadelab {
namespace {

using ray_test::add_material;
using ray_test::add_object;
using ray_test::add_point_light;

Image back_end(const Scene& scene, const RenderSettings& settings) {
  switch (settings.backend) {
    case Backend::raster: return render_raster(scene, settings);
    case Backend::ray: return render_ray(scene, settings);
    case Backend::path: return render_path(scene, settings).image;
    case Backend::radiosity: {  // the solution, drawn by the rasterizer as baked vertex light
      Scene baked = solve_radiosity(scene, settings).baked;
      RenderSettings draw = settings;
      draw.backend = Backend::raster;
      draw.lighting = LightingModel::baked;
      draw.shading = ShadingModel::gouraud;
      draw.shadows = false;
      return render_raster(baked, draw);
    }
  }
  return {};
}



bool same_bytes(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height && a.pixels.size() == b.pixels.size() &&
         std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(Vec3)) == 0 && a.alpha == b.alpha;
}

// The radiosity solution does not depend on the camera: a prepared scene solves once for every frame of a
// flight, and each frame is the solution drawn from that frame's camera.
TEST(Renderer, RadiosityIsSolvedOnceForEveryCamera) {
  Scene scene = make_builtin_scene("cornell");
  RenderSettings settings = scene.settings;
  settings.width = settings.height = 24;
  settings.backend = Backend::radiosity;
  settings.patch_size = 0.6f;
  settings.threads = 2;
  Renderer renderer(scene);
  const Image first = renderer.render(settings);
  Camera turned = scene.camera;
  turned.eye = Vec3(1.5f, 1.2f, 3.5f);
  renderer.set_camera(turned);
  const Image second = renderer.render(settings);
  EXPECT_EQ(renderer.preparation_counts().radiosity_solutions, 1);
  EXPECT_TRUE(same_bytes(first, back_end(scene, settings)));
  scene.camera = turned;
  EXPECT_TRUE(same_bytes(second, back_end(scene, settings)));
  EXPECT_FALSE(same_bytes(first, second));
  settings.patch_size = 0.5f;  // another patch size is another solution
  renderer.render(settings);
  EXPECT_EQ(renderer.preparation_counts().radiosity_solutions, 2);
}

// A normal map of bumps (tangent-space normals, linear) and a checker colour map, written once.
struct Maps {
  std::string colour, normal;
};
Maps write_maps() {
  const auto dir = test::output_dir();
  Image colour(16, 16), normal(16, 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      colour.at(x, y) = ((x / 4 + y / 4) % 2) ? Vec3(0.9f, 0.8f, 0.3f) : Vec3(0.2f, 0.4f, 0.8f);
      const Vec3 n = glm::normalize(Vec3(std::sin(0.8f * x), std::cos(0.8f * y), 2.0f));
      normal.at(x, y) = (n + 1.0f) * 0.5f;
    }
  Maps maps{(dir / "renderer_colour.png").string(), (dir / "renderer_normal.png").string()};
  write_image(maps.colour, colour);
  write_image(maps.normal, normal, EncodeSettings{0.0f, OutputEncoding::linear});
  return maps;
}

// A textured sphere, a floor without normals (the back ends complete it), a mirrored torus; a point
// light and a gl light, so that shadows fall on the floor.
Scene lab_scene(const Maps& maps) {
  Scene s = ray_test::small_scene(48, 36);
  s.camera.eye = Vec3(0.5f, 1.6f, 3.4f);
  s.camera.target = Vec3(0.0f, -0.1f, 0.0f);
  s.settings.ambient = Vec3(0.1f);
  s.settings.shadows = true;
  s.settings.samples_per_pixel = 2;
  s.settings.max_depth = 2;
  const auto textured = add_material(s, Vec3(0.8f), Vec3(0.4f), 30.0f, Vec3(0.0f), Vec3(0.2f));
  s.materials[textured].front.diffuse_map = maps.colour;
  s.materials[textured].back = s.materials[textured].front;
  const auto plain = add_material(s, Vec3(0.6f, 0.6f, 0.5f), Vec3(0.2f), 12.0f, Vec3(0.0f), Vec3(0.1f));
  add_object(s, make_sphere(0.5f, 24, 12), textured, translate(Vec3(-0.3f, 0.0f, 0.0f)));
  Mesh floor = make_plane(Vec2(4.0f), 3, 3);
  floor.normals.clear();
  add_object(s, floor, plain, translate(Vec3(0.0f, -0.55f, 0.0f)));
  add_object(s, make_torus(0.3f, 0.1f, 24, 12), textured,
             translate(Vec3(0.6f, 0.1f, -0.2f)) * rotate(60.0f, Vec3(1, 0, 0)) * scale(Vec3(-1.0f, 1.0f, 1.0f)));
  add_point_light(s, Vec3(1.5f, 3.0f, 2.0f), 250.0f);
  GlLight gl;
  gl.position = Vec4(-2.0f, 2.5f, 1.0f, 1.0f);
  gl.diffuse = gl.specular = Vec3(0.6f, 0.5f, 0.4f);
  s.lights.push_back(Light{gl});
  return s;
}

// Every back end and shading model on the renderer and on the reference scene, byte for byte.
void expect_frames_equal(Renderer& renderer, const Scene& reference, const std::string& step) {
  for (Backend backend : {Backend::raster, Backend::ray, Backend::path})
    for (ShadingModel shading : {ShadingModel::flat, ShadingModel::gouraud, ShadingModel::phong}) {
      if (backend == Backend::path && shading != ShadingModel::phong) continue;
      for (LightingModel lighting : {LightingModel::blinn_phong, LightingModel::gl}) {
        RenderSettings settings = reference.settings;
        settings.backend = backend;
        settings.shading = shading;
        settings.lighting = lighting;
        const std::string what = step + ", " + std::string(to_string(backend)) + ", " + std::string(to_string(shading)) +
                                 ", " + std::string(to_string(lighting));
        EXPECT_TRUE(same_bytes(renderer.render(settings), back_end(reference, settings))) << what;
      }
    }
}

TEST(Renderer, FramesEqualTheBackEndsAcrossCameraLightAndMaterialEdits) {
  const Maps maps = write_maps();
  Scene reference = lab_scene(maps);
  Renderer renderer(reference);
  expect_frames_equal(renderer, reference, "first frame");

  const Camera first = reference.camera;
  reference.camera.eye = Vec3(-1.8f, 1.0f, 2.6f);
  renderer.set_camera(reference.camera);
  expect_frames_equal(renderer, reference, "camera moved");

  std::get<PointLight>(reference.lights[0].source).position = Vec3(-1.0f, 2.0f, 2.5f);
  reference.lights[1].enabled = false;
  renderer.set_lights(reference.lights);
  expect_frames_equal(renderer, reference, "lights moved and switched off");

  reference.materials[1].front.diffuse = Vec3(0.2f, 0.7f, 0.3f);
  reference.materials[0].front.normal_map = maps.normal;  // the world now needs tangents
  renderer.set_materials(reference.materials);
  expect_frames_equal(renderer, reference, "materials edited, a normal map added");

  reference.camera = first;
  renderer.set_camera(first);
  reference.settings.two_sided = true;
  reference.settings.cull = CullMode::back;
  expect_frames_equal(renderer, reference, "camera back, two-sided, culled");
}

TEST(Renderer, SupersampledFramesEqualRender) {
  const Maps maps = write_maps();
  Scene scene = lab_scene(maps);
  Renderer renderer(scene);
  for (Backend backend : {Backend::raster, Backend::ray}) {
    RenderSettings settings = scene.settings;
    settings.backend = backend;
    settings.samples = 4;
    settings.transparent = true;
    EXPECT_TRUE(same_bytes(renderer.render(settings), render(scene, settings))) << to_string(backend);
  }
}

Scene torus_scene() {
  Scene s = ray_test::small_scene(40, 30);
  s.camera.eye = Vec3(0.0f, 1.5f, 2.5f);
  add_object(s, make_torus(1.0f, 0.4f, 32, 16), add_material(s, Vec3(0.8f, 0.5f, 0.25f), Vec3(0.5f), 32.0f));
  add_point_light(s, Vec3(2.0f, 3.0f, 2.0f), 200.0f);
  return s;
}

TEST(Renderer, BuildsTheWorldOnceAcrossRayFrames) {
  Scene scene = torus_scene();
  Renderer renderer(scene);
  RenderSettings ray = scene.settings;
  ray.backend = Backend::ray;
  ray.shadows = true;
  for (int frame = 0; frame < 6; ++frame) {
    Camera c = scene.camera;
    const float a = 0.4f * static_cast<float>(frame);
    c.eye = Vec3(2.5f * std::sin(a), 1.5f, 2.5f * std::cos(a));
    renderer.set_camera(c);
    renderer.render(ray);
  }
  RenderSettings path = ray;
  path.backend = Backend::path;
  path.samples_per_pixel = 1;
  renderer.render(path);
  ray.samples = 4;
  ray.shading = ShadingModel::flat;
  renderer.render(ray);
  EXPECT_EQ(renderer.preparation_counts().world_builds, 1);
  EXPECT_EQ(renderer.preparation_counts().mesh_completions, 1);
  EXPECT_EQ(renderer.preparation_counts().texture_loads, 1);
  EXPECT_EQ(renderer.preparation_counts().shadow_map_builds, 0);  // no shadowed raster frame yet

  // A material's colour invalidates nothing; new lights invalidate the shadow maps only.
  std::vector<Material> materials = scene.materials;
  materials[0].front.diffuse = Vec3(0.1f, 0.9f, 0.1f);
  renderer.set_materials(materials);
  renderer.render(ray);
  EXPECT_EQ(renderer.preparation_counts().world_builds, 1);
  EXPECT_EQ(renderer.preparation_counts().texture_loads, 1);
}

TEST(Renderer, BuildsShadowMapsAgainOnlyForNewLights) {
  Scene scene = torus_scene();
  Renderer renderer(scene);
  RenderSettings raster = scene.settings;
  raster.shadows = true;
  renderer.prepare(raster);
  EXPECT_EQ(renderer.preparation_counts().shadow_map_builds, 1);
  Camera c = scene.camera;
  c.eye = Vec3(-2.0f, 1.0f, 1.0f);
  renderer.set_camera(c);
  renderer.render(raster);
  raster.width = 64;
  renderer.render(raster);
  EXPECT_EQ(renderer.preparation_counts().shadow_map_builds, 1);
  EXPECT_EQ(renderer.preparation_counts().world_builds, 0);  // the rasterizer needs no BVH

  std::vector<Light> lights = scene.lights;
  std::get<PointLight>(lights[0].source).position = Vec3(-2.0f, 3.0f, 0.0f);
  renderer.set_lights(lights);
  renderer.render(raster);
  EXPECT_EQ(renderer.preparation_counts().shadow_map_builds, 2);
}

TEST(Renderer, RejectsBadIndicesAndAnotherMaterialCount) {
  Scene scene = torus_scene();
  scene.objects[0].material = 3;
  EXPECT_THROW(Renderer{scene}, InputError);
  scene.objects[0].material = 0;
  Renderer renderer(scene);
  EXPECT_THROW(renderer.set_materials({}), InputError);
  RenderSettings bad = scene.settings;
  bad.width = 0;
  EXPECT_THROW(renderer.render(bad), InputError);
}

// An object's mesh index is checked before anything reads the mesh through it (counting the scene's
// triangles did, past the end of the meshes): one clear error naming the object.
TEST(Renderer, RejectsAMeshIndexOutOfRangeBeforeReadingTheMesh) {
  Scene scene = torus_scene();
  scene.objects[0].mesh = 7;
  try {
    Renderer renderer(scene);
    FAIL() << "no error for mesh index 7 of " << scene.meshes.size() << " meshes";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("objects[0]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mesh index 7 is out of range"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace shadelab
