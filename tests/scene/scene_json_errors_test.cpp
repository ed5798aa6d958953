// tests/scene/scene_json_errors_test.cpp — JSON scene files that are wrong: each class of mistake
// fails with the file, the exact JSON path and what was expected.
#include "scene_test_helpers.hpp"
#include "shadelab/scene/load.hpp"
#include "support/support.hpp"

namespace shadelab {
namespace {

// Parses `text` as "bad.json", expecting an error at `where` whose message contains `fragment`.
::testing::AssertionResult rejects(const std::string& text, const std::string& where, const std::string& fragment) {
  return test::throws_input_error([&] { parse_scene_json(text, "bad.json"); }, where, fragment);
}

TEST(SceneJsonErrors, ErrorNamesTheFile) {
  try {
    parse_scene_json(R"({"camera": {"fov_y": 200}})", "some/dir/bad.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "some/dir/bad.json");
    EXPECT_EQ(std::string(e.what()).rfind("some/dir/bad.json: camera.fov_y: expected", 0), 0u) << e.what();
  }
}

TEST(SceneJsonErrors, UnknownKeyAtTopLevel) {
  EXPECT_TRUE(rejects(R"({"camera": {}, "light": []})", "light", "unknown key \"light\""));
}

TEST(SceneJsonErrors, UnknownKeyListsTheAllowedOnes) {
  EXPECT_TRUE(rejects(R"({"settings": {"widht": 640}})", "settings.widht", "expected one of width, height"));
}

TEST(SceneJsonErrors, UnknownKeyInAMaterialsBack) {
  EXPECT_TRUE(rejects(R"({"materials": {"red": {"back": {"difuse": [1, 0, 0]}}}})", "materials.red.back.difuse",
                      "unknown key"));
  // A back has no back of its own.
  EXPECT_TRUE(rejects(R"({"materials": {"red": {"back": {"back": {}}}}})", "materials.red.back.back", "unknown key"));
}

TEST(SceneJsonErrors, UnknownKeyInASecondLight) {
  EXPECT_TRUE(rejects(R"({"lights": [{"type": "point"}, {"type": "point", "intensity": 3}]})", "lights[1].intensity",
                      "unknown key \"intensity\" in a point light"));
}

TEST(SceneJsonErrors, UnknownKeyInAnObjectAndItsTransform) {
  EXPECT_TRUE(rejects(R"({"objects": [{"primitive": "cube", "radius": 1}]})", "objects[0].radius", "unknown key"));
  EXPECT_TRUE(rejects(R"({"objects": [{"primitive": "cube", "transform": {"rotation": [1, 0, 0, 1]}}]})",
                      "objects[0].transform.rotation", "unknown key"));
}

TEST(SceneJsonErrors, GlLightIndexIsOneOfGlLight0To7AndTakenOnce) {
  EXPECT_TRUE(rejects(R"({"lights": [{"type": "gl", "index": 8}]})", "lights[0].index", "expected an integer in [0, 7]"));
  EXPECT_TRUE(rejects(R"({"lights": [{"type": "gl", "index": -1}]})", "lights[0].index", "expected an integer"));
  EXPECT_TRUE(rejects(R"({"lights": [{"type": "gl", "index": 2}, {"type": "point"}, {"type": "gl", "index": 2}]})",
                      "lights[2].index", "already GL_LIGHT2"));
}

TEST(SceneJsonErrors, WrongType) {
  EXPECT_TRUE(rejects(R"({"settings": {"width": "800"}})", "settings.width", "expected an integer, got a string"));
  EXPECT_TRUE(rejects(R"({"settings": {"two_sided": 1}})", "settings.two_sided", "expected true or false"));
  EXPECT_TRUE(rejects(R"({"lights": {"type": "point"}})", "lights", "expected an array"));
  EXPECT_TRUE(rejects(R"({"camera": [0, 1, 5]})", "camera", "expected the camera (a JSON object)"));
  EXPECT_TRUE(rejects(R"({"settings": {"width": 800.5}})", "settings.width", "expected an integer"));
}

TEST(SceneJsonErrors, VectorOfTheWrongLength) {
  EXPECT_TRUE(rejects(R"({"camera": {"eye": [0, 1]}})", "camera.eye", "expected an array of 3 numbers, got 2 elements"));
  EXPECT_TRUE(rejects(R"({"lights": [{"type": "gl", "position": [1, 2, 3]}]})", "lights[0].position",
                      "expected an array of 4 numbers"));
  EXPECT_TRUE(rejects(R"({"camera": {"eye": [0, "1", 5]}})", "camera.eye[1]", "expected a number"));
}

TEST(SceneJsonErrors, HugeNumbers) {
  // 1e999 is no double: nlohmann refuses it while parsing; we give its line.
  EXPECT_TRUE(rejects("{\n  \"camera\": {\"fov_y\": 1e999}\n}", "line 2, column 23", "1e999"));
  // 1e39 is a double but no float.
  EXPECT_TRUE(rejects(R"({"lights": [{"type": "point", "power": 1e39}]})", "lights[0].power", "expected a finite number"));
}

TEST(SceneJsonErrors, OutOfRangeValues) {
  EXPECT_TRUE(rejects(R"({"settings": {"width": 0}})", "settings.width", "expected an integer in [1, 16384]"));
  EXPECT_TRUE(rejects(R"({"settings": {"height": 100000}})", "settings.height", "[1, 16384]"));
  EXPECT_TRUE(rejects(R"({"settings": {"ambient": [0.2, -0.1, 0.2]}})", "settings.ambient", ">= 0"));
  EXPECT_TRUE(rejects(R"({"materials": {"m": {"shininess": -1}}})", "materials.m.shininess", "expected a number in [0, 10000]"));
  EXPECT_TRUE(rejects(R"({"camera": {"fov_y": 180}})", "camera.fov_y", "0 < fov_y < 180"));
  EXPECT_TRUE(rejects(R"({"camera": {"near": 0}})", "camera.near", "expected a number > 0"));
  EXPECT_TRUE(rejects(R"({"camera": {"near": 5, "far": 5}})", "camera.far", "expected far > near"));
  EXPECT_TRUE(rejects(R"({"camera": {"near": 500}})", "camera.near", "expected far > near"));  // the default far is 100
  EXPECT_TRUE(rejects(R"({"camera": {"eye": [1, 2, 3], "target": [1, 2, 3]}})", "camera", "different points"));
  EXPECT_TRUE(rejects(R"({"camera": {"up": [0, 0, 0]}})", "camera.up", "non-zero direction"));
  EXPECT_TRUE(rejects(R"({"camera": {"eye": [0, 5, 0], "target": [0, 0, 0]}})", "camera", "not parallel"));
  EXPECT_TRUE(rejects(R"({"lights": [{"type": "directional", "direction": [0, 0, 0]}]})", "lights[0].direction",
                      "non-zero direction"));
  EXPECT_TRUE(rejects(R"({"lights": [{"type": "spot", "cutoff": 120}]})", "lights[0].cutoff", "[0, 90] degrees or exactly 180"));
  EXPECT_TRUE(rejects(R"({"lights": [{"type": "gl", "spot_cutoff": -1}]})", "lights[0].spot_cutoff", "exactly 180"));
  EXPECT_TRUE(rejects(R"({"lights": [{"type": "gl", "attenuation": [0, 0, 0]}]})", "lights[0].attenuation", "not all zero"));
  EXPECT_TRUE(rejects(R"({"lights": [{"type": "gl", "position": [0, 0, 0, 0]}]})", "lights[0].position", "w = 0"));
  EXPECT_TRUE(rejects(R"({"lights": [{"type": "point", "power": -5}]})", "lights[0].power", "expected a number >= 0, got -5"));
}

TEST(SceneJsonErrors, AbsurdTessellation) {
  EXPECT_TRUE(rejects(R"({"objects": [{"primitive": "sphere", "segments": [1000000, 1000000]}]})", "objects[0].segments[0]",
                      "expected an integer in [3, 2048]"));
  EXPECT_TRUE(rejects(R"({"objects": [{"primitive": "plane", "segments": [0, 1]}]})", "objects[0].segments[0]", "[1, 2048]"));
  EXPECT_TRUE(rejects(R"({"objects": [{"primitive": "torus", "segments": [8]}]})", "objects[0].segments", "2 integers"));
  EXPECT_TRUE(rejects(R"({"objects": [{"primitive": "sphere", "radius": 0}]})", "objects[0].radius", "> 0"));
}

TEST(SceneJsonErrors, UnknownEnumListsTheChoices) {
  EXPECT_TRUE(rejects(R"({"settings": {"lighting": "cook-torrance"}})", "settings.lighting",
                      "expected one of lambert, phong, blinn-phong, gl, none, toon, gooch, baked, got \"cook-torrance\""));
  EXPECT_TRUE(rejects(R"({"settings": {"shading": "smooth"}})", "settings.shading", "expected one of flat, gouraud, phong"));
  EXPECT_TRUE(rejects(R"({"objects": [{"primitive": "cone"}]})", "objects[0].primitive", "expected one of sphere, plane, cube, torus"));
}

TEST(SceneJsonErrors, LightWithoutOrWithUnknownType) {
  EXPECT_TRUE(rejects(R"({"lights": [{"position": [0, 1, 0]}]})", "lights[0]", "expected a \"type\""));
  EXPECT_TRUE(rejects(R"({"lights": [{"type": "area"}]})", "lights[0].type", "expected one of point, directional, spot, gl"));
}

TEST(SceneJsonErrors, UnknownMaterial) {
  EXPECT_TRUE(rejects(R"({"materials": {"red": {}}, "objects": [{"primitive": "cube"}, {"primitive": "cube", "material": "blue"}]})",
                      "objects[1].material", "unknown material \"blue\" (expected one of red)"));
}

TEST(SceneJsonErrors, MatrixExcludesTranslate) {
  EXPECT_TRUE(rejects(R"({"objects": [{"primitive": "cube", "transform":
                          {"translate": [1, 0, 0], "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}}]})",
                      "objects[0].transform.matrix", "not both"));
  EXPECT_TRUE(rejects(R"({"objects": [{"primitive": "cube", "transform": {"matrix": [1,0,0,0, 0,1,0,0]}}]})",
                      "objects[0].transform.matrix", "16 numbers"));
  EXPECT_TRUE(rejects(R"({"objects": [{"primitive": "cube", "transform": {"rotate": [30, 0, 0, 0]}}]})",
                      "objects[0].transform.rotate", "non-zero axis"));
  EXPECT_TRUE(rejects(R"({"objects": [{"primitive": "cube", "transform": {"scale": [1, 0, 1]}}]})",
                      "objects[0].transform.scale", "non-zero"));
}

TEST(SceneJsonErrors, ObjectNeedsExactlyOneShape) {
  EXPECT_TRUE(rejects(R"({"objects": [{"material": "x"}]})", "objects[0]", "expected a \"mesh\" or a \"primitive\""));
  EXPECT_TRUE(rejects(R"({"objects": [{"mesh": "a.obj", "primitive": "cube"}]})", "objects[0]", "not both"));
}

TEST(SceneJsonErrors, MissingMeshFileNamesItsPath) {
  const std::string scene = (test::data_path("scenes") / "inline.json").string();
  const std::string missing = (test::data_path("scenes") / "models/nope.obj").lexically_normal().string();
  EXPECT_TRUE(test::throws_input_error(
      [&] { parse_scene_json(R"({"objects": [{"primitive": "cube"}, {"mesh": "models/nope.obj"}]})", scene); },
      "objects[1].mesh", "mesh file \"" + missing + "\" not found"));
}

TEST(SceneJsonErrors, UnsupportedMeshFormat) {
  EXPECT_TRUE(rejects(R"({"objects": [{"mesh": "car.gltf"}]})", "objects[0].mesh", "not found"));
  EXPECT_TRUE(rejects(R"({"objects": [{"mesh": "car.PLY"}]})", "objects[0].mesh", "not found"));
  EXPECT_TRUE(rejects(R"({"objects": [{"mesh": "car.txt"}]})", "objects[0].mesh", "expected a mesh file"));
}

TEST(SceneJsonErrors, SyntaxErrorGivesLineAndColumn) {
  // The missing comma after "fov_y": 45 shows at the next key, "near", which ends at line 3, column 10.
  EXPECT_TRUE(rejects("{\n  \"camera\": {\"fov_y\": 45\n    \"near\": 1}\n}", "line 3, column 10", "unexpected string"));
  EXPECT_TRUE(rejects("", "line 1, column 1", "invalid JSON"));
}

TEST(SceneJsonErrors, MissingSceneFile) {
  EXPECT_TRUE(test::throws_input_error([] { load_scene_file("/nonexistent/scene.json"); }, "", "no such file"));
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

TEST(SceneJsonErrors, TheToonAndOutlineSettingsOutOfRange) {
  EXPECT_TRUE(rejects(R"({"settings": {"bands": 0}})", "settings.bands", "expected"));
  EXPECT_TRUE(rejects(R"({"settings": {"outline": {"width": 0}}})", "settings.outline.width", "expected"));
  EXPECT_TRUE(rejects(R"({"settings": {"outline": {"crease_angle": 200}}})", "settings.outline.crease_angle", "expected"));
  EXPECT_TRUE(rejects(R"({"settings": {"outline": {"colour": [0, 0, 0]}}})", "settings.outline.colour", "expected one of"));
  EXPECT_TRUE(rejects(R"({"settings": {"lighting": "cel"}})", "settings.lighting", "toon"));
  EXPECT_TRUE(rejects(R"({"description": 3})", "description", "expected"));
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

TEST(SceneJsonErrors, ADuplicateKeyIsAnErrorNamingItsPath) {
  EXPECT_TRUE(test::throws_input_error(
      [] { parse_scene_json(R"({"materials": {"a": {"diffuse": [1, 0, 0], "diffuse": [0, 1, 0]}}})", "d.json"); },
      "materials.a.diffuse", "the key appears twice"));
  EXPECT_TRUE(test::throws_input_error(
      [] {
        parse_scene_json(R"({"lights": [{"type": "point"}, {"type": "point", "position": [0, 1, 0], "type": "spot"}]})",
                         "d.json");
      },
      "lights[1].type", "the key appears twice"));
  EXPECT_TRUE(test::throws_input_error([] { parse_scene_json(R"({"settings": {}, "settings": {}})", "d.json"); }, "settings",
                                       "the key appears twice"));
  // The same key in two objects is no repeat.
  EXPECT_NO_THROW(parse_scene_json(R"({"materials": {"a": {"shininess": 5}, "b": {"shininess": 6}}})", "d.json"));
}

}  // namespace
}  // namespace shadelab
