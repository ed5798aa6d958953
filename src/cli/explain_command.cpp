// cli/explain_command.cpp — `shadelab explain`: one pixel of a render, every number behind it.
//
// Owns: reading --pixel and writing the explanation as text or JSON (docs/explain.md lists the fields).
// The explanation itself is the library's (tools/explain.hpp).
#include <charconv>
#include <cstdio>
#include <string>
#include <string_view>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/scene/load.hpp"
#include "shadelab/tools/explain.hpp"

namespace shadelab::cli {
namespace {

// "X,Y" as two integers, or an InputError naming what was expected.
PixelCoord parse_pixel(const std::string& text) {
  const auto fail = [&] {
    throw InputError({}, "--pixel", fmt::format("'{}' is not a pixel; expected two integers X,Y such as 120,45", text));
  };
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos) fail();
  const auto whole_int = [&](std::string_view part) {
    int value = 0;
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || error != std::errc() || end != part.data() + part.size()) fail();
    return value;
  };
  const std::string_view all(text);
  return PixelCoord{whole_int(all.substr(0, comma)), whole_int(all.substr(comma + 1))};
}

nlohmann::json json_of(Vec3 v) { return nlohmann::json::array({v.x, v.y, v.z}); }
// JSON has no infinity: a directional light's distance is null.
nlohmann::json json_of(float f) { return std::isfinite(f) ? nlohmann::json(f) : nlohmann::json(nullptr); }

nlohmann::json json_of(const ShadingBreakdown& b) {
  nlohmann::json lights = nlohmann::json::array();
  for (const LightBreakdown& l : b.lights) {
    const float s = l.incidence.scale, v = l.visibility;
    lights.push_back({{"L", json_of(l.incidence.to_light)},
                      {"distance", json_of(l.incidence.distance)},
                      {"n_dot_l", l.terms.n_dot_l},
                      {"specular_cosine", l.terms.specular_cosine},
                      {"specular_factor", l.terms.specular_factor},
                      {"attenuation", l.attenuation},
                      {"spot", l.spot},
                      {"visibility", l.visibility},
                      {"skipped", l.skipped},
                      {"ambient", json_of(s * l.terms.ambient)},
                      {"diffuse", json_of(s * v * l.terms.diffuse)},
                      {"specular", json_of(s * v * l.terms.specular)},
                      {"contribution", json_of(l.contribution)}});
  }
  const SurfaceColours& m = b.colours;
  return {{"position", json_of(b.position)},
          {"normal", json_of(b.normal)},
          {"view", json_of(b.view)},
          {"material", {{"ambient", json_of(m.ambient)}, {"diffuse", json_of(m.diffuse)}, {"specular", json_of(m.specular)},
                        {"emission", json_of(m.emission)}, {"shininess", m.shininess}}},
          {"emission", json_of(b.emission)},
          {"global_ambient", json_of(b.global_ambient)},
          {"lights", lights},
          {"sum", json_of(b.sum)},
          {"clamped", b.clamped},
          {"colour", json_of(b.colour)}};
}

nlohmann::json json_of(const PixelExplanation& e) {
  nlohmann::json j = {{"pixel", {e.pixel.x, e.pixel.y}},
                      {"width", e.width},
                      {"height", e.height},
                      {"backend", to_string(e.backend)},
                      {"lighting", to_string(e.lighting)},
                      {"shading", to_string(e.shading)},
                      {"hit", e.hit}};
  if (e.hit) {
    j["object"] = e.object;
    j["mesh"] = e.mesh;
    j["triangle"] = e.triangle;
    j["material"] = e.material;
    j["front_facing"] = e.front_facing;
    j["back_material"] = e.back_material;
    j["position"] = json_of(e.position);
    j["geometric_normal"] = json_of(e.geometric_normal);
    if (e.interpolated_normal) j["interpolated_normal"] = json_of(*e.interpolated_normal);
    j["textured"] = e.textured;
    if (e.mapped_normal) j["mapped_normal"] = json_of(*e.mapped_normal);
    j["lit_at"] = to_string(e.lit_where);
    if (!e.visibility.empty()) j["visibility"] = e.visibility;
    // The lit point's terms at the top level (Phong, flat: one sum; gl flat: the provoking vertex's).
    if (e.at_point) j.update(json_of(*e.at_point));
    else if (e.vertices.size() == 1) j.update(json_of(e.vertices.front().lighting));
    if (e.lit_where == LitWhere::vertices && !e.vertices.empty()) {
      nlohmann::json vertices = nlohmann::json::array();
      for (const VertexExplanation& v : e.vertices) {
        nlohmann::json vj = json_of(v.lighting);
        vj["index"] = v.index;
        vj["position"] = json_of(v.position);
        vj["weight"] = v.weight;
        if (v.rendered) vj["rendered"] = json_of(*v.rendered);
        vertices.push_back(vj);
      }
      j["vertices"] = vertices;
    }
    if (e.lit_where == LitWhere::provoking_vertex && !e.vertices.empty()) j["provoking_vertex"] = e.vertices.front().index;
  }
  j["explained"] = json_of(e.explained);
  j["radiance"] = json_of(e.radiance);
  if (!e.hit) j["background"] = json_of(e.radiance);
  j["exposure"] = e.exposure;
  j["linear"] = json_of(e.linear);
  j["encoding"] = e.srgb ? "srgb" : "linear";
  j["encoded"] = json_of(e.encoded);
  j["srgb8"] = {e.srgb8[0], e.srgb8[1], e.srgb8[2]};
  j["notes"] = e.notes;
  return j;
}

}  // namespace

int explain_command(const ExplainOptions& options) {
  const PixelCoord pixel = parse_pixel(options.pixel);
  const Scene scene = load_viewed_scene(options.scene, ViewOptions{}, options.settings);
  validate_scene(scene);
  RenderSettings settings = scene.settings;
  apply_overrides(options.settings, settings);
  const PixelExplanation e = explain_pixel(scene, settings, pixel);
  if (options.json) std::printf("%s\n", json_of(e).dump().c_str());
  else std::fputs(explanation_text(e, scene).c_str(), stdout);
  return 0;
}

}  // namespace shadelab::cli
