// shadelab/raster/probe.hpp — what the fragment stage saw at chosen pixels, captured through the pipeline.
//
// Owns: ProbeShader, a wrapper around any shader that runs it unchanged (vertex, batched vertex,
// per-primitive, fragment and batched fragment stages alike) and, at the probed pixels, writes down the
// fragment's inputs and the colour it returned; and describe(), which reads those inputs the way each
// built-in shader does (shaders.hpp, shadowed_shaders.hpp). So `shadelab explain` sees the numbers the
// render used, not those of a second rasterizer: the last fragment written at a pixel is the one whose
// colour the picture keeps (fragments are shaded only after passing the depth test, in submission order).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "shadelab/image/image.hpp"
#include "shadelab/raster/shader.hpp"
#include "shadelab/raster/shaders.hpp"
#include "shadelab/raster/shadowed_shaders.hpp"
#include "shadelab/raster/textured_shaders.hpp"
#include "shadelab/raster/tile.hpp"

namespace shadelab {

// Where a built-in shader lit the colour of a fragment.
enum class LitAt {
  pixel,            // Phong shading: at the pixel's interpolated point
  vertices,         // Gouraud: at the three vertices, colours interpolated
  centroid,         // flat (lambert, phong, blinn-phong): once, at the triangle's centroid with its face normal
  provoking_vertex  // flat with gl / none: at the provoking (last) vertex, with its normal
};

// One probed pixel's fragment.
struct FragmentRecord {
  bool covered = false;            // a fragment was written here (else: the background)
  std::uint32_t primitive_id = 0;  // the triangle's index over the whole draw list (DrawOptions::first_primitive_id + t)
  bool front_facing = true;
  Vec3 colour{0.0f};               // what the fragment stage returned, as written to the picture
  std::array<Vec4, 3> clip{};      // the (unclipped) triangle's clip-space vertices, in submission order
  std::array<float, 3> weights{};  // perspective-correct barycentrics of the pixel centre in that triangle
  bool batched = false;            // the shader shades in SIMD (a batched vertex or fragment stage: shade_batch)
  int varying_count = 0;
  std::array<float, kMaxVaryings> varyings{};  // as interpolated for the fragment

  // Read by describe() for the built-in untextured shaders; `described` false for any other shader.
  bool described = false;
  LitAt lit_at = LitAt::pixel;
  SurfacePoint point;                 // pixel: interpolated position, renormalised normal; centroid: the lit point
  Vec3 interpolated_normal{0.0f};     // pixel: the normal before renormalisation
  std::array<Vec3, 3> vertex_colour{};  // vertices / provoking vertex: as the vertex stage lit them (side by facing)
  Vec3 interpolated_colour{0.0f};     // vertices: the interpolated colour
  bool shadow_tested = false;         // the shader has shadow maps: `visibility` holds the pixel's per light
  bool relit = false;                 // a light is shadowed here: the shader lit again with `visibility` (Gouraud:
                                      // the vertices, interpolated with `weights` = the 3D barycentrics of `point`)
  std::vector<float> visibility;
  std::optional<TexturedSide> textured_side;  // textured Phong: the side's colours and normal after the maps
};

// Perspective-correct barycentrics of pixel (x, y)'s centre in a triangle of clip-space vertices `clip`
// (Olano & Greer 1997): e = A⁻¹·(X, Y, 1), A = the columns (x, y, w) of the three vertices, b = e / Σe.
std::array<float, 3> perspective_weights(const std::array<Vec4, 3>& clip, int x, int y, int width, int height);

// The pipeline's own interpolation of `values` (one per vertex, in submission order) over a triangle of
// clip-space vertices `clip`, at `pixel` of a width × height target: the triangle drawn alone with draw(),
// so through the same clipping, setup and perspective-correct plane evaluation as in the render (what a
// fragment of a Gouraud triangle got, to the last bit). Empty where the triangle does not cover the pixel.
std::optional<Vec3> pipeline_interpolation(const std::array<Vec4, 3>& clip, const std::array<Vec3, 3>& values,
                                           PixelCoord pixel, int width, int height);

// ---- describe(): how each built-in shader reads its inputs ---------------------------------------------

template <class S, class P, int N>
void describe(const S&, const Varyings<N>&, const FragmentContext&, const P&, const PrimitiveInput<N>&, FragmentRecord&) {}

void describe(const PhongShader& s, const Varyings<6>& in, const FragmentContext& ctx, const PrimitiveDataOf<PhongShader>::type&,
              const PrimitiveInput<6>& tri, FragmentRecord& r);
void describe(const GouraudShader& s, const Varyings<6>& in, const FragmentContext& ctx,
              const PrimitiveDataOf<GouraudShader>::type&, const PrimitiveInput<6>& tri, FragmentRecord& r);
void describe(const FlatShader& s, const Varyings<3>& in, const FragmentContext& ctx, const FlatShader::Colour&,
              const PrimitiveInput<3>& tri, FragmentRecord& r);
void describe(const GlFlatShader& s, const Varyings<6>& in, const FragmentContext& ctx,
              const PrimitiveDataOf<GlFlatShader>::type&, const PrimitiveInput<6>& tri, FragmentRecord& r);
void describe(const ShadowedPhongShader& s, const Varyings<6>& in, const FragmentContext& ctx,
              const ShadowedPhongShader::Face& face, const PrimitiveInput<6>& tri, FragmentRecord& r);
void describe(const ShadowedGouraudShader& s, const Varyings<12>& in, const FragmentContext& ctx,
              const ShadowedGouraudShader::Triangle& t, const PrimitiveInput<12>& tri, FragmentRecord& r);
void describe(const ShadowedFlatShader& s, const Varyings<3>& in, const FragmentContext& ctx,
              const ShadowedFlatShader::Triangle& t, const PrimitiveInput<3>& tri, FragmentRecord& r);
void describe(const TexturedPhongShader& s, const Varyings<15>& in, const FragmentContext& ctx,
              const TexturedPhongShader::Face& face, const PrimitiveInput<15>& tri, FragmentRecord& r);
void describe(const ShadowedGlFlatShader& s, const Varyings<12>& in, const FragmentContext& ctx,
              const ShadowedGlFlatShader::Triangle& t, const PrimitiveInput<12>& tri, FragmentRecord& r);

// The pixels to probe in a target of `width` × `height`, with one record each.
struct ProbeTargets {
  int width = 0;
  int height = 0;
  std::vector<std::int32_t> slot;      // per pixel: its record's index, or −1
  std::vector<FragmentRecord> records;  // one per probed pixel, in the order asked
  std::vector<std::size_t> same_as;     // a pixel asked for twice is recorded once: the index of its record

