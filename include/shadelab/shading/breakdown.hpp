// shadelab/shading/breakdown.hpp — shade_side()'s sum, term by term: the numbers behind one lit colour.
//
// Owns: the record of each term of the lighting sum (lighting.hpp) at one point, for `shadelab explain`
// and for teaching. It is not a second implementation: shade_side() and explain_shade_side() run the one
// loop of lighting.cpp (sum_light_terms), which evaluates every model's terms in one place
// (light_terms); explain_shade_side() only also writes down what that loop computed. So
//   explain_shade_side(c, p, n, m, v).colour == shade_side(c, p, n, m, v)   bit for bit.
// A new lighting model adds its terms to light_terms() and its name to the switch there; nothing here
// changes (its S and cosines land in the same fields).
#pragma once

#include <span>
#include <vector>

#include "shadelab/shading/lighting.hpp"

namespace shadelab {

// One light's bracket in the sum L = Le + ρa·A + Σ att·spot·(ρa·a_l + v·(ρd·max(N·L,0)·d_l + f·ρs·S·s_l)).
struct LightTerms {
  Vec3 ambient{0.0f};    // ρa·a_l (never shadowed)
  Vec3 diffuse{0.0f};    // ρd·max(N·L,0)·d_l
  Vec3 specular{0.0f};   // f·ρs·S·s_l, f = 1 where N·L > 0
  float n_dot_l = 0.0f;  // N·L
  float specular_cosine = 0.0f;  // R·V (phong) or N·H (blinn-phong, gl), before max() and the power; 0 otherwise
  float specular_factor = 0.0f;  // S = max(cosine, 0)^n; 0 for lambert and where N·L ≤ 0
  Vec3 bracket{0.0f};    // ρa·a_l + v·(diffuse + specular) (v = 1: ambient + diffuse + specular)
};

// Light i at the point: where it is, how much of it arrives, and its terms.
struct LightBreakdown {
  LightIncidence incidence;   // L (unit, toward the light), d, att·spot
  float attenuation = 1.0f;   // 1/(kc + kl·d + kq·d²); 1 for a directional light
  float spot = 1.0f;          // (−L·ŝ)^exponent inside the cone, 0 outside, 1 without one
  float visibility = 1.0f;    // v: 1 lit, 0 in shadow
  bool skipped = false;       // att·spot = 0: the light adds nothing and its terms were not evaluated
  LightTerms terms;
  Vec3 contribution{0.0f};    // att·spot·bracket, what the light adds to L
};

struct ShadingBreakdown {
  LightingModel model = LightingModel::blinn_phong;
  Vec3 position{0.0f};
  Vec3 normal{0.0f};     // N as lit (flipped on a two-sided back face)
  Vec3 view{0.0f};       // V
  bool infinite_viewer = false;  // V is eye-space +Z everywhere (gl without the local viewer, an orthographic camera)
  SurfaceColours colours;
  Vec3 emission{0.0f};        // Le
  Vec3 global_ambient{0.0f};  // ρa·A
  std::vector<LightBreakdown> lights;  // one per light of the context, in order
  Vec3 sum{0.0f};        // Le + ρa·A + Σ contributions (none: ρd), before any clamp
  bool clamped = false;  // gl and none clamp the sum to [0,1]
  Vec3 colour{0.0f};     // shade_side()'s value
};

// shade_side() with every term written down (see the top).
ShadingBreakdown explain_shade_side(const ShadingContext& context, Vec3 position, Vec3 normal,
                                    const SurfaceColours& colours, std::span<const float> visibility = {});
// shade()'s choice of side (the back, normal flipped, on a two-sided back face), explained.
ShadingBreakdown explain_shade(const ShadingContext& context, const SurfacePoint& point, const Material& material,
                               std::span<const float> visibility = {});

}  // namespace shadelab
