// shadelab/raster/shader.hpp — the programmable stages of the raster pipeline, as a C++ user writes them.
//
// Owns: the shader interface (the RasterShader concept), what a shader reads and writes (VertexInput,
// Varyings, PrimitiveInput, FragmentContext) and the traits the pipeline reads off a shader type.
// It must not know any lighting model: the built-in shaders (shaders.hpp) use this interface exactly as
// a user does.
//
// A shader is a plain struct, a template parameter of draw() (no virtual call per vertex or pixel):
//
//   struct Unlit {
//     static constexpr int varying_count = 3;        // floats passed from vertex to fragment
//     static constexpr int flat_varying_count = 0;   // optional: the LAST k varyings are flat (taken from
//                                                    // the provoking, i.e. last, vertex; not interpolated)
//     Mat4 mvp;
//     Vec4 vertex(const VertexInput& in, Varyings<3>& out) const {   // returns the clip-space position
//       out.set(0, in.normal * 0.5f + 0.5f);
//       return mvp * Vec4(in.position, 1.0f);
//     }
//     Vec3 fragment(const Varyings<3>& in, const FragmentContext& ctx) const { return in.vec3(0); }
//   };
//
// Depth only: a shader that declares `static constexpr bool writes_colour = false;` never has its fragment
// called; draw() only runs the depth test and writes depth (a shadow map pass), and the target may be a
// RenderTarget::depth_only one, without a colour image.
//
// Optional batched vertex stage: a shader that defines
// `void vertex_batch(std::span<const VertexInput> in, std::span<Varyings<N>> out, std::span<Vec4> clip) const`
// gets the mesh's vertices a chunk at a time instead of one vertex() call each; it must write what vertex()
// would write for each (out[k], clip[k] for in[k]), so that a shader can light many vertices in SIMD.
//
// Optional per-primitive stage: a shader that defines `P primitive(const PrimitiveInput<N>&) const` gets
// it called once per triangle (with its three vertices' varyings, as the vertex stage wrote them, and its
// facing), and its fragment takes the result as a third argument: `fragment(in, ctx, const P&)`.
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "shadelab/core/math.hpp"

namespace shadelab {

// The most floats a shader may pass from vertex to fragment (a TriangleSetup holds a plane for each).
inline constexpr int kMaxVaryings = 32;

// What the vertex stage reads for one vertex of the mesh (zero where the mesh has no such attribute).
struct VertexInput {
  Vec3 position{0.0f};
  Vec3 normal{0.0f};
  Vec2 uv{0.0f};
  std::uint32_t index = 0;  // the vertex's index in the mesh
  Vec3 colour{1.0f};        // the vertex colour, white where the mesh has none
  Vec4 tangent{0.0f};       // xyz tangent along +u, w handedness (zero where the mesh has none)
};

// N floats passed from the vertex to the fragment stage, with helpers to store vectors in them.
template <int N>
struct Varyings {
  std::array<float, N> value{};

  float& operator[](int i) { return value[static_cast<std::size_t>(i)]; }
  float operator[](int i) const { return value[static_cast<std::size_t>(i)]; }
  void set(int at, float v) { (*this)[at] = v; }
  void set(int at, Vec2 v) { (*this)[at] = v.x; (*this)[at + 1] = v.y; }
  void set(int at, Vec3 v) { (*this)[at] = v.x; (*this)[at + 1] = v.y; (*this)[at + 2] = v.z; }
  Vec2 vec2(int at) const { return Vec2((*this)[at], (*this)[at + 1]); }
  Vec3 vec3(int at) const { return Vec3((*this)[at], (*this)[at + 1], (*this)[at + 2]); }
};

// The fragments of one triangle inside one tile that passed the depth test, for a shader that shades
// them together (a `fragment_batch(FragmentBatch<N>&, bool front_facing)` member): varying i of fragment k
// is varying[i][k], as fragment() would get it; the shader writes fragment k's colour to r/g/b[k].
template <int N>
struct FragmentBatch {
  std::array<std::vector<float>, static_cast<std::size_t>(N)> varying;
  std::vector<float> r, g, b;
  std::vector<std::size_t> pixel;  // index into the render target
  std::size_t count = 0;

