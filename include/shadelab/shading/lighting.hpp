// shadelab/shading/lighting.hpp — the lighting models: one implementation, called by every renderer.
//
// Flat, Gouraud and Phong shading, and every ray hit, differ only in *where* shade() is called.
// Each term is a small pure function under its formula. Lighting happens in world space (the view
// transform is rigid, so every dot product equals its eye-space value).
//
// Every scene light is first brought to one form, ShadingLight: glLight's parameter set, in OpenGL's
// colour units, where a light colour c lights a surface facing it with radiance ρ·c. A radiometric
// light of irradiance E (at normal incidence) is therefore the colour E/π:
//   point  Φ: positional, diffuse = specular = I/π with I = Φ·color/4π, attenuation 1/d²
//   spot   Φ: as point, with the cone (cutoff, exponent)
//   directional E: w = 0, diffuse = specular = E·color/π
//   gl: as given.
// All four models then evaluate one sum; they differ only in the specular term and in the clamp:
//   L = Le + ρa·A + Σ att·spot·(ρa·a_l + ρd·max(N·L,0)·d_l + f·ρs·S·s_l)
//   lambert      S = 0                         — for a point light ρd·cosθ·Φ/(4π²d²) = (ρd/π) cosθ Φ/(4πd²)
//   phong        S = max(R·V, 0)^n             (Phong 1975)
//   blinn-phong  S = max(N·H, 0)^n             (Blinn 1977)
//   gl           S = max(N·H, 0)^n, and L clamped to [0,1]; V = eye-space +Z without the local viewer
//                                              (OpenGL 2.1 §2.14.1)
//   none         L = ρd, clamped to [0,1]: OpenGL with GL_LIGHTING disabled (the current colour, unlit)
//   baked        L = ρd, unclamped: the light stored in the vertex colours c, which multiply ρd; the
//                Renderer draws a baked frame with every ρd = 1 and no maps, so L = c exactly
// with f = 1 where N·L > 0 and 0 elsewhere. So `gl` is `blinn-phong` with OpenGL's clamp and viewer
// conventions, and a legacy OpenGL light (diffuse 1) gives the same picture under every model.
//
// The two non-photorealistic models (terms below, under "non-photorealistic models"):
//   toon   the same sum with the cosine in steps and a hard highlight:
//          L = Le + ρa·A + Σ att·spot·(ρa·a_l + ρd·B(N·L)·d_l + f·ρs·(T(N·H) + rim)·s_l)
//          B = toon_band, T = toon_highlight, rim = toon_rim (with settings.toon_rim only)
//   gooch  Gooch et al. 1998, driven by the FIRST enabled light alone (the key light; the others are
//          left out, and neither distance, cone nor colour dims it — the tones are display colours):
//          L = Le + gooch_tone(ρd, N·L) + f·ρs·max(N·H, 0)^n; no light: L = Le.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "shadelab/core/math.hpp"
#include "shadelab/scene/light.hpp"
#include "shadelab/scene/material.hpp"
#include "shadelab/scene/scene.hpp"
#include "shadelab/scene/settings.hpp"

