// shadelab/raster/shadowed_shaders.hpp — the built-in shaders with shadow maps (settings.shadows).
//
// Owns: where the shadow test happens in flat, Gouraud and Phong shading. The unshadowed shaders
// (shaders.hpp) stay as they are; each shader here draws the same picture as its unshadowed twin where
// every light reaches a point, and otherwise re-shades with the lights' visibilities (shadow_map.hpp).
//
// Like the ray back end, the shadow test is made per PIXEL, at the point the pixel sees, in every mode:
//   Phong    shade() at the pixel with the pixel's visibilities;
//   Gouraud  the three vertex colours lit again with the pixel's visibilities, interpolated with the
//            pixel's barycentrics (per-vertex shadows would be blocky on coarse meshes and would leak
//            light into shadows smaller than a triangle);
//   flat     the triangle's colour (centroid, face normal; gl: provoking vertex) lit again likewise.
// So lighting stays where each model puts it and only the shadow edge is per pixel, and the two back ends
// agree: a hard-shadowed pixel gets the colour the ray back end's shadow ray gives it — bit for bit under
// Gouraud and flat shading, within float rounding (~1e-6, the SIMD batch's) under Phong.
// Where vertex normals light the pixel (Phong, Gouraud, gl flat), the test starts on their smooth
// surface (a ShadowTriangle, shadow_map.hpp), as the ray back end's shadow rays do.
#pragma once

#include "shadelab/raster/shaders.hpp"
#include "shadelab/raster/shadow_map.hpp"

namespace shadelab {

// The unnormalised geometric normal (p1 − p0) × (p2 − p0) of a primitive whose world position is varying 0.
template <int N>
Vec3 geometric_normal(const PrimitiveInput<N>& tri) {
  const Vec3 p0 = tri.vertices[0].vec3(0), p1 = tri.vertices[1].vec3(0), p2 = tri.vertices[2].vec3(0);
  return glm::cross(p1 - p0, p2 - p0);
}

// The world corners (varying `position_at`) and vertex normals (varying `normal_at`) of a primitive.
template <int N>
ShadowTriangle shadow_triangle(const PrimitiveInput<N>& tri, int position_at, int normal_at) {
  ShadowTriangle t;
  for (std::size_t k = 0; k < 3; ++k) {
    t.position[k] = tri.vertices[k].vec3(position_at);
    t.normal[k] = safe_normalize(tri.vertices[k].vec3(normal_at));
  }
  return t;
}

// Phong shading with shadows: the visibilities at the pixel, then shade() there.
struct ShadowedPhongShader {
  static constexpr int varying_count = 6;  // world position, world normal
  PhongShader phong;
  const ShadowMaps* maps = nullptr;

  struct Face {
    Vec3 geometric_normal;
    ShadowTriangle smooth;
  };

  Vec4 vertex(const VertexInput& in, Varyings<6>& out) const { return phong.vertex(in, out); }
  Face primitive(const PrimitiveInput<6>& tri) const { return Face{geometric_normal(tri), shadow_triangle(tri, 0, 3)}; }
  Vec3 fragment(const Varyings<6>& in, const FragmentContext& ctx, const Face& face) const {
    const ShadingContext& context = *phong.u.context;
    const SurfacePoint point{in.vec3(0), safe_normalize(in.vec3(3)), ctx.front_facing};
    const Vec3 lit_normal = !point.front_facing && context.two_sided ? -point.normal : point.normal;
    LightVisibility visibility;
    if (!visibility.compute(context, *maps, point.position, face.geometric_normal, &lit_normal, &face.smooth))
      return shade(context, point, *phong.u.material);
    return shade(context, point, *phong.u.material, visibility.visible());
  }
  // The same for the visible fragments of one triangle in one tile at once: each pixel's visibilities as
  // fragment() computes them, then shade_batch() (SIMD) with them; fragment()'s colours within float
  // rounding (about 1e-6 relative).
  void fragment_batch(FragmentBatch<6>& batch, bool front_facing, const Face& face) const;
};

// Gouraud shading with shadows. Varyings: front colour, back colour, world position (smooth), and the
// world normal (flat: only the per-primitive stage reads it, from each vertex).
struct ShadowedGouraudShader {
  static constexpr int varying_count = 12;
  static constexpr int flat_varying_count = 3;
  GouraudShader gouraud;
  const ShadowMaps* maps = nullptr;

  struct Triangle {
    std::array<Vec3, 3> position;
    std::array<Vec3, 3> normal;
    Vec3 geometric_normal;
    ShadowTriangle smooth() const { return ShadowTriangle{position, normal}; }
  };

