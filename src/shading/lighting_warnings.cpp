// src/shading/lighting_warnings.cpp — what a scene's lights and materials do that the lighting model
// would not: OpenGL's limits under gl, reflectances above 1 under the radiometric models.
#include <algorithm>
#include <cstddef>

#include <fmt/format.h>

#include "shadelab/scene/load.hpp"
#include "shadelab/shading/lighting.hpp"

namespace shadelab {
namespace {

constexpr float kOpenGlMaxExponent = 128.0f;  // GL_SHININESS and GL_SPOT_EXPONENT: [0, 128]

float max_channel(Vec3 v) { return std::max({v.x, v.y, v.z}); }

std::string side_name(const Material& m, bool back) {
  return fmt::format("material '{}'{}", m.name, back ? " (back)" : "");
}

// ρ > 1 on any channel, or ρd + ρs > 1: the surface would give back more light than reaches it.
void reflectance_warnings(const Material& m, const SurfaceMaterial& side, bool back, std::vector<std::string>& out) {
  const struct { const char* name; Vec3 value; } terms[] = {
      {"ambient", side.ambient}, {"diffuse", side.diffuse}, {"specular", side.specular}};
  for (const auto& term : terms)
    if (max_channel(term.value) > 1.0f)
      out.push_back(fmt::format("{}: {} reflectance ({:g}, {:g}, {:g}) is above 1, so the surface reflects more light "
                                "than it receives", side_name(m, back), term.name, term.value.x, term.value.y,
                                term.value.z));
  const Vec3 sum = side.diffuse + side.specular;
  if (max_channel(side.diffuse) <= 1.0f && max_channel(side.specular) <= 1.0f && max_channel(sum) > 1.0f)
    out.push_back(fmt::format("{}: diffuse + specular reflectance ({:g}, {:g}, {:g}) is above 1, so the surface "
                              "reflects more light than it receives", side_name(m, back), sum.x, sum.y, sum.z));
}

}  // namespace

std::vector<std::string> lighting_warnings(const Scene& scene, const RenderSettings& settings) {
  std::vector<std::string> out;
  // Only the materials an object uses are worth a word.
  std::vector<bool> used(scene.materials.size(), false);
  for (const Object& o : scene.objects)
    if (o.material < used.size()) used[o.material] = true;

  if (settings.lighting == LightingModel::gl) {
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
      if (!used[i]) continue;
      const Material& m = scene.materials[i];
      for (const bool back : {false, true}) {
        const SurfaceMaterial& side = back ? m.back : m.front;
        if (back && (!settings.two_sided || side.shininess == m.front.shininess)) continue;
        if (side.shininess > kOpenGlMaxExponent)
          out.push_back(fmt::format("{}: shininess {:g} is above OpenGL's 128 (glMaterial would refuse it); the gl "
                                    "model renders it as given", side_name(m, back), side.shininess));
      }
    }
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
      const Light& light = scene.lights[i];
      const auto* gl = std::get_if<GlLight>(&light.source);
      if (!gl || !light.enabled) continue;
      if (gl->spot_exponent > kOpenGlMaxExponent)
        out.push_back(fmt::format("lights[{}]: spot_exponent {:g} is above OpenGL's 128 (glLight would refuse it); "
                                  "the gl model renders it as given", i, gl->spot_exponent));
    }
  }
  // Gooch's model has one light direction: the first enabled light's (lighting.hpp).
  if (settings.lighting == LightingModel::gooch) {
    std::vector<std::size_t> enabled;
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
      if (scene.lights[i].enabled) enabled.push_back(i);
    if (enabled.empty())
      out.push_back("the gooch model needs a light for its tones; with none enabled only emission shows");
    else if (enabled.size() > 1)
      out.push_back(fmt::format("the gooch model is driven by one light: lights[{}], the first enabled one; the other {} "
                                "enabled lights are left out", enabled.front(), enabled.size() - 1));
  }
  // OpenGL's limit is the lights' own, whatever model lights with them.
  const auto enabled_gl = std::count_if(scene.lights.begin(), scene.lights.end(), [](const Light& light) {
    return light.enabled && std::holds_alternative<GlLight>(light.source);
  });
  if (enabled_gl > GlLight::kOpenGlLights)
    out.push_back(fmt::format("{} gl lights are enabled; OpenGL stops at {} (GL_MAX_LIGHTS), this renderer lights "
                              "with all of them", enabled_gl, GlLight::kOpenGlLights));

  // The built-in scenes scale their specular lobes for looks (builtin_scenes.cpp) and are not a user's to
  // fix; every scene or model file a user gives is checked.
  const bool radiometric = (settings.lighting == LightingModel::lambert || settings.lighting == LightingModel::phong ||
                            settings.lighting == LightingModel::blinn_phong) &&
                           !is_builtin_scene(scene.name);
  if (radiometric)
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
      if (!used[i]) continue;
      const Material& m = scene.materials[i];
      reflectance_warnings(m, m.front, false, out);
      // The back is a copy of the front unless the scene says otherwise; only a back that differs and is
      // seen (two-sided lighting) gets its own words.
      const bool back_differs = m.back.ambient != m.front.ambient || m.back.diffuse != m.front.diffuse ||
                                m.back.specular != m.front.specular;
      if (settings.two_sided && back_differs) reflectance_warnings(m, m.back, true, out);
    }
  return out;
}

}  // namespace shadelab
