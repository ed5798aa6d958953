// tests/scene/scene_json_test.cpp — JSON scene files that are right: every key of SCENE_FORMAT.md
// lands in its struct member; defaults; transforms.
#include <filesystem>
#include <variant>

#include "scene_test_helpers.hpp"
#include "shadelab/core/transform.hpp"
#include "shadelab/scene/load.hpp"
#include "support/support.hpp"

namespace shadelab {
namespace {

using test::near_vec;

std::string normal_path(const std::filesystem::path& p) { return p.lexically_normal().string(); }

TEST(SceneJson, FullExampleOfTheFormatLandsInEveryField) {
  const std::string path = test::data_path("scenes/full_example.json").string();
  const Scene scene = load_scene_file(path);
  EXPECT_EQ(scene.name, path);

  EXPECT_TRUE(near_vec(scene.camera.eye, Vec3(0, 1, 5)));
  EXPECT_TRUE(near_vec(scene.camera.target, Vec3(0, 0, 0)));
  EXPECT_TRUE(near_vec(scene.camera.up, Vec3(0, 1, 0)));
  EXPECT_FLOAT_EQ(scene.camera.fov_y, 45.0f);
  EXPECT_FLOAT_EQ(scene.camera.near, 0.1f);
  EXPECT_FLOAT_EQ(scene.camera.far, 100.0f);

  const RenderSettings& s = scene.settings;
  EXPECT_EQ(s.width, 800);
  EXPECT_EQ(s.height, 600);
  EXPECT_EQ(s.lighting, LightingModel::blinn_phong);
  EXPECT_EQ(s.shading, ShadingModel::phong);
  EXPECT_EQ(s.backend, Backend::raster);
  EXPECT_TRUE(near_vec(s.ambient, Vec3(0.2f)));
  EXPECT_TRUE(near_vec(s.background, Vec3(0.0f)));
  EXPECT_TRUE(s.local_viewer);  // not the default: the file set it
  EXPECT_FALSE(s.two_sided);
  EXPECT_EQ(s.cull, CullMode::none);
  EXPECT_FLOAT_EQ(s.exposure, 0.0f);
  EXPECT_EQ(s.output, OutputEncoding::srgb);  // given in the file, so it applies to every format

  // The material, its texture paths anchored at the scene's folder, and its back.
  const auto red_it = std::find_if(scene.materials.begin(), scene.materials.end(), [](const Material& m) { return m.name == "red"; });
  ASSERT_NE(red_it, scene.materials.end());
  const Material& red = *red_it;
  const std::filesystem::path folder = test::data_path("scenes");
  EXPECT_TRUE(near_vec(red.front.ambient, Vec3(0.2f, 0, 0)));
  EXPECT_TRUE(near_vec(red.front.diffuse, Vec3(0.8f, 0, 0)));
  EXPECT_TRUE(near_vec(red.front.specular, Vec3(1.0f)));
  EXPECT_FLOAT_EQ(red.front.shininess, 32.0f);
  EXPECT_TRUE(near_vec(red.front.emission, Vec3(0.0f)));
  EXPECT_EQ(red.front.diffuse_map, normal_path(folder / "bricks.png"));
  EXPECT_EQ(red.front.bump_map, normal_path(folder / "bricks_height.png"));
  EXPECT_FLOAT_EQ(red.front.bump_scale, 1.0f);
  EXPECT_EQ(red.front.normal_map, normal_path(folder / "bricks_normal.png"));
  EXPECT_TRUE(near_vec(red.back.diffuse, Vec3(0, 0, 0.8f)));
  EXPECT_TRUE(near_vec(red.back.ambient, red.front.ambient));  // the rest of the back is the front
  EXPECT_EQ(red.back.diffuse_map, red.front.diffuse_map);

  ASSERT_EQ(scene.lights.size(), 4u);
  const auto& point = std::get<PointLight>(scene.lights[0].source);
  EXPECT_TRUE(near_vec(point.position, Vec3(2, 4, 2)));
  EXPECT_FLOAT_EQ(point.power, 100.0f);
  EXPECT_TRUE(near_vec(point.color, Vec3(1.0f)));
  const auto& directional = std::get<DirectionalLight>(scene.lights[1].source);
  EXPECT_TRUE(near_vec(directional.direction, Vec3(-1, -1, -1)));
  EXPECT_FLOAT_EQ(directional.intensity, 1.0f);
  const auto& spot = std::get<SpotLight>(scene.lights[2].source);
  EXPECT_TRUE(near_vec(spot.position, Vec3(0, 3, 0)));
  EXPECT_TRUE(near_vec(spot.direction, Vec3(0, -1, 0)));
  EXPECT_FLOAT_EQ(spot.power, 50.0f);
  EXPECT_FLOAT_EQ(spot.cutoff, 30.0f);
  EXPECT_FLOAT_EQ(spot.exponent, 8.0f);
  const auto& gl = std::get<GlLight>(scene.lights[3].source);
  EXPECT_EQ(gl.position, Vec4(1, 2, 3, 1));
  EXPECT_TRUE(near_vec(gl.ambient, Vec3(0.0f)));
  EXPECT_TRUE(near_vec(gl.diffuse, Vec3(1.0f)));
  EXPECT_TRUE(near_vec(gl.specular, Vec3(1.0f)));
  EXPECT_TRUE(near_vec(gl.attenuation, Vec3(1, 0, 0)));
  EXPECT_TRUE(near_vec(gl.spot_direction, Vec3(0, 0, -1)));
  EXPECT_FLOAT_EQ(gl.spot_exponent, 0.0f);
  EXPECT_FLOAT_EQ(gl.spot_cutoff, 180.0f);
  for (const Light& l : scene.lights) EXPECT_TRUE(l.enabled);

  ASSERT_EQ(scene.objects.size(), 3u);
  for (const Object& o : scene.objects) EXPECT_EQ(scene.materials[o.material].name, "red");
  const Mesh& tetrahedron = scene.meshes[scene.objects[0].mesh];
  EXPECT_EQ(tetrahedron.triangle_count(), 4u);
  const Mat4 expected_rotation = rotate(90.0f, Vec3(0, 1, 0));
  for (int c = 0; c < 4; ++c) EXPECT_TRUE(near_vec(Vec3(scene.objects[0].transform[c]), Vec3(expected_rotation[c])));
  const Mesh& sphere = scene.meshes[scene.objects[1].mesh];
  EXPECT_EQ(sphere.vertex_count(), 65u * 33u);  // (U+1)(V+1): column U is the seam
  EXPECT_EQ(scene.objects[1].transform, Mat4(1.0f));
  const Mesh& plane = scene.meshes[scene.objects[2].mesh];
  EXPECT_EQ(plane.vertex_count(), 4u);
  EXPECT_TRUE(near_vec(plane.positions[0], Vec3(-5, 0, -5)));
}

TEST(SceneJson, EmptySceneTakesTheDefaultsAndStaysUnlit) {
  const Scene scene = parse_scene_json("{}", "empty.json");
  const Camera camera;
  const RenderSettings settings;
  EXPECT_EQ(scene.camera.eye, camera.eye);
  EXPECT_EQ(scene.camera.fov_y, camera.fov_y);
  EXPECT_EQ(scene.settings.width, settings.width);
  EXPECT_EQ(scene.settings.lighting, settings.lighting);
  EXPECT_FALSE(scene.settings.local_viewer);
  EXPECT_FALSE(scene.settings.output.has_value());  // the output file decides: srgb for 8-bit, linear for float
  EXPECT_TRUE(scene.lights.empty());  // no invented lights in a scene file
  EXPECT_TRUE(scene.objects.empty());
}

TEST(SceneJson, ObjectWithoutMaterialGetsOpenGlDefaults) {
  const Scene scene = parse_scene_json(R"({"objects": [{"primitive": "cube"}, {"primitive": "sphere"}]})", "s.json");
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_EQ(scene.objects[0].material, scene.objects[1].material);  // one shared default
  const SurfaceMaterial& m = scene.materials[scene.objects[0].material].front;
  EXPECT_TRUE(near_vec(m.ambient, Vec3(0.2f)));
  EXPECT_TRUE(near_vec(m.diffuse, Vec3(0.8f)));
  EXPECT_TRUE(near_vec(m.specular, Vec3(0.0f)));
  EXPECT_FLOAT_EQ(m.shininess, 0.0f);
  EXPECT_EQ(scene.meshes[scene.objects[0].mesh].vertex_count(), 24u);          // cube, size 2
  EXPECT_TRUE(near_vec(scene.meshes[scene.objects[0].mesh].positions[0], Vec3(1, -1, 1)));
  EXPECT_EQ(scene.meshes[scene.objects[1].mesh].vertex_count(), 33u * 17u);    // sphere [32, 16], with its seam
}

TEST(SceneJson, DisabledLightIsKeptButOff) {
  const Scene scene = parse_scene_json(
      R"({"lights": [{"type": "point", "enabled": false}, {"type": "gl", "position": [0, 0, 1, 0], "enabled": true}]})",
      "s.json");
  ASSERT_EQ(scene.lights.size(), 2u);
  EXPECT_FALSE(scene.lights[0].enabled);
  EXPECT_TRUE(scene.lights[1].enabled);
  // Omitted gl fields are glLight's GL_LIGHT1..7 defaults.
  const auto& gl = std::get<GlLight>(scene.lights[1].source);
  EXPECT_TRUE(near_vec(gl.diffuse, Vec3(0.0f)));
  EXPECT_TRUE(near_vec(gl.attenuation, Vec3(1, 0, 0)));
  EXPECT_FLOAT_EQ(gl.spot_cutoff, 180.0f);
}

TEST(SceneJson, GlLightZeroTakesGlLight0sDefaults) {
  const Scene scene = parse_scene_json(R"({"lights": [{"type": "gl", "index": 0}, {"type": "gl", "index": 5},
      {"type": "gl", "index": 1, "diffuse": [0.5, 0.5, 0.5]}, {"type": "gl", "index": 7, "spot_exponent": 200}]})",
                                       "s.json");
  ASSERT_EQ(scene.lights.size(), 4u);
  const auto& light0 = std::get<GlLight>(scene.lights[0].source);
  EXPECT_EQ(light0.index, 0);
  EXPECT_TRUE(near_vec(light0.diffuse, Vec3(1.0f)));   // GL_LIGHT0: diffuse and specular (1, 1, 1, 1)
  EXPECT_TRUE(near_vec(light0.specular, Vec3(1.0f)));
  EXPECT_TRUE(near_vec(light0.ambient, Vec3(0.0f)));
  const auto& light5 = std::get<GlLight>(scene.lights[1].source);
  EXPECT_TRUE(near_vec(light5.diffuse, Vec3(0.0f)));   // GL_LIGHT1..7: black
  EXPECT_TRUE(near_vec(light5.specular, Vec3(0.0f)));
  EXPECT_TRUE(near_vec(std::get<GlLight>(scene.lights[2].source).diffuse, Vec3(0.5f)));
  // OpenGL refuses a spot exponent above 128; the scene accepts it (the gl model warns), as it does shininess.
  EXPECT_FLOAT_EQ(std::get<GlLight>(scene.lights[3].source).spot_exponent, 200.0f);
}

