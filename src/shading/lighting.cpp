#include "shadelab/shading/lighting.hpp"

#include <cmath>

#include "shadelab/core/transform.hpp"
#include "shadelab/shading/breakdown.hpp"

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

// One light's bracket at a point with normal n, view v and visibility `visible` (breakdown.hpp): the only
// place where the models' terms are evaluated. A new model adds its case here.
//   toon: max(N·L,0) becomes toon_band(N·L, bands), S the hard highlight toon_highlight(N·H, n) (+ the rim)
inline LightTerms light_terms(const ShadingContext& context, const ShadingLight& light, Vec3 to_light, Vec3 n, Vec3 v,
                              const SurfaceColours& m, float visible) {
  const LightingModel model = context.model;
  LightTerms t;
  t.ambient = m.ambient * light.ambient;
  t.n_dot_l = glm::dot(n, to_light);
  if (!(visible > 0.0f)) {  // in shadow: exactly the light with d_l = s_l = 0
    t.bracket = t.ambient;
    return t;
  }
  const float cosine = model == LightingModel::toon ? toon_band(t.n_dot_l, context.toon_bands) : lambert_cosine(n, to_light);
  t.diffuse = cosine * m.diffuse * light.diffuse;
  if (t.n_dot_l > 0.0f) {  // f = 0 where N·L ≤ 0
    switch (model) {
      case LightingModel::lambert:
      case LightingModel::none:
      case LightingModel::baked:
      case LightingModel::gooch: break;
      case LightingModel::toon:
        t.specular_cosine = glm::dot(n, half_vector(to_light, v));
        t.specular_factor = toon_highlight(t.specular_cosine, m.shininess);
        if (context.toon_rim) t.specular_factor += toon_rim(glm::dot(n, v), t.n_dot_l);
        break;
      case LightingModel::phong:
        t.specular_cosine = reflection_cosine(n, to_light, v);
        t.specular_factor = specular_power(t.specular_cosine, m.shininess);
        break;
      case LightingModel::blinn_phong:
      case LightingModel::gl:
        t.specular_cosine = glm::dot(n, half_vector(to_light, v));
        t.specular_factor = specular_power(t.specular_cosine, m.shininess);
        break;
    }
    t.specular = t.specular_factor * m.specular * light.specular;
  }
  // Unshadowed, the sum keeps the order (a + d) + s, so that images without shadows stay bit-for-bit.
  t.bracket = visible < 1.0f ? t.ambient + visible * (t.diffuse + t.specular) : t.ambient + t.diffuse + t.specular;
  return t;
}

// gooch (lighting.hpp): L = Le + gooch_tone(ρd, N·L) + f·ρs·max(N·H, 0)^n from the first light alone, by its
// direction (no attenuation, cone or colour). A shadowed key light (visibility v) takes the tone toward
// k_cool, t = v·(1 + N·L)/2, and the highlight v·S. The tone is the "diffuse" term, the highlight the
// "specular" one.
inline LightTerms gooch_terms(const LightIncidence& in, Vec3 n, Vec3 v, const SurfaceColours& m, float visible) {
  LightTerms t;
  t.n_dot_l = glm::dot(n, in.to_light);
  const float shadowed_n_dot_l = visible < 1.0f ? visible * (1.0f + t.n_dot_l) - 1.0f : t.n_dot_l;
  t.diffuse = gooch_tone(m.diffuse, shadowed_n_dot_l);
  if (t.n_dot_l > 0.0f && visible > 0.0f) {  // f = 0 where N·L ≤ 0
    t.specular_cosine = glm::dot(n, half_vector(in.to_light, v));
    t.specular_factor = blinn_phong_specular(n, half_vector(in.to_light, v), m.shininess);
    t.specular = visible * t.specular_factor * m.specular;
  }
  t.bracket = t.diffuse + t.specular;
  return t;
}

struct LitSum {
  Vec3 sum{0.0f};     // before the clamp
  Vec3 colour{0.0f};  // after it (gl, none)
};

