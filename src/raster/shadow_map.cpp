// src/raster/shadow_map.cpp — drawing shadow maps from the lights and looking them up (shadow_map.hpp).
#include "shadelab/raster/shadow_map.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "shadelab/core/transform.hpp"
#include "shadelab/raster/pipeline.hpp"
#include "shadelab/shading/shadow_terminator.hpp"

namespace shadelab {
namespace {

// Writes depth only: the map pass of the pipeline.
struct DepthShader {
  static constexpr int varying_count = 0;
  static constexpr bool writes_colour = false;
  Mat4 model_to_clip{1.0f};

  Vec4 vertex(const VertexInput& in, Varyings<0>&) const { return model_to_clip * Vec4(in.position, 1.0f); }
  Vec3 fragment(const Varyings<0>&, const FragmentContext&) const { return Vec3(0.0f); }
};
static_assert(RasterShader<DepthShader> && !ShaderTraits<DepthShader>::writes_colour);

// PCF reads up to 2.5 texels around a point: maps reach 4 texels past what they must cover, so that
// every tap of a point inside a spot's cone or a cube face lands on the map.
constexpr float kMarginTexels = 4.0f;
// A perspective map's near plane is at least this fraction of its far plane (z_win precision ~ n/d²).
constexpr float kNearFraction = 1.0e-3f;
// Spots narrower than this get one map; wider ones a cube (a single map's texels stretch toward 2·90°).
constexpr float kMaxSingleMapCutoffDegrees = 60.0f;

// Bias b = b0 + k·DZ + kt·(depth of one texel's footprint), in z_win. b0: ~16 float ulps at 1, for the
// rounding of the map's depth planes; k·DZ: the rounding of a steep plane's z = a·x + b·y + c; the texel
// term: the facets of a curved receiver, up to ~15° apart, rise in front of its plane by < ½ texel.
constexpr float kConstantBias = 1.0e-6f;
constexpr float kSlopeBias = 1.0f;
constexpr float kTexelBias = 0.5f;
// |∂z_win/∂texel| ≥ 1 is a plane seen edge-on from the light; its slope is clamped so nothing is NaN.
constexpr float kMaxSlope = 1.0f;
// The normal offset k, in texels at grazing light: PCF's footprint around the point is ±2 texels, and
// the facets of a curved receiver lie within about a texel of its smooth surface there.
constexpr float kNormalOffsetTexels = 1.0f;
// A plane's receiver-plane depth is exact (no acne at any angle), so there an offset would only move the
// shadow's edge: it is made on curved receivers only, whose vertex normals turn more than ~0.8° from the facet.
constexpr float kFlatCosine = 0.9999f;

const std::array<Vec3, 6> kCubeAxes{Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0),
                                    Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)};

Vec3 unit_or_zero(Vec3 v) {
  const float length = glm::length(v);
  return length > 0.0f ? v / length : Vec3(0.0f);
}

Vec3 up_for(Vec3 axis) { return std::abs(axis.y) < 0.9f ? Vec3(0.0f, 1.0f, 0.0f) : Vec3(0.0f, 0.0f, 1.0f); }

std::array<Vec3, 8> corners(const Bounds& b) {
  std::array<Vec3, 8> c;
  for (int i = 0; i < 8; ++i)
    c[static_cast<std::size_t>(i)] = Vec3(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z);
  return c;
}

// Draws every object's depth as seen through projection·view into a size² map.
ShadowMapFace draw_face(const Scene& scene, const Mat4& view, const Mat4& projection, int size, float texel_depth,
                        float texel_size, int threads) {
  ShadowMapFace face;
  face.world_to_clip = projection * view;
  // In double: the plane transform's rows feed the slopes of every lookup.
  face.plane_to_clip = Mat4(glm::transpose(glm::inverse(glm::dmat4(face.world_to_clip))));
  face.size = size;
  face.texel_depth = texel_depth;
  face.texel_size = texel_size;
  RenderTarget target = RenderTarget::depth_only(size, size);
  DrawOptions options;
  options.cull = CullMode::none;  // both sides occlude: a one-sided plane casts a shadow
  options.threads = threads;
  for (const Object& object : scene.objects) {
    const Mesh& mesh = scene.meshes[object.mesh];
    draw(DepthShader{face.world_to_clip * object.transform}, MeshView{mesh.positions, {}, {}, mesh.indices}, target,
         options);
  }
  face.depth = std::move(target.depth);
  return face;
}

