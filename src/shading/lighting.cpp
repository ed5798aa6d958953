#include "shadelab/shading/lighting.hpp"

#include <cmath>

#include "shadelab/core/transform.hpp"

namespace shadelab {
namespace {

// A radiometric light's irradiance E becomes the OpenGL light colour E/π (see lighting.hpp).
constexpr float kInvPi = 1.0f / kPi;
constexpr float kInvFourPi = 1.0f / (4.0f * kPi);

ShadingLight from(const PointLight& p) {
  ShadingLight s;
  s.position = Vec4(p.position, 1.0f);
  s.diffuse = s.specular = p.power * kInvFourPi * kInvPi * p.color;  // I/π with I = Φ/4π
  s.attenuation = Vec3(0.0f, 0.0f, 1.0f);                   // inverse-square law
  return s;
}

ShadingLight from(const DirectionalLight& d) {
  ShadingLight s;
  s.position = Vec4(-glm::normalize(d.direction), 0.0f);  // toward the light
  s.diffuse = s.specular = d.intensity * kInvPi * d.color;
  return s;
}

ShadingLight from(const SpotLight& sp) {
  ShadingLight s = from(PointLight{sp.position, sp.power, sp.color});
  s.spot_direction = glm::normalize(sp.direction);
  s.spot_exponent = sp.exponent;
  s.spot_cos_cutoff = sp.cutoff >= 180.0f ? -1.0f : std::cos(radians(sp.cutoff));
  return s;
}

ShadingLight from(const GlLight& g) {
  ShadingLight s;
  if (g.position.w == 0.0f) {
    s.position = Vec4(glm::normalize(Vec3(g.position)), 0.0f);
  } else {
    s.position = Vec4(Vec3(g.position) / g.position.w, 1.0f);
  }
  s.ambient = g.ambient;
  s.diffuse = g.diffuse;
  s.specular = g.specular;
  s.attenuation = g.attenuation;
  s.spot_direction = glm::normalize(g.spot_direction);
  s.spot_exponent = g.spot_exponent;
  s.spot_cos_cutoff = g.spot_cutoff >= 180.0f ? -1.0f : std::cos(radians(g.spot_cutoff));
  return s;
}

}  // namespace

ShadingLight to_shading_light(const Light& light) {
  return std::visit([](const auto& source) { return from(source); }, light.source);
}

std::vector<ShadingLight> prepare_lights(std::span<const Light> lights) {
  std::vector<ShadingLight> out;
  out.reserve(lights.size());
  for (const Light& light : lights)
    if (light.enabled) out.push_back(to_shading_light(light));
  return out;
}

ShadingContext make_shading_context(const Scene& scene, const RenderSettings& settings,
                                    std::span<const ShadingLight> lights) {
  ShadingContext c;
  c.model = settings.lighting;
  c.lights = lights;
  c.global_ambient = settings.ambient;
  c.eye = scene.camera.eye;
  const Vec3 back = scene.camera.eye - scene.camera.target;
  c.infinite_view = glm::length(back) > 0.0f ? glm::normalize(back) : Vec3(0.0f, 0.0f, 1.0f);
  c.local_viewer = settings.local_viewer;
  c.orthographic = scene.camera.orthographic();
  c.two_sided = settings.two_sided;
  c.toon_bands = settings.toon_bands;
  c.toon_rim = settings.toon_rim;
  return c;
}

LightIncidence light_incidence(const ShadingLight& light, Vec3 p) {
  LightIncidence in;
  if (light.position.w == 0.0f) {
    // Directional (w = 0): att = spot = 1 (OpenGL 2.1 §2.14.1).
    in.to_light = Vec3(light.position);
    in.distance = std::numeric_limits<float>::infinity();
    in.scale = 1.0f;
    return in;
  }
  const Vec3 d = Vec3(light.position) - p;
  in.distance = glm::length(d);
  if (!(in.distance > 0.0f)) return in;  // a light inside the surface point lights nothing
  in.to_light = d / in.distance;
  in.scale = attenuation(light.attenuation, in.distance) * spot_factor(light, in.to_light);
  return in;
}

Vec3 shade_side(const ShadingContext& context, Vec3 position, Vec3 n, const SurfaceMaterial& material,
                std::span<const float> visibility) {
  return shade_side(context, position, n, colours_of(material), visibility);
}

namespace {

// gooch (lighting.hpp): L = Le + gooch_tone(ρd, N·L) + f·ρs·max(N·H, 0)^n from the first light alone. A
// shadowed key light (visibility v) takes the tone toward k_cool, t = v·(1 + N·L)/2, and the highlight v·S.
Vec3 shade_gooch(const ShadingContext& context, Vec3 position, Vec3 n, Vec3 v, const SurfaceColours& m,
                 std::span<const float> visibility) {
  if (context.lights.empty()) return m.emission;
  const LightIncidence in = light_incidence(context.lights.front(), position);
  const float visible = visibility.empty() ? 1.0f : visibility.front();
  const float n_dot_l = glm::dot(n, in.to_light);
  const float shadowed_n_dot_l = visible < 1.0f ? visible * (1.0f + n_dot_l) - 1.0f : n_dot_l;
  Vec3 colour = m.emission + gooch_tone(m.diffuse, shadowed_n_dot_l);
  if (n_dot_l > 0.0f && visible > 0.0f)  // f = 0 where N·L ≤ 0
    colour += visible * blinn_phong_specular(n, half_vector(in.to_light, v), m.shininess) * m.specular;
  return colour;
}

}  // namespace

Vec3 shade_side(const ShadingContext& context, Vec3 position, Vec3 n, const SurfaceColours& m,
                std::span<const float> visibility) {
  // GL_LIGHTING disabled: the current colour, unlit (OpenGL 2.1 §2.14: "the color is ... the current color").
  if (context.model == LightingModel::none) return glm::clamp(m.diffuse, Vec3(0.0f), Vec3(1.0f));
  // Baked light: the stored radiance, unlit and unclamped (the Renderer draws these with ρd = 1, so ρd is c).
  if (context.model == LightingModel::baked) return m.diffuse;
  const bool gl = context.model == LightingModel::gl;
  const bool true_view = (!gl || context.local_viewer) && !context.orthographic;
  const Vec3 to_eye = context.eye - position;
  const float eye_distance = glm::length(to_eye);
  const Vec3 v = true_view && eye_distance > 0.0f ? to_eye / eye_distance : context.infinite_view;
  if (context.model == LightingModel::gooch) return shade_gooch(context, position, n, v, m, visibility);
  const bool toon = context.model == LightingModel::toon;

  // Le + ρa·A
  Vec3 colour = m.emission + m.ambient * context.global_ambient;

  for (std::size_t i = 0; i < context.lights.size(); ++i) {
    const ShadingLight& light = context.lights[i];
    const LightIncidence in = light_incidence(light, position);
    if (in.scale == 0.0f) continue;
    const float visible = i < visibility.size() ? visibility[i] : 1.0f;
    const Vec3 ambient = m.ambient * light.ambient;
    if (!(visible > 0.0f)) {  // in shadow: exactly the light with d_l = s_l = 0
      colour += in.scale * ambient;
      continue;
    }
    const float n_dot_l = glm::dot(n, in.to_light);
    const float cosine = toon ? toon_band(n_dot_l, context.toon_bands) : lambert_cosine(n, in.to_light);
    const Vec3 diffuse = cosine * m.diffuse * light.diffuse;
    Vec3 specular_term(0.0f);
    if (n_dot_l > 0.0f) {  // f = 0 where N·L ≤ 0
      float specular = 0.0f;
      switch (context.model) {
        case LightingModel::lambert:
        case LightingModel::none:
        case LightingModel::baked: break;
        case LightingModel::gooch: break;
        case LightingModel::toon:
          specular = toon_highlight(glm::dot(n, half_vector(in.to_light, v)), m.shininess);
          if (context.toon_rim) specular += toon_rim(glm::dot(n, v), n_dot_l);
          break;
        case LightingModel::phong: specular = phong_specular(n, in.to_light, v, m.shininess); break;
        case LightingModel::blinn_phong:
        case LightingModel::gl: specular = blinn_phong_specular(n, half_vector(in.to_light, v), m.shininess); break;
      }
      specular_term = specular * m.specular * light.specular;
    }
    // Unshadowed, the sum keeps the order (a + d) + s, so that images without shadows stay bit-for-bit.
    const Vec3 term = visible < 1.0f ? ambient + visible * (diffuse + specular_term) : ambient + diffuse + specular_term;
    colour += in.scale * term;
  }
  // OpenGL clamps each lit colour to [0,1]; the gl model does the same, on purpose, to match it.
  if (gl) colour = glm::clamp(colour, Vec3(0.0f), Vec3(1.0f));
  return colour;
}

Vec3 shade(const ShadingContext& context, const SurfacePoint& point, const Material& material,
           std::span<const float> visibility) {
  if (!point.front_facing && context.two_sided)
    return shade_side(context, point.position, -point.normal, material.back, visibility);
  return shade_side(context, point.position, point.normal, material.front, visibility);
}

}  // namespace shadelab
