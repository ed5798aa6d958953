// src/scene/scene_json_lights.cpp — the "lights" section of a JSON scene: point, directional, spot
// and OpenGL lights, each with exactly its own keys.
#include <fmt/format.h>

#include "scene_json_sections.hpp"

namespace shadelab::json {
namespace {

// A spot cone half-angle: [0, 90] degrees, or exactly 180 (no cone), as glLight accepts.
float parse_cutoff(const JsonNode& node) {
  const float cutoff = node.number();
  if (!((cutoff >= 0.0f && cutoff <= 90.0f) || cutoff == 180.0f))
    node.fail(fmt::format("expected a cutoff angle in [0, 90] degrees or exactly 180, got {}", cutoff));
  return cutoff;
}

PointLight parse_point(const JsonNode& node) {
  node.expect_object({"type", "enabled", "area_proxy", "position", "power", "color"}, "a point light");
  PointLight light;
  if (auto v = node.find("position")) light.position = v->vec3();
  if (auto v = node.find("power")) light.power = v->non_negative();
  if (auto v = node.find("color")) light.color = v->color();
  return light;
}

DirectionalLight parse_directional(const JsonNode& node) {
  node.expect_object({"type", "enabled", "area_proxy", "direction", "color", "intensity"}, "a directional light");
  DirectionalLight light;
  if (auto v = node.find("direction")) light.direction = v->direction();
  if (auto v = node.find("color")) light.color = v->color();
  if (auto v = node.find("intensity")) light.intensity = v->non_negative();
  return light;
}

SpotLight parse_spot(const JsonNode& node) {
  node.expect_object({"type", "enabled", "area_proxy", "position", "direction", "power", "color", "cutoff", "exponent"},
                     "a spot light");
  SpotLight light;
  if (auto v = node.find("position")) light.position = v->vec3();
  if (auto v = node.find("direction")) light.direction = v->direction();
  if (auto v = node.find("power")) light.power = v->non_negative();
  if (auto v = node.find("color")) light.color = v->color();
  if (auto v = node.find("cutoff")) light.cutoff = parse_cutoff(*v);
  if (auto v = node.find("exponent")) light.exponent = v->number_in(0.0f, 10000.0f);
  return light;
}

GlLight parse_gl(const JsonNode& node) {
  node.expect_object({"type", "enabled", "area_proxy", "index", "position", "ambient", "diffuse", "specular", "attenuation",
                      "spot_direction", "spot_exponent", "spot_cutoff"},
                     "a gl light");
  GlLight light;
  if (auto v = node.find("index")) {
    light.index = static_cast<int>(v->integer_in(0, GlLight::kOpenGlLights - 1));
    // GL_LIGHT0 alone has diffuse and specular (1, 1, 1, 1) by default (OpenGL 2.1, table 2.10).
    if (light.index == 0) light.diffuse = light.specular = Vec3(1.0f);
  }
  if (auto v = node.find("position")) {
    light.position = v->vec4();
    if (light.position.w == 0.0f && Vec3(light.position) == Vec3(0.0f))
      v->fail("expected a direction toward the light (w = 0 with x, y, z not all zero) or a point (w != 0)");
  }
  if (auto v = node.find("ambient")) light.ambient = v->color();
  if (auto v = node.find("diffuse")) light.diffuse = v->color();
  if (auto v = node.find("specular")) light.specular = v->color();
  if (auto v = node.find("attenuation")) {
    light.attenuation = v->vec3();
    // glLight refuses negative factors; all zero would divide by zero.
    const Vec3 k = light.attenuation;
    if (k.x < 0.0f || k.y < 0.0f || k.z < 0.0f || k == Vec3(0.0f))
      v->fail("expected attenuation factors [constant, linear, quadratic] >= 0, not all zero");
  }
  if (auto v = node.find("spot_direction")) light.spot_direction = v->direction();
  // OpenGL refuses exponents above 128 (GL_INVALID_VALUE), as it does shininess; like shininess, they
  // are accepted here (the other models take any exponent) and the gl model warns (lighting_warnings).
  if (auto v = node.find("spot_exponent")) light.spot_exponent = v->number_in(0.0f, 10000.0f);
  if (auto v = node.find("spot_cutoff")) light.spot_cutoff = parse_cutoff(*v);
  return light;
}

}  // namespace

Light parse_light(const JsonNode& node) {
  if (!node.is_object()) node.fail("expected a light (a JSON object with a \"type\")");
  if (!node.has("type")) node.fail("expected a \"type\": one of point, directional, spot, gl");
  const std::string type = node.at("type").one_of({"point", "directional", "spot", "gl"});
  Light light;
  if (type == "point") light.source = parse_point(node);
  else if (type == "directional") light.source = parse_directional(node);
  else if (type == "spot") light.source = parse_spot(node);
  else light.source = parse_gl(node);
  // A disabled light stays in the scene, so that a tool can switch it back on.
  if (auto v = node.find("enabled")) light.enabled = v->boolean();
  if (auto v = node.find("area_proxy")) light.area_proxy = v->boolean();
  return light;
}

}  // namespace shadelab::json