  Vec4 vertex(const VertexInput& in, Varyings<12>& out) const {
    Varyings<6> colours;
    const Vec4 clip = gouraud.vertex(in, colours);
    for (int i = 0; i < 6; ++i) out[i] = colours[i];
    out.set(6, Vec3(gouraud.u.model * Vec4(in.position, 1.0f)));
    out.set(9, safe_normalize(gouraud.u.normal_matrix * in.normal));
    return clip;
  }
  Triangle primitive(const PrimitiveInput<12>& tri) const {
    Triangle t;
    for (std::size_t k = 0; k < 3; ++k) {
      t.position[k] = tri.vertices[k].vec3(6);
      t.normal[k] = tri.vertices[k].vec3(9);
    }
    t.geometric_normal = glm::cross(t.position[1] - t.position[0], t.position[2] - t.position[0]);
    return t;
  }
  Vec3 fragment(const Varyings<12>& in, const FragmentContext& ctx, const Triangle& t) const {
    const ShadingContext& context = *gouraud.u.context;
    const Vec3 p = in.vec3(6);
    LightVisibility visibility;
    const ShadowTriangle smooth = t.smooth();
    if (!visibility.compute(context, *maps, p, t.geometric_normal, nullptr, &smooth))
      return ctx.front_facing ? in.vec3(0) : in.vec3(3);
    const std::array<float, 3> weight = barycentrics(t, p);
    const bool back = !ctx.front_facing && context.two_sided;
    const Material& m = *gouraud.u.material;
    Vec3 colour(0.0f);
    for (std::size_t k = 0; k < 3; ++k) {
      const Vec3 vertex_colour = back ? shade_side(context, t.position[k], -t.normal[k], m.back, visibility.visible())
                                      : shade_side(context, t.position[k], t.normal[k], m.front, visibility.visible());
      colour += weight[k] * vertex_colour;
    }
    return colour;
  }
  // b_k = ((p_k+1 − p) × (p_k+2 − p))·n / |n|², n = (p1 − p0) × (p2 − p0): p's barycentrics in the triangle.
  static std::array<float, 3> barycentrics(const Triangle& t, Vec3 p) {
    const float area = glm::dot(t.geometric_normal, t.geometric_normal);
    std::array<float, 3> b;
    for (std::size_t k = 0; k < 3; ++k) {
      const Vec3 e0 = t.position[(k + 1) % 3] - p, e1 = t.position[(k + 2) % 3] - p;
      b[k] = area > 0.0f ? glm::dot(glm::cross(e0, e1), t.geometric_normal) / area : 1.0f / 3.0f;
    }
    return b;
  }
};

// Flat shading with shadows (lambert, phong, blinn-phong): the world position is smooth here, for the
// pixel's shadow test; the triangle's colour is lit at its centroid as in FlatShader.
struct ShadowedFlatShader {
  static constexpr int varying_count = 3;  // world position
  FlatShader flat;
  const ShadowMaps* maps = nullptr;

  struct Triangle {
    Vec3 colour;
    Vec3 centroid;
    Vec3 normal;  // unit face normal, as FlatShader lights with it
    bool front_facing;
  };

  Vec4 vertex(const VertexInput& in, Varyings<3>& out) const { return flat.vertex(in, out); }
  Triangle primitive(const PrimitiveInput<3>& tri) const {
    const Vec3 p0 = tri.vertices[0].vec3(0), p1 = tri.vertices[1].vec3(0), p2 = tri.vertices[2].vec3(0);
    return Triangle{flat.primitive(tri).value, (p0 + p1 + p2) / 3.0f,
                    safe_normalize(flat.u.handedness * glm::cross(p1 - p0, p2 - p0)), tri.front_facing};
  }
  Vec3 fragment(const Varyings<3>& in, const FragmentContext&, const Triangle& t) const {
    const ShadingContext& context = *flat.u.context;
    LightVisibility visibility;
    if (!visibility.compute(context, *maps, in.vec3(0), t.normal, nullptr)) return t.colour;
    return shade(context, SurfacePoint{t.centroid, t.normal, t.front_facing}, *flat.u.material, visibility.visible());
  }
};

// Flat shading with the gl model and shadows: the provoking vertex's colours and normal are flat
// varyings, the world position smooth; a shadowed pixel re-lights the provoking vertex.
struct ShadowedGlFlatShader {
  static constexpr int varying_count = 12;  // world position | front colour, back colour, normal
  static constexpr int flat_varying_count = 9;
  GouraudShader per_vertex;
  const ShadowMaps* maps = nullptr;

  struct Triangle {
    Vec3 provoking_position;
    Vec3 geometric_normal;
    ShadowTriangle smooth;
  };

  Vec4 vertex(const VertexInput& in, Varyings<12>& out) const {
    Varyings<6> colours;
    const Vec4 clip = per_vertex.vertex(in, colours);
    out.set(0, Vec3(per_vertex.u.model * Vec4(in.position, 1.0f)));
    for (int i = 0; i < 6; ++i) out[3 + i] = colours[i];
    out.set(9, safe_normalize(per_vertex.u.normal_matrix * in.normal));
    return clip;
  }
  Triangle primitive(const PrimitiveInput<12>& tri) const {
    return Triangle{tri.vertices[2].vec3(0), geometric_normal(tri), shadow_triangle(tri, 0, 9)};
  }
  Vec3 fragment(const Varyings<12>& in, const FragmentContext& ctx, const Triangle& t) const {
    const ShadingContext& context = *per_vertex.u.context;
    LightVisibility visibility;
    if (!visibility.compute(context, *maps, in.vec3(0), t.geometric_normal, nullptr, &t.smooth))
      return ctx.front_facing ? in.vec3(3) : in.vec3(6);
    const Material& m = *per_vertex.u.material;
    const Vec3 n = in.vec3(9);
    if (!ctx.front_facing && context.two_sided)
      return shade_side(context, t.provoking_position, -n, m.back, visibility.visible());
    return shade_side(context, t.provoking_position, n, m.front, visibility.visible());
  }
};

static_assert(RasterShader<ShadowedPhongShader> && RasterShader<ShadowedGouraudShader> &&
              RasterShader<ShadowedFlatShader> && RasterShader<ShadowedGlFlatShader>);

}  // namespace shadelab