TEST(SceneJson, EveryEnumNameIsAccepted) {
  const Scene scene = parse_scene_json(
      R"({"settings": {"lighting": "gl", "shading": "gouraud", "backend": "path", "cull": "back", "output": "linear",
                       "two_sided": true, "local_viewer": false, "exposure": -1.5, "width": 1, "height": 16384}})",
      "s.json");
  EXPECT_EQ(scene.settings.lighting, LightingModel::gl);
  EXPECT_EQ(scene.settings.shading, ShadingModel::gouraud);
  EXPECT_EQ(scene.settings.backend, Backend::path);
  EXPECT_EQ(scene.settings.cull, CullMode::back);
  EXPECT_EQ(scene.settings.output, OutputEncoding::linear);
  EXPECT_TRUE(scene.settings.two_sided);
  EXPECT_FLOAT_EQ(scene.settings.exposure, -1.5f);
  EXPECT_EQ(scene.settings.width, 1);
  EXPECT_EQ(scene.settings.height, kMaxImageSide);
  EXPECT_EQ(parse_scene_json(R"({"settings": {"lighting": "none"}})", "s.json").settings.lighting, LightingModel::none);
}

TEST(SceneJson, RotateIsGlRotate) {
  // glRotate(90, 0, 1, 0) turns +X to −Z (counter-clockwise looking down +Y toward the origin).
  const Scene scene = parse_scene_json(
      R"({"objects": [{"primitive": "cube", "transform": {"rotate": [90, 0, 2, 0]}}]})", "s.json");
  const Mat4& m = scene.objects[0].transform;
  EXPECT_TRUE(near_vec(transform_point(m, Vec3(1, 0, 0)), Vec3(0, 0, -1)));
  EXPECT_TRUE(near_vec(transform_point(m, Vec3(0, 0, 1)), Vec3(1, 0, 0)));
}