  void reserve(std::size_t n) {
    if (pixel.size() >= n) return;
    for (auto& v : varying) v.resize(n);
    r.resize(n), g.resize(n), b.resize(n), pixel.resize(n);
  }
};

// What the per-primitive stage sees: one triangle before clipping, vertices in submission order.
template <int N>
struct PrimitiveInput {
  std::array<Varyings<N>, 3> vertices;  // vertices[2] is the provoking vertex
  std::array<Vec4, 3> clip_positions;
  bool front_facing = true;
  std::uint32_t primitive_id = 0;
};

// The small context a fragment gets beside its interpolated varyings.
struct FragmentContext {
  bool front_facing = true;  // counter-clockwise on screen (in NDC, y up)
  int x = 0;                 // the pixel, row 0 at the top
  int y = 0;
  std::uint32_t primitive_id = 0;  // the triangle's index in the draw (plus DrawOptions::first_primitive_id)
};

// ---- what the pipeline reads off a shader type ------------------------------------------------------

namespace detail {
template <class S>
constexpr int flat_varying_count_of() {
  if constexpr (requires { S::flat_varying_count; }) return S::flat_varying_count;
  else return 0;
}
template <class S>
constexpr bool writes_colour_of() {
  if constexpr (requires { S::writes_colour; }) return S::writes_colour;
  else return true;
}
}  // namespace detail

template <class S>
concept HasPrimitiveStage = requires(const S& s, const PrimitiveInput<S::varying_count>& p) { s.primitive(p); };

template <class S>
concept HasVertexBatch = requires(const S& s, std::span<const VertexInput> in, std::span<Varyings<S::varying_count>> out,
                                  std::span<Vec4> clip) { s.vertex_batch(in, out, clip); };

template <class S>
struct PrimitiveDataOf { struct None {}; using type = None; };
template <HasPrimitiveStage S>
struct PrimitiveDataOf<S> {
  using type = std::remove_cvref_t<decltype(std::declval<const S&>().primitive(
      std::declval<const PrimitiveInput<S::varying_count>&>()))>;
};

template <class S>
concept RasterShader =
    requires { { S::varying_count } -> std::convertible_to<int>; } &&
    (S::varying_count >= 0 && S::varying_count <= kMaxVaryings) &&
    (detail::flat_varying_count_of<S>() >= 0 && detail::flat_varying_count_of<S>() <= S::varying_count) &&
    requires(const S& s, const VertexInput& in, Varyings<S::varying_count>& out) {
      { s.vertex(in, out) } -> std::convertible_to<Vec4>;
    } &&
    ((HasPrimitiveStage<S> &&
      requires(const S& s, const Varyings<S::varying_count>& in, const FragmentContext& c,
               const typename PrimitiveDataOf<S>::type& p) { { s.fragment(in, c, p) } -> std::convertible_to<Vec3>; }) ||
     (!HasPrimitiveStage<S> &&
      requires(const S& s, const Varyings<S::varying_count>& in, const FragmentContext& c) {
        { s.fragment(in, c) } -> std::convertible_to<Vec3>;
      })) &&
    std::is_trivially_copyable_v<typename PrimitiveDataOf<S>::type>;

template <RasterShader S>
struct ShaderTraits {
  static constexpr int varyings = S::varying_count;
  static constexpr int flat = detail::flat_varying_count_of<S>();
  static constexpr int smooth = varyings - flat;  // the first `smooth` varyings are interpolated
  static constexpr bool has_primitive_stage = HasPrimitiveStage<S>;
  static constexpr bool writes_colour = detail::writes_colour_of<S>();
  using PrimitiveData = typename PrimitiveDataOf<S>::type;
};

}  // namespace shadelab
