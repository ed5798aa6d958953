// shadelab/raster/shaders.hpp — the built-in shaders: flat, Gouraud and Phong shading.
//
// Owns: the three shading models, written with the same public shader interface (shader.hpp) a user
// gets. They differ only in *where* shading's one function shade() is called — per triangle, per vertex,
// per pixel; no lighting is computed here.
//
// Every vertex stage: clip = P·V·M·p, world position = M·p, world normal = normalize(N·n) with the normal
// matrix N = (M₃ₓ₃⁻¹)ᵀ.
#pragma once

#include <span>

#include "shadelab/core/transform.hpp"
#include "shadelab/raster/shader.hpp"
#include "shadelab/scene/material.hpp"
#include "shadelab/shading/lighting.hpp"

namespace shadelab {

// What every built-in shader needs for one object.
struct ObjectUniforms {
  Mat4 model_view_projection{1.0f};  // P·V·M
  Mat4 model{1.0f};                  // M: model -> world
  Mat3 normal_matrix{1.0f};          // (M₃ₓ₃⁻¹)ᵀ
  float handedness = 1.0f;           // sign of det M: a mirroring model matrix turns cross products around
  const ShadingContext* context = nullptr;
  const Material* material = nullptr;
};

// view_projection = P·V; the model-view-projection is (P·V)·M.
ObjectUniforms make_object_uniforms(const Mat4& view_projection, const Mat4& model, const ShadingContext& context,
                                    const Material& material);

// v / |v|, or 0 for a zero vector (a degenerate normal shades as unlit rather than as NaN).
inline Vec3 safe_normalize(Vec3 v) {
  const float len = glm::length(v);
  return len > 0.0f ? v / len : Vec3(0.0f);
}

// Phong shading: position and normal interpolated, the normal renormalised, shade() per pixel.
struct PhongShader {
  static constexpr int varying_count = 6;  // world position, world normal
  ObjectUniforms u;

  Vec4 vertex(const VertexInput& in, Varyings<6>& out) const {
    out.set(0, Vec3(u.model * Vec4(in.position, 1.0f)));
    out.set(3, safe_normalize(u.normal_matrix * in.normal));
    return u.model_view_projection * Vec4(in.position, 1.0f);
  }
  // The point a fragment lights: the interpolated position, the interpolated normal renormalised.
  static SurfacePoint surface_point(const Varyings<6>& in, const FragmentContext& ctx) {
    return SurfacePoint{in.vec3(0), safe_normalize(in.vec3(3)), ctx.front_facing};
  }
  Vec3 fragment(const Varyings<6>& in, const FragmentContext& ctx) const {
    return shade(*u.context, surface_point(in, ctx), *u.material);
  }
  // The same for the visible fragments of one triangle in one tile at once: shade_batch() (SIMD), the
  // colours of fragment() within float rounding (about 1e-6 relative).
  void fragment_batch(FragmentBatch<6>& batch, bool front_facing) const;
};

// Gouraud shading: lit at the vertices, colours interpolated (perspective-correct). As OpenGL, each vertex
// gets a front colour and, with two-sided lighting, a back colour; the fragment picks one by facing.
struct GouraudShader {
  static constexpr int varying_count = 6;  // front colour, back colour
  ObjectUniforms u;

  Vec4 vertex(const VertexInput& in, Varyings<6>& out) const {
    const Vec3 world = Vec3(u.model * Vec4(in.position, 1.0f));
    const Vec3 normal = safe_normalize(u.normal_matrix * in.normal);
    const Vec3 front = shade(*u.context, SurfacePoint{world, normal, true}, *u.material);
    // Without two-sided lighting a back face is lit exactly like a front face.
    const Vec3 back = u.context->two_sided ? shade(*u.context, SurfacePoint{world, normal, false}, *u.material) : front;
    out.set(0, front);
    out.set(3, back);
    return u.model_view_projection * Vec4(in.position, 1.0f);
  }
  Vec3 fragment(const Varyings<6>& in, const FragmentContext& ctx) const {
    return ctx.front_facing ? in.vec3(0) : in.vec3(3);
  }
  // vertex() for many vertices at once: both colours through shade_batch() (SIMD), vertex()'s within float
  // rounding (about 1e-6 relative).
  void vertex_batch(std::span<const VertexInput> in, std::span<Varyings<6>> out, std::span<Vec4> clip) const;
};

// Flat shading (lambert, phong, blinn-phong): lit once per triangle, at its centroid, with its geometric
// normal n = normalize((p1 − p0) × (p2 − p0)) in world space. The world positions are flat varyings: the
// per-primitive stage reads all three, and no pixel interpolates them.
struct FlatShader {
  static constexpr int varying_count = 3;  // world position
  static constexpr int flat_varying_count = 3;
  ObjectUniforms u;

  struct Colour { Vec3 value; };

  Vec4 vertex(const VertexInput& in, Varyings<3>& out) const {
    out.set(0, Vec3(u.model * Vec4(in.position, 1.0f)));
    return u.model_view_projection * Vec4(in.position, 1.0f);
  }
  // The point a triangle is lit at: its centroid, with its unit face normal.
  SurfacePoint lit_point(const PrimitiveInput<3>& tri) const {
    const Vec3 p0 = tri.vertices[0].vec3(0), p1 = tri.vertices[1].vec3(0), p2 = tri.vertices[2].vec3(0);
    const Vec3 centroid = (p0 + p1 + p2) / 3.0f;
    const Vec3 normal = safe_normalize(u.handedness * glm::cross(p1 - p0, p2 - p0));
    return SurfacePoint{centroid, normal, tri.front_facing};
  }
  Colour primitive(const PrimitiveInput<3>& tri) const { return Colour{shade(*u.context, lit_point(tri), *u.material)}; }
  Vec3 fragment(const Varyings<3>&, const FragmentContext&, const Colour& colour) const { return colour.value; }
};

// Flat shading with the gl model, as OpenGL: the triangle takes the colour lit at its provoking (last)
// vertex with that vertex's normal — the back colour of that vertex on a back face. Both colours are flat
// varyings, so the pipeline takes them from the provoking vertex.
struct GlFlatShader {
  static constexpr int varying_count = 6;  // front colour, back colour
  static constexpr int flat_varying_count = 6;
  GouraudShader per_vertex;  // the same vertex lighting as Gouraud

  Vec4 vertex(const VertexInput& in, Varyings<6>& out) const { return per_vertex.vertex(in, out); }
  void vertex_batch(std::span<const VertexInput> in, std::span<Varyings<6>> out, std::span<Vec4> clip) const {
    per_vertex.vertex_batch(in, out, clip);
  }
  Vec3 fragment(const Varyings<6>& in, const FragmentContext& ctx) const { return per_vertex.fragment(in, ctx); }
};

static_assert(RasterShader<PhongShader> && RasterShader<GouraudShader> && RasterShader<FlatShader> &&
              RasterShader<GlFlatShader>);
static_assert(HasVertexBatch<GouraudShader> && HasVertexBatch<GlFlatShader>);
static_assert(ShaderTraits<FlatShader>::has_primitive_stage && !ShaderTraits<PhongShader>::has_primitive_stage);

}  // namespace shadelab