  ProbeTargets(int w, int h, std::span<const PixelCoord> pixels);
  // After the draw: every repeated pixel's record copied from its first.
  void finish() {
    for (std::size_t i = 0; i < records.size(); ++i)
      if (same_as[i] != i) records[i] = records[same_as[i]];
  }
  FragmentRecord* at(int x, int y) {
    const std::int32_t i = slot[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
    return i < 0 ? nullptr : &records[static_cast<std::size_t>(i)];
  }
};

// Any shader S, run unchanged, with its fragments at the probed pixels written down. Each record is written
// only by the thread that owns its pixel's tile (tile.hpp), so no record needs a lock.
template <RasterShader S>
struct ProbeShader {
  static constexpr int varying_count = S::varying_count;
  static constexpr int flat_varying_count = ShaderTraits<S>::flat;
  using Inner = typename ShaderTraits<S>::PrimitiveData;
  struct Primitive {
    Inner inner;
    PrimitiveInput<varying_count> input;
  };

  const S* shader = nullptr;
  ProbeTargets* targets = nullptr;

  Vec4 vertex(const VertexInput& in, Varyings<varying_count>& out) const { return shader->vertex(in, out); }
  void vertex_batch(std::span<const VertexInput> in, std::span<Varyings<varying_count>> out, std::span<Vec4> clip) const
    requires HasVertexBatch<S>
  {
    shader->vertex_batch(in, out, clip);
  }
  Primitive primitive(const PrimitiveInput<varying_count>& tri) const {
    Primitive p{};
    if constexpr (ShaderTraits<S>::has_primitive_stage) p.inner = shader->primitive(tri);
    p.input = tri;
    return p;
  }
  Vec3 fragment(const Varyings<varying_count>& in, const FragmentContext& ctx, const Primitive& p) const {
    Vec3 colour;
    if constexpr (ShaderTraits<S>::has_primitive_stage) colour = shader->fragment(in, ctx, p.inner);
    else colour = shader->fragment(in, ctx);
    if (FragmentRecord* r = targets->at(ctx.x, ctx.y)) record(in, ctx, p, colour, *r);
    return colour;
  }
  void fragment_batch(FragmentBatch<varying_count>& batch, bool front_facing, const Primitive& p) const
    requires BatchFragmentShader<S>
  {
    // The inputs first: a batched shader may rewrite its varyings in place (PhongShader orients normals).
    thread_local std::vector<std::pair<std::size_t, Varyings<varying_count>>> probed;
    probed.clear();
    const std::size_t width = static_cast<std::size_t>(targets->width);
    for (std::size_t k = 0; k < batch.count; ++k) {
      const int x = static_cast<int>(batch.pixel[k] % width), y = static_cast<int>(batch.pixel[k] / width);
      if (!targets->at(x, y)) continue;
      Varyings<varying_count> in;
      for (int i = 0; i < varying_count; ++i) in[i] = batch.varying[static_cast<std::size_t>(i)][k];
      probed.emplace_back(k, in);
    }
    if constexpr (ShaderTraits<S>::has_primitive_stage) shader->fragment_batch(batch, front_facing, p.inner);
    else shader->fragment_batch(batch, front_facing);
    for (const auto& [k, in] : probed) {
      const int x = static_cast<int>(batch.pixel[k] % width), y = static_cast<int>(batch.pixel[k] / width);
      const FragmentContext ctx{front_facing, x, y, p.input.primitive_id};
      record(in, ctx, p, Vec3(batch.r[k], batch.g[k], batch.b[k]), *targets->at(x, y));
    }
  }

 private:
  void record(const Varyings<varying_count>& in, const FragmentContext& ctx, const Primitive& p, Vec3 colour,
              FragmentRecord& r) const {
    r = FragmentRecord{};
    r.covered = true;
    r.primitive_id = ctx.primitive_id;
    r.front_facing = ctx.front_facing;
    r.colour = colour;
    r.clip = p.input.clip_positions;
    r.weights = perspective_weights(r.clip, ctx.x, ctx.y, targets->width, targets->height);
    r.batched = HasVertexBatch<S> || BatchFragmentShader<S>;
    r.varying_count = varying_count;
    for (int i = 0; i < varying_count; ++i) r.varyings[static_cast<std::size_t>(i)] = in[i];
    describe(*shader, in, ctx, p.inner, p.input, r);
  }
};

}  // namespace shadelab