// Directional: an orthographic view along the light, its box the scene's bounds as the light sees them.
LightShadowMap directional_map(const Scene& scene, const Bounds& bounds, Vec3 toward_light, int size, int threads) {
  const float radius = std::max(0.5f * glm::length(bounds.extent()), 1.0e-3f);
  const Vec3 eye = bounds.center() + toward_light * (2.0f * radius);
  const Mat4 view = look_at(eye, bounds.center(), up_for(toward_light));
  Vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
  for (Vec3 c : corners(bounds)) {
    const Vec3 e = transform_point(view, c);
    lo = glm::min(lo, e);
    hi = glm::max(hi, e);
  }
  const float margin = kMarginTexels / static_cast<float>(size) * std::max(hi.x - lo.x, hi.y - lo.y) + 1.0e-4f * radius;
  const float depth_margin = 0.01f * (hi.z - lo.z) + 1.0e-3f * radius;
  const float near = -hi.z - depth_margin, far = -lo.z + depth_margin;
  const Mat4 projection = orthographic(lo.x - margin, hi.x + margin, lo.y - margin, hi.y + margin, near, far);
  const float texel = (std::max(hi.x - lo.x, hi.y - lo.y) + 2.0f * margin) / static_cast<float>(size);
  LightShadowMap map;
  map.kind = ShadowMapKind::single;
  map.faces.push_back(draw_face(scene, view, projection, size, texel / (far - near), texel, threads));
  return map;
}

// Near and far planes around every point of the bounds, seen from `position`.
struct DepthRange {
  float near = 0.0f, far = 0.0f;
};
DepthRange depth_range(const Bounds& bounds, Vec3 position) {
  float far = 0.0f;
  for (Vec3 c : corners(bounds)) far = std::max(far, glm::length(c - position));
  const Vec3 outside = glm::max(glm::max(bounds.min - position, position - bounds.max), Vec3(0.0f));
  far = far * 1.01f + 1.0e-4f;
  return DepthRange{std::max(0.99f * glm::length(outside), kNearFraction * far), far};
}

// A perspective face looking along `axis` with tan(fov/2) = tan_half. A texel is (2·tan_half/S)·w wide at
// eye depth w, and texel_depth·(1/w) is the z_win depth of that footprint: (2·tan_half/S)·w · ∂z_win/∂d,
// ∂z_win/∂d = n·f/((f−n)·d²).
ShadowMapFace perspective_face(const Scene& scene, Vec3 position, Vec3 axis, float tan_half, const DepthRange& range,
                               int size, int threads) {
  const Mat4 view = look_at(position, position + axis, up_for(axis));
  const Mat4 projection = perspective(degrees(2.0f * std::atan(tan_half)), 1.0f, range.near, range.far);
  const float texel_depth =
      2.0f * tan_half / static_cast<float>(size) * range.near * range.far / (range.far - range.near);
  return draw_face(scene, view, projection, size, texel_depth, 2.0f * tan_half / static_cast<float>(size), threads);
}

}  // namespace

ShadowMaps build_shadow_maps(const Scene& scene, std::span<const ShadingLight> lights, int threads,
                             const ShadowMapOptions& options) {
  ShadowMaps maps;
  const Bounds bounds = scene.bounds();
  const std::size_t count = std::min(lights.size(), kMaxShadowedLights);
  maps.lights.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const ShadingLight& light = lights[i];
    // A light with no diffuse and no specular only adds its (never shadowed) ambient term.
    if (bounds.empty() || (light.diffuse == Vec3(0.0f) && light.specular == Vec3(0.0f))) continue;
    if (light.position.w == 0.0f) {
      maps.lights[i] = directional_map(scene, bounds, Vec3(light.position), options.single_size, threads);
      continue;
    }
    const Vec3 position(light.position);
    const DepthRange range = depth_range(bounds, position);
    LightShadowMap& map = maps.lights[i];
    map.position = position;
    if (light.spot_cos_cutoff >= std::cos(radians(kMaxSingleMapCutoffDegrees))) {
      const int size = options.single_size;
      const float tan_half = std::tan(std::acos(light.spot_cos_cutoff)) * (1.0f + 2.0f * kMarginTexels / size);
      map.kind = ShadowMapKind::single;
      map.faces.push_back(perspective_face(scene, position, light.spot_direction, tan_half, range, size, threads));
    } else {
      const int size = options.cube_face_size;
      const float tan_half = 1.0f + 2.0f * kMarginTexels / static_cast<float>(size);
      map.kind = ShadowMapKind::cube;
      for (Vec3 axis : kCubeAxes) map.faces.push_back(perspective_face(scene, position, axis, tan_half, range, size, threads));
    }
  }
  return maps;
}