namespace shadelab {

// glLight's parameters, in world space, ready for shading.
struct ShadingLight {
  Vec4 position{0.0f, 0.0f, 1.0f, 0.0f};  // w = 0: direction toward the light (unit); w = 1: a point
  Vec3 ambient{0.0f};
  Vec3 diffuse{0.0f};
  Vec3 specular{0.0f};
  Vec3 attenuation{1.0f, 0.0f, 0.0f};  // kc, kl, kq
  Vec3 spot_direction{0.0f, 0.0f, -1.0f};  // unit
  float spot_exponent = 0.0f;
  float spot_cos_cutoff = -1.0f;  // cos(cutoff); -1 = no cone (cutoff 180)
};

// The enabled lights of a scene in ShadingLight form (disabled lights are left out).
std::vector<ShadingLight> prepare_lights(std::span<const Light> lights);
ShadingLight to_shading_light(const Light& light);

// Everything shade() needs that is the same for every point of a render.
struct ShadingContext {
  LightingModel model = LightingModel::blinn_phong;
  std::span<const ShadingLight> lights;
  Vec3 global_ambient{0.2f};
  Vec3 eye{0.0f};            // the camera position, world space
  Vec3 infinite_view{0.0f, 0.0f, 1.0f};  // eye-space +Z in world space: normalize(eye − target)
  bool local_viewer = false; // read by the gl model only; the others always use the true view vector
  bool orthographic = false; // an orthographic camera's eye is at infinity: V = infinite_view everywhere
  bool two_sided = false;
  int toon_bands = 4;     // toon: lit steps of the cosine
  bool toon_rim = false;  // toon: the rim highlight
};

ShadingContext make_shading_context(const Scene& scene, const RenderSettings& settings,
                                    std::span<const ShadingLight> lights);

// A point to be lit, in world space.
struct SurfacePoint {
  Vec3 position{0.0f};
  Vec3 normal{0.0f, 1.0f, 0.0f};  // unit shading normal, as the geometry gives it (not yet flipped)
  bool front_facing = true;
};

// ---- the terms, each under its formula -------------------------------------------------------

// Lambert's cosine law: max(N·L, 0).
inline float lambert_cosine(Vec3 n, Vec3 l) { return glm::max(glm::dot(n, l), 0.0f); }

// The specular power S = max(cos, 0)^n of a specular cosine (R·V or N·H) and the shininess n.
inline float specular_power(float cosine, float shininess) { return std::pow(glm::max(cosine, 0.0f), shininess); }

// Phong's specular cosine R·V with R = 2(N·L)N − L, the mirror image of L about N; S = max(R·V, 0)^n.
inline float reflection_cosine(Vec3 n, Vec3 l, Vec3 v) {
  const Vec3 r = 2.0f * glm::dot(n, l) * n - l;
  return glm::dot(r, v);
}
inline float phong_specular(Vec3 n, Vec3 l, Vec3 v, float shininess) {
  return specular_power(reflection_cosine(n, l, v), shininess);
}

// Blinn's specular term: max(N·H, 0)^n with the half vector H = normalize(L + V).
inline Vec3 half_vector(Vec3 l, Vec3 v) {
  const Vec3 h = l + v;
  const float len = glm::length(h);
  return len > 0.0f ? h / len : Vec3(0.0f);
}
inline float blinn_phong_specular(Vec3 n, Vec3 h, float shininess) { return specular_power(glm::dot(n, h), shininess); }

// Distance attenuation: 1 / (kc + kl·d + kq·d²).
inline float attenuation(Vec3 k, float d) {
  const float denom = k.x + k.y * d + k.z * d * d;
  return denom > 0.0f ? 1.0f / denom : 0.0f;
}

// Spot factor: (−L·ŝ)^exponent inside the cone −L·ŝ ≥ cos(cutoff), 0 outside; 1 with no cone.
inline float spot_factor(const ShadingLight& light, Vec3 to_light) {
  if (light.spot_cos_cutoff <= -1.0f) return 1.0f;
  const float cos_alpha = glm::dot(-to_light, light.spot_direction);
  if (cos_alpha < light.spot_cos_cutoff) return 0.0f;
  return std::pow(glm::max(cos_alpha, 0.0f), light.spot_exponent);
}

// ---- non-photorealistic models: the toon (cel) terms and Gooch's tones -------------------------

// Toon diffuse: the cosine in `bands` lit steps, B = ⌈bands·max(N·L, 0)⌉ / bands — 0 where N·L ≤ 0 (the
// terminator stays where Lambert's is), 1/bands just past it, 1 where N·L > (bands − 1)/bands.
inline float toon_band(float cos_theta, int bands) {
  if (!(cos_theta > 0.0f)) return 0.0f;
  const float steps = static_cast<float>(bands);
  return std::min(std::ceil(cos_theta * steps), steps) / steps;
}

// Toon highlight: Blinn-Phong's term thresholded, T = 1 where max(N·H, 0)^n ≥ ½, else 0 — a disc of one
// colour whose edge is Blinn-Phong's half-intensity contour.
inline constexpr float kToonHighlightThreshold = 0.5f;
inline float toon_highlight(float n_dot_h, float shininess) {
  return std::pow(std::max(n_dot_h, 0.0f), shininess) >= kToonHighlightThreshold ? 1.0f : 0.0f;
}

// Toon rim: 1 on the lit side (N·L > 0) where the surface turns away from the viewer, N·V ≤ 0.3 (the
// normal more than 72.5° from V), else 0 — a bright band along the lit part of the silhouette.
inline constexpr float kToonRimCosine = 0.3f;
inline float toon_rim(float n_dot_v, float n_dot_l) {
  return n_dot_l > 0.0f && n_dot_v <= kToonRimCosine ? 1.0f : 0.0f;
}

// Gooch et al. 1998, "A Non-Photorealistic Lighting Model for Automatic Technical Illustration", with the
// paper's defaults b = 0.4, y = 0.4, α = 0.2, β = 0.6.
struct GoochParams {
  float blue = 0.4f;    // b: the cool tone's blue
  float yellow = 0.4f;  // y: the warm tone's yellow
  float alpha = 0.2f;   // α: how much of ρd the cool tone keeps
  float beta = 0.6f;    // β: how much of ρd the warm tone keeps
};
// k_cool = (0, 0, b) + α·kd
inline Vec3 gooch_cool(Vec3 kd, const GoochParams& p = {}) { return Vec3(0.0f, 0.0f, p.blue) + p.alpha * kd; }
// k_warm = (y, y, 0) + β·kd
inline Vec3 gooch_warm(Vec3 kd, const GoochParams& p = {}) { return Vec3(p.yellow, p.yellow, 0.0f) + p.beta * kd; }
// The blend weight t = (1 + N·L)/2: 0 facing away from the light, ½ at the terminator, 1 facing it.
inline float gooch_weight(float n_dot_l) { return 0.5f * (1.0f + n_dot_l); }
// I = t·k_warm + (1 − t)·k_cool
inline Vec3 gooch_tone(Vec3 kd, float n_dot_l, const GoochParams& p = {}) {
  const float t = gooch_weight(n_dot_l);
  return t * gooch_warm(kd, p) + (1.0f - t) * gooch_cool(kd, p);
}

// The direction toward the light (unit) and att·spot at point p.
struct LightIncidence {
  Vec3 to_light{0.0f};
  float distance = 0.0f;  // infinity for directional lights
  float scale = 0.0f;     // att·spot
};
LightIncidence light_incidence(const ShadingLight& light, Vec3 p);

// The view vector V at `position`: toward the eye, or eye-space +Z (context.infinite_view) for an
// orthographic camera and for the gl model without the local viewer.
Vec3 view_vector(const ShadingContext& context, Vec3 position);

// ---- the one shading function -----------------------------------------------------------------

// The radiance (lambert, phong, blinn-phong) or the OpenGL colour (gl) leaving `point` toward the
// eye. Back faces with two_sided use the flipped normal and the `back` side of the material.
//
// Shadows: `visibility[i]` ∈ [0,1] scales light i's diffuse and specular terms (its ambient a_l is never
// shadowed): L = … + att·spot·(ρa·a_l + v_i·(ρd·max(N·L,0)·d_l + f·ρs·S·s_l)). Lights past the end of the
// span, and every light when it is empty (the default), have v = 1 and are summed exactly as without it;
// v = 0 gives exactly the light with zero diffuse and specular.
Vec3 shade(const ShadingContext& context, const SurfacePoint& point, const Material& material,
           std::span<const float> visibility = {});

// The numbers of one material side that lighting reads: a SurfaceMaterial without its texture paths,
// or with its textures already applied at a point (surface.hpp). Plain floats, so a textured pixel can
// build one without copying the material's strings.
struct SurfaceColours {
  Vec3 ambient{0.2f};
  Vec3 diffuse{0.8f};
  Vec3 specular{0.0f};
  Vec3 emission{0.0f};
  float shininess = 0.0f;
};
inline SurfaceColours colours_of(const SurfaceMaterial& m) {
  return SurfaceColours{m.ambient, m.diffuse, m.specular, m.emission, m.shininess};
}

// The same with the side already chosen and the normal already oriented.
Vec3 shade_side(const ShadingContext& context, Vec3 position, Vec3 normal, const SurfaceMaterial& material,
                std::span<const float> visibility = {});
Vec3 shade_side(const ShadingContext& context, Vec3 position, Vec3 normal, const SurfaceColours& colours,
                std::span<const float> visibility = {});

// What a user should hear once per render about the lights and materials under `settings.lighting`:
//   gl: a shininess or a gl light's spot exponent above 128 (glMaterial and glLight refuse them with
//       GL_INVALID_VALUE; rendered as given), and more than 8 enabled gl lights (OpenGL stops at 8);
//   lambert, phong, blinn-phong: a material side that reflects more than it receives — a channel of
//       ρa, ρd or ρs above 1, or ρd + ρs above 1 (each named, with its material).
std::vector<std::string> lighting_warnings(const Scene& scene, const RenderSettings& settings);

}  // namespace shadelab
