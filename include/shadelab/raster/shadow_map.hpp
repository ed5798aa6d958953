// shadelab/raster/shadow_map.hpp — shadow maps: the rasterizer's shadow test (settings.shadows).
//
// Owns: the depth maps seen from each light (drawn with the same pipeline, depth only), how they are
// fitted to the scene, and the per-fragment lookup — depth bias and percentage-closer filtering — that
// says how much of each light reaches a surface point. Must not touch: the lighting models (the lookup
// only yields a visibility per light, which shade() takes), the ray back end.
//
// Maps, by light:
//   directional (w = 0)                        one orthographic map fitted to the scene's bounds
//   spot with cutoff ≤ 60°                     one perspective map, fov = 2·cutoff (+ a PCF margin)
//   point, gl positional, wider spots          a cube: six perspective faces of 90° (+ a PCF margin)
// Each texel holds the window depth z_win ∈ [0, 1] the pipeline wrote (GL_LESS, both faces drawn, so
// one-sided planes cast shadows too).
//
// The test, as the ray back end decides it (shadow rays from the shading point), per fragment:
//   1. a light on the far side of the surface's geometric plane (seen from the viewer) — and, on smooth
//      surfaces, of the smooth tangent plane too — is blocked by the surface itself: visibility 0;
//   2. otherwise the fraction of PCF taps that see the point: a 3×3 box of bilinear lookups, i.e. 4×4
//      texels with weights (1−f, 1, 1, f)/3 per axis, each tap comparing its texel with the depth of the
//      receiver's plane at that texel's centre (receiver-plane depth: z_win is affine on screen for a
//      plane, so the plane gives each tap its exact depth and a lit plane shows no acne at any angle),
//      less a bias b = b0 + k·DZ — glPolygonOffset's units + factor·(max depth slope per texel) — for
//      rounding and for the facets of curved surfaces;
//   3. with a normal-offset bias: each lookup is made at p + k·T·sinθ·ns, ns the shading normal, T the
//      world size of a texel at p, θ the angle between ns and the light — the receiver moved off the
//      surface by a texel at grazing light, none at normal incidence, so the map's finite texels never
//      shadow a curved receiver's own neighbourhood (curved: a ShadowTriangle whose vertex normals turn
//      from its facet's; a plane's receiver-plane depth is exact, and its shadows' edges stay put).
// On smooth low-poly surfaces (a ShadowTriangle given) the test is made, as in the ray back end, at the
// point of the smooth surface (shading/shadow_terminator.hpp, Hanika 2021) with the smooth tangent plane
// as the receiver's plane where it faces the light.
// Results do not depend on the number of threads: the maps are drawn with the pipeline (bit-for-bit for
// any thread count) and the lookup is a pure function.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "shadelab/core/math.hpp"
#include "shadelab/scene/scene.hpp"
#include "shadelab/shading/lighting.hpp"

namespace shadelab {

struct ShadowMapOptions {
  int single_size = 2048;    // texels per side of a directional or spot map
  int cube_face_size = 1024; // texels per side of each of a cube's six faces
};

// Lights past this many (in the scene's enabled order) cast no shadows: each costs a map and a lookup.
inline constexpr std::size_t kMaxShadowedLights = 16;

// One depth map seen from a light.
struct ShadowMapFace {
  Mat4 world_to_clip{1.0f};     // P·V of the light's view
  Mat4 plane_to_clip{1.0f};     // (P·V)⁻ᵀ: carries a world plane (n, −n·p) into clip space
  int size = 0;                 // texels per side
  float texel_depth = 0.0f;     // z_win across one texel's footprint, times clip w (1 for orthographic)
  float texel_size = 0.0f;      // world size of one texel, divided by clip w (1 for orthographic)
  std::vector<float> depth;     // size², row 0 at the top (window conventions of setup.hpp)
};

enum class ShadowMapKind { none, single, cube };

struct LightShadowMap {
  ShadowMapKind kind = ShadowMapKind::none;  // none: the light casts no shadow (visibility 1)
  Vec3 position{0.0f};                       // a cube's centre, for choosing the face
  std::vector<ShadowMapFace> faces;          // 1, or 6 in the order +x, −x, +y, −y, +z, −z
};

struct ShadowMaps {
  std::vector<LightShadowMap> lights;  // one per shading light, at most kMaxShadowedLights
};

// The maps for `lights` (the scene's lights in ShadingLight form, as shade() sees them).
ShadowMaps build_shadow_maps(const Scene& scene, std::span<const ShadingLight> lights, int threads,
                             const ShadowMapOptions& options = {});

// The normal-offset bias of a lookup: the unit shading normal on the receiver's lit side and sinθ, θ its
// angle to the light (none: a zero normal).
struct NormalOffset {
  Vec3 normal{0.0f};
  float sin_to_light = 0.0f;
};

// The fraction of `face`'s PCF taps that see world point p on the plane through p with normal n (any
// length, facing the light), p first moved by the normal offset. 1 where p lies outside the map.
float face_visibility(const ShadowMapFace& face, Vec3 p, Vec3 n, NormalOffset offset = {});

// The same for a light's map (the cube face is the major axis of p − position).
float map_visibility(const LightShadowMap& map, Vec3 p, Vec3 n, NormalOffset offset = {});

// A triangle's world corners and unit vertex normals: the smooth surface its shadow test starts on.
struct ShadowTriangle {
  std::array<Vec3, 3> position;
  std::array<Vec3, 3> normal;
};

// Each light's visibility at world point p of a surface with geometric normal `ng` (either orientation),
// written to out[i] for i < out.size() (out.size() = min(lights, kMaxShadowedLights)). `lit_normal`,
// where given, is the shading normal on the lit side: a light behind it adds nothing, so it is not
// tested. `smooth`, where given, is p's triangle with the vertex normals that light it: the test is then
// made on their smooth surface. Returns whether any light is (partly) shadowed; false means the
// unshadowed colour stands.
bool light_visibility(const ShadingContext& context, const ShadowMaps& maps, Vec3 p, Vec3 ng,
                      const Vec3* lit_normal, std::span<float> out, const ShadowTriangle* smooth = nullptr);

// Scratch for light_visibility in a fragment shader, on the stack (no allocation per pixel).
struct LightVisibility {
  std::array<float, kMaxShadowedLights> value;
  std::size_t count = 0;

  // Returns whether any light is shadowed at p; visible() then holds the visibilities for shade().
  bool compute(const ShadingContext& context, const ShadowMaps& maps, Vec3 p, Vec3 ng, const Vec3* lit_normal,
               const ShadowTriangle* smooth = nullptr) {
    count = std::min(maps.lights.size(), kMaxShadowedLights);
    return light_visibility(context, maps, p, ng, lit_normal, std::span<float>(value.data(), count), smooth);
  }
  std::span<const float> visible() const { return std::span<const float>(value.data(), count); }
};

}  // namespace shadelab