TEST(SceneJson, TransformIsTranslateRotateScaleWithScaleFirst) {
  const Scene scene = parse_scene_json(
      R"({"objects": [{"primitive": "cube", "transform":
          {"scale": [2, 3, 4], "translate": [10, 20, 30], "rotate": [90, 0, 0, 1]}}]})",
      "s.json");
  // P = (1, 1, 1): S → (2, 3, 4); R (90° about +Z: x → y, y → −x) → (−3, 2, 4); T → (7, 22, 34).
  EXPECT_TRUE(near_vec(transform_point(scene.objects[0].transform, Vec3(1, 1, 1)), Vec3(7, 22, 34), 1e-5f));
}

TEST(SceneJson, MatrixIsColumnMajor) {
  const Scene scene = parse_scene_json(
      R"({"objects": [{"primitive": "cube", "transform": {"matrix": [2,0,0,0, 0,1,0,0, 0,0,1,0, 5,6,7,1]}}]})", "s.json");
  EXPECT_TRUE(near_vec(transform_point(scene.objects[0].transform, Vec3(1, 1, 1)), Vec3(7, 7, 8)));
}

TEST(SceneJson, PrimitiveParametersReachTheMesh) {
  const Scene scene = parse_scene_json(R"({"objects": [
      {"primitive": "sphere", "radius": 2.5, "segments": [8, 4]},
      {"primitive": "plane", "size": [4, 6], "segments": [2, 3]},
      {"primitive": "cube", "size": 0.5},
      {"primitive": "torus", "radii": [2, 0.5], "segments": [6, 5]}]})",
                                       "s.json");
  ASSERT_EQ(scene.objects.size(), 4u);
  const Mesh& sphere = scene.meshes[scene.objects[0].mesh];
  EXPECT_EQ(sphere.vertex_count(), 9u * 5u);
  EXPECT_TRUE(near_vec(sphere.positions[0], Vec3(0, -2.5f, 0), 1e-6f));
  const Mesh& plane = scene.meshes[scene.objects[1].mesh];
  EXPECT_EQ(plane.vertex_count(), 3u * 4u);
  EXPECT_TRUE(near_vec(plane.positions.back(), Vec3(2, 0, 3)));
  EXPECT_TRUE(near_vec(scene.meshes[scene.objects[2].mesh].positions[0], Vec3(0.25f, -0.25f, 0.25f)));
  const Mesh& torus = scene.meshes[scene.objects[3].mesh];
  EXPECT_EQ(torus.vertex_count(), 7u * 6u);  // (U+1)(V+1): the two seams
  EXPECT_TRUE(near_vec(torus.positions[0], Vec3(2.5f, 0, 0)));
}