// Percentage-closer filtering with receiver-plane depth (see shadow_map.hpp): 3×3 bilinear lookups, i.e.
// texels i0−1 … i0+2 with weights (1−f, 1, 1, f)/3 per axis around the point (u, v) in texels; tap (i, j)
// sees the point where map(i, j) ≥ z + ∂z/∂u·Δu + ∂z/∂v·Δv − b, with (Δu, Δv) from (u, v) to its centre.
// The normal offset moves p (and the receiver's plane with it) by k·T·sinθ along the shading normal, T
// the texel's world size at p: texel_size·w.
float face_visibility(const ShadowMapFace& face, Vec3 p, Vec3 n, NormalOffset offset) {
  Vec4 clip = face.world_to_clip * Vec4(p, 1.0f);
  if (!(clip.w > 0.0f)) return 1.0f;
  if (offset.sin_to_light > 0.0f) {
    p += (kNormalOffsetTexels * face.texel_size * clip.w * offset.sin_to_light) * offset.normal;
    clip = face.world_to_clip * Vec4(p, 1.0f);
    if (!(clip.w > 0.0f)) return 1.0f;
  }
  const float inv_w = 1.0f / clip.w;
  const float size = static_cast<float>(face.size);
  const float u = (clip.x * inv_w + 1.0f) * 0.5f * size;
  const float v = (1.0f - clip.y * inv_w) * 0.5f * size;
  const float z = (clip.z * inv_w + 1.0f) * 0.5f;
  if (!(z >= 0.0f && z <= 1.0f && u >= 0.0f && u <= size && v >= 0.0f && v <= size)) return 1.0f;  // not mapped

  // The receiver's plane in clip space, a·x + b·y + c·z + d·w = 0: z_ndc = −(a·x_ndc + b·y_ndc + d)/c, so
  // ∂z_win/∂u = −a/(c·S) and ∂z_win/∂v = b/(c·S) (u = (x+1)·S/2, v = (1−y)·S/2, z_win = (z+1)/2).
  const Vec4 plane = face.plane_to_clip * Vec4(n, -glm::dot(n, p));
  const auto clamp_slope = [](float g) { return std::abs(g) <= kMaxSlope ? g : std::copysign(kMaxSlope, g); };
  const float dz_du = clamp_slope(-plane.x / (plane.z * size));
  const float dz_dv = clamp_slope(plane.y / (plane.z * size));
  const float bias = kConstantBias + kSlopeBias * std::max(std::abs(dz_du), std::abs(dz_dv)) +
                     kTexelBias * face.texel_depth * inv_w;
  const float z_biased = z - bias;

  const float s = u - 0.5f, t = v - 0.5f;  // texel centres at integer (s, t)
  const float s0 = std::floor(s), t0 = std::floor(t);
  const float fx = s - s0, fy = t - t0;
  const std::array<float, 4> wx{1.0f - fx, 1.0f, 1.0f, fx}, wy{1.0f - fy, 1.0f, 1.0f, fy};
  const int i0 = static_cast<int>(s0) - 1, j0 = static_cast<int>(t0) - 1;
  float shadowed = 0.0f;
  bool any_lit = false, any_shadowed = false;
  for (int b = 0; b < 4; ++b) {
    const int j = j0 + b;
    if (wy[static_cast<std::size_t>(b)] == 0.0f) continue;
    const float dv = static_cast<float>(j) - t;
    for (int a = 0; a < 4; ++a) {
      const int i = i0 + a;
      const float w = wx[static_cast<std::size_t>(a)] * wy[static_cast<std::size_t>(b)];
      if (w == 0.0f) continue;
      if (i < 0 || j < 0 || i >= face.size || j >= face.size) {  // off the map: nothing was drawn there
        any_lit = true;
        continue;
      }
      const float receiver = z_biased + dz_du * (static_cast<float>(i) - s) + dz_dv * dv;
      const float stored =
          face.depth[static_cast<std::size_t>(j) * static_cast<std::size_t>(face.size) + static_cast<std::size_t>(i)];
      // A texel still at the clear depth 1 holds nothing (the far plane lies beyond the scene), so it
      // shadows nothing, even where the receiver's plane, extended past its horizon, lies beyond it.
      if (stored < 1.0f && stored < receiver) {
        shadowed += w;
        any_shadowed = true;
      } else {
        any_lit = true;
      }
    }
  }
  if (!any_shadowed) return 1.0f;  // exact 1 and 0, so that fully lit or dark points shade exactly so
  if (!any_lit) return 0.0f;
  return std::clamp(1.0f - shadowed / 9.0f, 0.0f, 1.0f);
}

