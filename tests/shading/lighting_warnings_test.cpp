// The unlit model (OpenGL with GL_LIGHTING disabled) and what lighting_warnings() tells a user:
// OpenGL's limits under gl, reflectances above 1 under the radiometric models.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "shadelab/scene/primitives.hpp"
#include "shadelab/shading/lighting.hpp"

namespace {

using namespace shadelab;

bool mentions(const std::vector<std::string>& warnings, const std::string& a, const std::string& b = "") {
  return std::any_of(warnings.begin(), warnings.end(), [&](const std::string& w) {
    return w.find(a) != std::string::npos && w.find(b) != std::string::npos;
  });
}

// One cube with material "m" (front as given, back the same), lit by `lights`.
Scene scene_with(SurfaceMaterial front, std::vector<Light> lights = {}) {
  Scene scene;
  scene.name = "test.json";
  Material m;
  m.name = "m";
  m.front = front;
  m.back = front;
  scene.materials.push_back(m);
  scene.meshes.push_back(make_cube(2.0f));
  scene.objects.push_back(Object{0, 0, Mat4(1.0f)});
  scene.lights = std::move(lights);
  return scene;
}

RenderSettings with_model(LightingModel model) {
  RenderSettings s;
  s.lighting = model;
  return s;
}

TEST(UnlitModel, IsTheDiffuseColourWhateverTheLightsClampedLikeOpenGl) {
  const std::vector<ShadingLight> lights = prepare_lights(std::vector<Light>{Light{PointLight{Vec3(0, 2, 0), 500.0f}}});
  ShadingContext context;
  context.model = LightingModel::none;
  context.lights = lights;
  context.global_ambient = Vec3(0.7f);
  SurfaceColours colours;
  colours.ambient = Vec3(0.5f);
  colours.diffuse = Vec3(0.8f, 1.5f, 0.25f);
  colours.specular = Vec3(1.0f);
  colours.emission = Vec3(0.3f);
  colours.shininess = 10.0f;
  for (const Vec3 n : {Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(1, 0, 0)}) {
    const Vec3 c = shade_side(context, Vec3(0.0f), n, colours);
    EXPECT_EQ(c, Vec3(0.8f, 1.0f, 0.25f)) << "normal " << n.x << " " << n.y << " " << n.z;
  }
}

TEST(LightingWarnings, GlWarnsAboveOpenGlsExponentLimitOfOneHundredTwentyEight) {
  SurfaceMaterial shiny;
  shiny.shininess = 200.0f;
  GlLight spot;
  spot.spot_exponent = 129.0f;
  spot.spot_cutoff = 30.0f;
  const Scene scene = scene_with(shiny, {Light{spot}});
  const auto gl = lighting_warnings(scene, with_model(LightingModel::gl));
  EXPECT_TRUE(mentions(gl, "material 'm'", "shininess 200")) << gl.size();
  EXPECT_TRUE(mentions(gl, "lights[0]", "spot_exponent 129"));
  // Other models take any exponent.
  EXPECT_FALSE(mentions(lighting_warnings(scene, with_model(LightingModel::blinn_phong)), "128"));
  // At the limit, nothing.
  shiny.shininess = 128.0f;
  spot.spot_exponent = 128.0f;
  EXPECT_TRUE(lighting_warnings(scene_with(shiny, {Light{spot}}), with_model(LightingModel::gl)).empty());
}

TEST(LightingWarnings, MoreThanEightEnabledGlLightsWarnOnce) {
  std::vector<Light> lights(8, Light{GlLight{}});
  lights.push_back(Light{GlLight{}, false});  // a ninth, disabled
  const SurfaceMaterial plain;
  EXPECT_TRUE(lighting_warnings(scene_with(plain, lights), with_model(LightingModel::gl)).empty());
  lights.back().enabled = true;
  const auto warnings = lighting_warnings(scene_with(plain, lights), with_model(LightingModel::gl));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(mentions(warnings, "9 gl lights", "stops at 8"));
  // The limit is OpenGL's lights' own, under any model that lights with them.
  EXPECT_TRUE(mentions(lighting_warnings(scene_with(plain, lights), with_model(LightingModel::phong)), "9 gl lights"));
}

TEST(LightingWarnings, AMaterialThatReflectsMoreThanItReceivesIsNamed) {
  SurfaceMaterial bright;
  bright.diffuse = Vec3(1.5f, 0.5f, 0.5f);
  const Scene over_one = scene_with(bright);
  for (const LightingModel model : {LightingModel::lambert, LightingModel::phong, LightingModel::blinn_phong})
    EXPECT_TRUE(mentions(lighting_warnings(over_one, with_model(model)), "material 'm'", "diffuse reflectance (1.5"));
  // The gl model takes colours, not reflectances: OpenGL accepts any.
  EXPECT_TRUE(lighting_warnings(over_one, with_model(LightingModel::gl)).empty());

  SurfaceMaterial sum;
  sum.diffuse = Vec3(0.7f);
  sum.specular = Vec3(0.5f);
  EXPECT_TRUE(mentions(lighting_warnings(scene_with(sum), with_model(LightingModel::phong)), "diffuse + specular"));
  sum.specular = Vec3(0.3f);
  sum.ambient = Vec3(0.2f);
  EXPECT_TRUE(lighting_warnings(scene_with(sum), with_model(LightingModel::phong)).empty());
  sum.ambient = Vec3(0.2f, 1.01f, 0.2f);
  EXPECT_TRUE(mentions(lighting_warnings(scene_with(sum), with_model(LightingModel::lambert)), "ambient reflectance"));
}

}  // namespace