TEST(SceneJson, MeshKeepsItsOwnMaterialsUnlessTheObjectNamesOne) {
  const std::string path = (test::data_path("scenes") / "inline.json").string();
  const Scene scene = parse_scene_json(R"({"objects": [{"mesh": "../models/ngons.obj"}]})", path);
  ASSERT_EQ(scene.objects.size(), 2u);
  std::vector<std::string> names;
  for (const Object& o : scene.objects) names.push_back(scene.materials[o.material].name);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"blue", "red"}));
  // Texture paths from the .mtl are anchored at the .mtl's folder.
  const auto red = std::find_if(scene.materials.begin(), scene.materials.end(), [](const Material& m) { return m.name == "red"; });
  ASSERT_NE(red, scene.materials.end());
  EXPECT_EQ(red->front.diffuse_map, normal_path(test::data_path("models/textures/red.png")));
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

TEST(SceneJson, ToonGoochAndTheOutline) {
  const Scene toon = parse_scene_json(
      R"({"description": "a toon scene", "command": "shadelab render x.json -o x.png",
          "settings": {"lighting": "toon", "bands": 3, "rim": true,
                       "outline": {"width": 2, "crease_angle": 30, "color": [1, 0, 0]}}})",
      "s.json");
  EXPECT_EQ(toon.settings.lighting, LightingModel::toon);
  EXPECT_EQ(toon.settings.toon_bands, 3);
  EXPECT_TRUE(toon.settings.toon_rim);
  EXPECT_TRUE(toon.settings.outline.enabled);
  EXPECT_EQ(toon.settings.outline.width, 2);
  EXPECT_FLOAT_EQ(toon.settings.outline.crease_angle, 30.0f);
  EXPECT_EQ(toon.settings.outline.colour, Vec3(1, 0, 0));
  EXPECT_EQ(parse_scene_json(R"({"settings": {"lighting": "gooch"}})", "s.json").settings.lighting, LightingModel::gooch);
  // "outline" as a flag or a width.
  EXPECT_TRUE(parse_scene_json(R"({"settings": {"outline": true}})", "s.json").settings.outline.enabled);
  EXPECT_FALSE(parse_scene_json(R"({"settings": {"outline": false}})", "s.json").settings.outline.enabled);
  EXPECT_EQ(parse_scene_json(R"({"settings": {"outline": 3}})", "s.json").settings.outline.width, 3);
  // The defaults: 4 bands, no rim, no outline (1 pixel, 40°, black when turned on).
  const RenderSettings plain = parse_scene_json("{}", "s.json").settings;
  EXPECT_EQ(plain.toon_bands, 4);
  EXPECT_FALSE(plain.toon_rim);
  EXPECT_FALSE(plain.outline.enabled);
  EXPECT_EQ(plain.outline.width, 1);
  EXPECT_FLOAT_EQ(plain.outline.crease_angle, 40.0f);
}

}  // namespace
}  // namespace shadelab