// L = Le + ρa·A + Σ att·spot·bracket_i, then OpenGL's clamp for gl; none: ρd clamped. `record(i, incidence,
// terms)` sees each light that adds something (att·spot ≠ 0): shade_side() records nothing,
// explain_shade_side() everything, so the two run the same arithmetic.
template <class Record>
inline LitSum sum_light_terms(const ShadingContext& context, Vec3 position, Vec3 n, const SurfaceColours& m,
                              std::span<const float> visibility, Record&& record) {
  // GL_LIGHTING disabled: the current colour, unlit (OpenGL 2.1 §2.14: "the color is ... the current color").
  if (context.model == LightingModel::none) return {m.diffuse, glm::clamp(m.diffuse, Vec3(0.0f), Vec3(1.0f))};
  // Baked light: the stored radiance, unlit and unclamped (the Renderer draws these with ρd = 1, so ρd is c).
  if (context.model == LightingModel::baked) return {m.diffuse, m.diffuse};
  const Vec3 v = view_vector(context, position);
  if (context.model == LightingModel::gooch) {
    if (context.lights.empty()) return {m.emission, m.emission};
    LightIncidence in = light_incidence(context.lights.front(), position);
    in.scale = 1.0f;  // by direction alone
    const LightTerms terms = gooch_terms(in, n, v, m, visibility.empty() ? 1.0f : visibility.front());
    record(0, in, terms);
    const Vec3 colour = (m.emission + terms.diffuse) + terms.specular;  // the order shade() always summed in
    return {colour, colour};
  }

  // Le + ρa·A
  Vec3 colour = m.emission + m.ambient * context.global_ambient;

  for (std::size_t i = 0; i < context.lights.size(); ++i) {
    const ShadingLight& light = context.lights[i];
    const LightIncidence in = light_incidence(light, position);
    if (in.scale == 0.0f) continue;
    const float visible = i < visibility.size() ? visibility[i] : 1.0f;
    const LightTerms terms = light_terms(context, light, in.to_light, n, v, m, visible);
    colour += in.scale * terms.bracket;
    record(i, in, terms);
  }
  // OpenGL clamps each lit colour to [0,1]; the gl model does the same, on purpose, to match it.
  if (context.model == LightingModel::gl) return {colour, glm::clamp(colour, Vec3(0.0f), Vec3(1.0f))};
  return {colour, colour};
}

}  // namespace

Vec3 view_vector(const ShadingContext& context, Vec3 position) {
  const bool gl = context.model == LightingModel::gl;
  const bool true_view = (!gl || context.local_viewer) && !context.orthographic;
  const Vec3 to_eye = context.eye - position;
  const float eye_distance = glm::length(to_eye);
  return true_view && eye_distance > 0.0f ? to_eye / eye_distance : context.infinite_view;
}

Vec3 shade_side(const ShadingContext& context, Vec3 position, Vec3 n, const SurfaceColours& m,
                std::span<const float> visibility) {
  return sum_light_terms(context, position, n, m, visibility, [](std::size_t, const LightIncidence&, const LightTerms&) {})
      .colour;
}

Vec3 shade(const ShadingContext& context, const SurfacePoint& point, const Material& material,
           std::span<const float> visibility) {
  if (!point.front_facing && context.two_sided)
    return shade_side(context, point.position, -point.normal, material.back, visibility);
  return shade_side(context, point.position, point.normal, material.front, visibility);
}

ShadingBreakdown explain_shade_side(const ShadingContext& context, Vec3 position, Vec3 n, const SurfaceColours& m,
                                    std::span<const float> visibility) {
  ShadingBreakdown b;
  b.model = context.model;
  b.position = position;
  b.normal = n;
  b.view = view_vector(context, position);
  b.infinite_viewer = context.orthographic || (context.model == LightingModel::gl && !context.local_viewer);
  b.colours = m;
  // What each model's sum is made of: none and baked are one colour, unlit; gooch has no ambient term.
  const bool unlit = context.model == LightingModel::none || context.model == LightingModel::baked;
  b.emission = context.model == LightingModel::baked ? Vec3(0.0f) : m.emission;
  b.global_ambient = unlit || context.model == LightingModel::gooch ? Vec3(0.0f) : m.ambient * context.global_ambient;
  b.lights.resize(unlit ? 0 : context.lights.size());
  for (std::size_t i = 0; i < b.lights.size(); ++i) {  // what the loop skips (att·spot = 0) is still shown
    const ShadingLight& light = context.lights[i];
    LightBreakdown& l = b.lights[i];
    l.incidence = light_incidence(light, position);
    l.skipped = true;
    l.visibility = i < visibility.size() ? visibility[i] : 1.0f;
    if (light.position.w != 0.0f && l.incidence.distance > 0.0f) {
      l.attenuation = attenuation(light.attenuation, l.incidence.distance);
      l.spot = spot_factor(light, l.incidence.to_light);
    }
  }
  const LitSum lit = sum_light_terms(context, position, n, m, visibility,
                                     [&](std::size_t i, const LightIncidence& in, const LightTerms& terms) {
                                       b.lights[i].skipped = false;
                                       b.lights[i].terms = terms;
                                       b.lights[i].contribution = in.scale * terms.bracket;
                                     });
  b.sum = lit.sum;
  b.colour = lit.colour;
  b.clamped = clamps_colour(context.model);
  return b;
}

ShadingBreakdown explain_shade(const ShadingContext& context, const SurfacePoint& point, const Material& material,
                               std::span<const float> visibility) {
  if (!point.front_facing && context.two_sided)
    return explain_shade_side(context, point.position, -point.normal, colours_of(material.back), visibility);
  return explain_shade_side(context, point.position, point.normal, colours_of(material.front), visibility);
}

}  // namespace shadelab
