// shadelab/raster/vertex.hpp — the vertex stage and primitive assembly.
//
// Owns: running a shader's vertex() once per mesh vertex (in parallel chunks, into structure-of-arrays
// output: clip positions apart from varyings), gathering a triangle's three shaded vertices, its facing
// (from clip space, so it is right even for vertices behind the eye), and the per-primitive stage.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "shadelab/core/parallel.hpp"
#include "shadelab/raster/clip.hpp"
#include "shadelab/raster/setup.hpp"
#include "shadelab/raster/shader.hpp"
#include "shadelab/raster/target.hpp"

namespace shadelab {

inline constexpr std::size_t kVertexChunk = 4096;
inline constexpr std::size_t kTriangleChunk = 4096;

inline std::size_t chunk_count(std::size_t items, std::size_t chunk) { return (items + chunk - 1) / chunk; }

// The vertex stage's output, one entry per mesh vertex.
template <RasterShader S>
struct ShadedVertices {
  std::vector<Vec4> clip_positions;
  std::vector<Varyings<S::varying_count>> varyings;
  std::vector<std::uint32_t> outcodes;  // per vertex, so each triangle only combines three (clip.hpp)
};

template <RasterShader S>
ShadedVertices<S> vertex_stage(const S& shader, const MeshView& mesh, int threads) {
  ShadedVertices<S> out;
  const std::size_t n = mesh.vertex_count();
  reserve_large(out.clip_positions, n);
  reserve_large(out.varyings, n);
  reserve_large(out.outcodes, n);
  out.clip_positions.resize(n);
  out.varyings.resize(n);
  out.outcodes.resize(n);
  const auto input = [&mesh](std::size_t v) {
    VertexInput in;
    in.position = mesh.positions[v];
    if (!mesh.normals.empty()) in.normal = mesh.normals[v];
    if (!mesh.uvs.empty()) in.uv = mesh.uvs[v];
    if (!mesh.colors.empty()) in.colour = mesh.colors[v];
    if (!mesh.tangents.empty()) in.tangent = mesh.tangents[v];
    in.index = static_cast<std::uint32_t>(v);
    return in;
  };
  parallel_for(chunk_count(n, kVertexChunk), threads, [&](std::size_t c) {
    const std::size_t begin = c * kVertexChunk, end = std::min(n, (c + 1) * kVertexChunk);
    if constexpr (HasVertexBatch<S>) {  // the whole chunk in one call (shader.hpp)
      thread_local std::vector<VertexInput> inputs;  // reused: no allocation per chunk
      inputs.resize(end - begin);
      for (std::size_t v = begin; v < end; ++v) inputs[v - begin] = input(v);
      shader.vertex_batch(std::span<const VertexInput>(inputs),
                          std::span<Varyings<S::varying_count>>(out.varyings.data() + begin, end - begin),
                          std::span<Vec4>(out.clip_positions.data() + begin, end - begin));
    } else {
      for (std::size_t v = begin; v < end; ++v) out.clip_positions[v] = shader.vertex(input(v), out.varyings[v]);
    }
    for (std::size_t v = begin; v < end; ++v) out.outcodes[v] = outcode(out.clip_positions[v]);
  });
  return out;
}

// One triangle of shaded vertices, in submission order (vertex 2 provokes).
template <RasterShader S>
struct AssembledTriangle {
  std::array<ClipVertex<S::varying_count>, 3> vertices;
  std::array<Vec4, 3> clip_positions;
  TriangleOutcodes outcodes;
  double orientation = 0.0;  // > 0 front (counter-clockwise on screen), < 0 back, 0 edge-on or degenerate
  std::uint32_t primitive_id = 0;

  bool front_facing() const { return orientation > 0.0; }
  bool degenerate() const { return !(orientation != 0.0); }  // also NaN
};

// det[x y w] of the three clip-space vertices: the signed area of the projected triangle times
// w0·w1·w2, whose sign — unlike the projected area's — stays right when some w < 0 (Olano & Greer 1997).
inline double clip_space_orientation(const std::array<Vec4, 3>& p) {
  const auto d = [](float v) { return static_cast<double>(v); };
  return d(p[0].x) * (d(p[1].y) * d(p[2].w) - d(p[2].y) * d(p[1].w)) -
         d(p[0].y) * (d(p[1].x) * d(p[2].w) - d(p[2].x) * d(p[1].w)) +
         d(p[0].w) * (d(p[1].x) * d(p[2].y) - d(p[2].x) * d(p[1].y));
}

template <RasterShader S>
AssembledTriangle<S> assemble_triangle(const ShadedVertices<S>& shaded, const MeshView& mesh, std::size_t t,
                                       std::uint32_t first_primitive_id) {
  AssembledTriangle<S> tri;
  for (std::size_t k = 0; k < 3; ++k) {
    const std::uint32_t v = mesh.indices[3 * t + k];
    tri.vertices[k] = ClipVertex<S::varying_count>{shaded.clip_positions[v], shaded.varyings[v]};
    tri.clip_positions[k] = shaded.clip_positions[v];
  }
  tri.outcodes = combine_outcodes(shaded.outcodes[mesh.indices[3 * t]], shaded.outcodes[mesh.indices[3 * t + 1]],
                                  shaded.outcodes[mesh.indices[3 * t + 2]]);
  tri.orientation = clip_space_orientation(tri.clip_positions);
  tri.primitive_id = first_primitive_id + static_cast<std::uint32_t>(t);
  return tri;
}

inline bool culled(bool front_facing, CullMode cull) { return cull == CullMode::back && !front_facing; }

// The per-primitive stage (where the shader has one) and the provoking vertex's flat varyings: the
// constants every clipped piece of the triangle shares.
template <RasterShader S>
TriangleConstants<S> primitive_stage(const S& shader, const AssembledTriangle<S>& tri) {
  using Traits = ShaderTraits<S>;
  TriangleConstants<S> constants;
  constants.front_facing = tri.front_facing();
  constants.primitive_id = tri.primitive_id;
  for (int i = 0; i < Traits::flat; ++i)
    constants.flat_varyings[static_cast<std::size_t>(i)] = tri.vertices[2].varyings[Traits::smooth + i];
  if constexpr (Traits::has_primitive_stage) {
    PrimitiveInput<S::varying_count> in;
    for (std::size_t k = 0; k < 3; ++k) in.vertices[k] = tri.vertices[k].varyings;
    in.clip_positions = tri.clip_positions;
    in.front_facing = constants.front_facing;
    in.primitive_id = tri.primitive_id;
    constants.primitive = shader.primitive(in);
  }
  return constants;
}

}  // namespace shadelab