float map_visibility(const LightShadowMap& map, Vec3 p, Vec3 n, NormalOffset offset) {
  switch (map.kind) {
    case ShadowMapKind::none: return 1.0f;
    case ShadowMapKind::single: return face_visibility(map.faces[0], p, n, offset);
    case ShadowMapKind::cube: {
      const Vec3 d = p - map.position;
      const Vec3 m = glm::abs(d);
      const std::size_t face = m.x >= m.y && m.x >= m.z ? (d.x >= 0.0f ? 0 : 1)
                               : m.y >= m.z           ? (d.y >= 0.0f ? 2 : 3)
                                                      : (d.z >= 0.0f ? 4 : 5);
      return face_visibility(map.faces[face], p, n, offset);
    }
  }
  return 1.0f;
}

bool light_visibility(const ShadingContext& context, const ShadowMaps& maps, Vec3 p, Vec3 ng, const Vec3* lit_normal,
                      std::span<float> out, const ShadowTriangle* smooth) {
  assert(out.size() <= maps.lights.size() && out.size() <= context.lights.size());
  // The side of the surface the viewer sees, as a shadow ray leaves it in the ray back end.
  const Vec3 to_viewer = context.orthographic ? context.infinite_view : context.eye - p;
  const Vec3 n = glm::dot(ng, to_viewer) >= 0.0f ? ng : -ng;
  // Where the test starts and the smooth normal there (shadow_terminator.hpp); a flat surface: p and n.
  Vec3 start = p, smooth_normal = unit_or_zero(n);
  bool curved = false;  // whether the vertex normals stand apart from the facet's: the normal offset's receivers
  if (smooth) {
    // b_k = ((p_k+1 − p) × (p_k+2 − p))·m / |m|², m = (p1 − p0) × (p2 − p0): p's barycentrics.
    const std::array<Vec3, 3>& corner = smooth->position;
    const Vec3 m = glm::cross(corner[1] - corner[0], corner[2] - corner[0]);
    const float area = glm::dot(m, m);
    Vec3 b(1.0f / 3.0f);
    if (area > 0.0f)
      for (int k = 0; k < 3; ++k)
        b[k] = glm::dot(glm::cross(corner[static_cast<std::size_t>((k + 1) % 3)] - p,
                                   corner[static_cast<std::size_t>((k + 2) % 3)] - p), m) / area;
    const Vec3 interpolated = b.x * smooth->normal[0] + b.y * smooth->normal[1] + b.z * smooth->normal[2];
    const float side = glm::dot(interpolated, n) >= 0.0f ? 1.0f : -1.0f;
    const std::array<Vec3, 3> normals{side * smooth->normal[0], side * smooth->normal[1], side * smooth->normal[2]};
    start = shadow_terminator_point(b, corner, normals);
    smooth_normal = unit_or_zero(side * interpolated);
    const Vec3 facet = unit_or_zero(n);
    for (const Vec3& vertex_normal : normals) curved = curved || glm::dot(vertex_normal, facet) < kFlatCosine;
  }
  bool any_shadowed = false;
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = 1.0f;
    if (maps.lights[i].kind == ShadowMapKind::none) continue;
    const LightIncidence in = light_incidence(context.lights[i], p);
    if (in.scale == 0.0f) continue;
    if (lit_normal && glm::dot(*lit_normal, in.to_light) <= 0.0f) continue;  // adds nothing either way
    // A light behind the surface is blocked by the surface itself (an opaque wall's far side).
    if (behind_surface(n, smooth_normal, in.to_light)) {
      out[i] = 0.0f;
    } else {
      // The receiver's plane: the smooth tangent plane where it faces the light, else the facet's.
      const float cos_smooth = glm::dot(smooth_normal, in.to_light);
      const Vec3 plane = cos_smooth > 0.0f ? smooth_normal : n;
      const NormalOffset offset{smooth_normal, curved ? std::sqrt(std::max(0.0f, 1.0f - cos_smooth * cos_smooth)) : 0.0f};
      out[i] = map_visibility(maps.lights[i], start, plane, offset);
    }
    any_shadowed = any_shadowed || out[i] < 1.0f;
  }
  return any_shadowed;
}

}  // namespace shadelab
