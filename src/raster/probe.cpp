// src/raster/probe.cpp — how each built-in shader reads a fragment's inputs (probe.hpp).
//
// Owns: describe() for the untextured built-in shaders, written with the shaders' own helpers
// (PhongShader::surface_point, FlatShader::lit_point) and their own shadow tests, so that what a probe
// reports is what the shader computed.
#include "shadelab/raster/probe.hpp"

#include <glm/mat3x3.hpp>

#include "shadelab/raster/pipeline.hpp"

namespace shadelab {

ProbeTargets::ProbeTargets(int w, int h, std::span<const PixelCoord> pixels)
    : width(w),
      height(h),
      slot(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), -1),
      records(pixels.size()),
      same_as(pixels.size()) {
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    same_as[i] = i;
    const PixelCoord p = pixels[i];
    if (p.x < 0 || p.y < 0 || p.x >= w || p.y >= h) continue;  // outside: never covered
    std::int32_t& s = slot[static_cast<std::size_t>(p.y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(p.x)];
    if (s >= 0) same_as[i] = static_cast<std::size_t>(s);
    else s = static_cast<std::int32_t>(i);
  }
}

std::array<float, 3> perspective_weights(const std::array<Vec4, 3>& clip, int x, int y, int width, int height) {
  const double ndc_x = (x + 0.5) * 2.0 / width - 1.0, ndc_y = 1.0 - (y + 0.5) * 2.0 / height;
  glm::dmat3 a;
  for (int i = 0; i < 3; ++i) a[i] = glm::dvec3(clip[i].x, clip[i].y, clip[i].w);
  const double det = glm::determinant(a);
  if (!(det != 0.0) || !std::isfinite(det)) return {1.0f / 3.0f, 1.0f / 3.0f, 1.0f / 3.0f};
  const glm::dvec3 e = glm::inverse(a) * glm::dvec3(ndc_x, ndc_y, 1.0);
  const double sum = e.x + e.y + e.z;
  return {static_cast<float>(e.x / sum), static_cast<float>(e.y / sum), static_cast<float>(e.z / sum)};
}

namespace {

// Replays one triangle: its vertex stage returns the given clip positions and passes the given values.
struct ReplayShader {
  static constexpr int varying_count = 3;
  const std::array<Vec4, 3>* clip = nullptr;
  const std::array<Vec3, 3>* values = nullptr;

  Vec4 vertex(const VertexInput& in, Varyings<3>& out) const {
    out.set(0, (*values)[in.index]);
    return (*clip)[in.index];
  }
  Vec3 fragment(const Varyings<3>& in, const FragmentContext&) const { return in.vec3(0); }
};

}  // namespace

std::optional<Vec3> pipeline_interpolation(const std::array<Vec4, 3>& clip, const std::array<Vec3, 3>& values,
                                           PixelCoord pixel, int width, int height) {
  const std::array<Vec3, 3> positions{};  // unused: the replay's vertex stage returns `clip`
  const std::array<std::uint32_t, 3> indices{0, 1, 2};
  RenderTarget target(width, height);
  DrawOptions options;
  options.threads = 1;
  draw(ReplayShader{&clip, &values}, MeshView{positions, {}, {}, indices}, target, options);
  if (!(target.depth[target.colour.index(pixel.x, pixel.y)] < 1.0f)) return std::nullopt;
  return target.colour.at(pixel.x, pixel.y);
}

namespace {

// The visibilities a shadowed shader computed at the pixel (all 1 where no light is shadowed).
void record_visibility(LightVisibility& at, bool shadowed, FragmentRecord& r) {
  r.shadow_tested = true;
  r.relit = shadowed;
  r.visibility.assign(at.count, 1.0f);
  if (shadowed) r.visibility.assign(at.visible().begin(), at.visible().end());
}

// Gouraud's colours: each vertex's side by the triangle's facing, as GouraudShader::fragment picks it.
template <int N>
void record_vertex_colours(const PrimitiveInput<N>& tri, const FragmentContext& ctx, int front_at, int back_at,
                           FragmentRecord& r) {
  for (std::size_t k = 0; k < 3; ++k) r.vertex_colour[k] = tri.vertices[k].vec3(ctx.front_facing ? front_at : back_at);
}

}  // namespace

void describe(const PhongShader&, const Varyings<6>& in, const FragmentContext& ctx, const PrimitiveDataOf<PhongShader>::type&,
              const PrimitiveInput<6>&, FragmentRecord& r) {
  r.described = true;
  r.lit_at = LitAt::pixel;
  r.point = PhongShader::surface_point(in, ctx);
  r.interpolated_normal = in.vec3(3);
}

void describe(const GouraudShader&, const Varyings<6>& in, const FragmentContext& ctx,
              const PrimitiveDataOf<GouraudShader>::type&, const PrimitiveInput<6>& tri, FragmentRecord& r) {
  r.described = true;
  r.lit_at = LitAt::vertices;
  record_vertex_colours(tri, ctx, 0, 3, r);
  r.interpolated_colour = ctx.front_facing ? in.vec3(0) : in.vec3(3);
}

void describe(const FlatShader& s, const Varyings<3>&, const FragmentContext&, const FlatShader::Colour&,
              const PrimitiveInput<3>& tri, FragmentRecord& r) {
  r.described = true;
  r.lit_at = LitAt::centroid;
  r.point = s.lit_point(tri);
}

void describe(const GlFlatShader&, const Varyings<6>&, const FragmentContext& ctx,
              const PrimitiveDataOf<GlFlatShader>::type&, const PrimitiveInput<6>& tri, FragmentRecord& r) {
  r.described = true;
  r.lit_at = LitAt::provoking_vertex;
  record_vertex_colours(tri, ctx, 0, 3, r);
}

void describe(const ShadowedPhongShader& s, const Varyings<6>& in, const FragmentContext& ctx,
              const ShadowedPhongShader::Face& face, const PrimitiveInput<6>& tri, FragmentRecord& r) {
  describe(s.phong, in, ctx, PrimitiveDataOf<PhongShader>::type{}, tri, r);
  const ShadingContext& context = *s.phong.u.context;
  const Vec3 lit_normal = !r.point.front_facing && context.two_sided ? -r.point.normal : r.point.normal;
  LightVisibility at;
  record_visibility(at, at.compute(context, *s.maps, r.point.position, face.geometric_normal, &lit_normal, &face.smooth), r);
}

void describe(const ShadowedGouraudShader& s, const Varyings<12>& in, const FragmentContext& ctx,
              const ShadowedGouraudShader::Triangle& t, const PrimitiveInput<12>& tri, FragmentRecord& r) {
  r.described = true;
  r.lit_at = LitAt::vertices;
  record_vertex_colours(tri, ctx, 0, 3, r);
  r.interpolated_colour = ctx.front_facing ? in.vec3(0) : in.vec3(3);
  r.point.position = in.vec3(6);
  LightVisibility at;
  const ShadowTriangle smooth = t.smooth();
  record_visibility(at, at.compute(*s.gouraud.u.context, *s.maps, in.vec3(6), t.geometric_normal, nullptr, &smooth), r);
  if (r.relit) r.weights = ShadowedGouraudShader::barycentrics(t, in.vec3(6));
}

void describe(const ShadowedFlatShader& s, const Varyings<3>& in, const FragmentContext&, const ShadowedFlatShader::Triangle& t,
              const PrimitiveInput<3>& tri, FragmentRecord& r) {
  r.described = true;
  r.lit_at = LitAt::centroid;
  r.point = s.flat.lit_point(tri);
  LightVisibility at;
  record_visibility(at, at.compute(*s.flat.u.context, *s.maps, in.vec3(0), t.normal, nullptr), r);
}

void describe(const ShadowedGlFlatShader& s, const Varyings<12>& in, const FragmentContext& ctx,
              const ShadowedGlFlatShader::Triangle& t, const PrimitiveInput<12>& tri, FragmentRecord& r) {
  r.described = true;
  r.lit_at = LitAt::provoking_vertex;
  record_vertex_colours(tri, ctx, 3, 6, r);
  r.point.position = in.vec3(0);
  LightVisibility at;
  record_visibility(at, at.compute(*s.per_vertex.u.context, *s.maps, in.vec3(0), t.geometric_normal, nullptr, &t.smooth), r);
}

void describe(const TexturedPhongShader& s, const Varyings<15>& in, const FragmentContext& ctx,
              const TexturedPhongShader::Face& face, const PrimitiveInput<15>&, FragmentRecord& r) {
  const auto [point, side] = s.lit_surface(in, ctx, face);
  r.described = true;
  r.lit_at = LitAt::pixel;
  r.point = point;
  r.interpolated_normal = in.vec3(5);
  r.textured_side = side;
  if (!s.t.maps) return;
  LightVisibility at;
  record_visibility(at, at.compute(*s.u.context, *s.t.maps, point.position, face.geometric_normal, &side.normal, &face.smooth),
                    r);
}

}  // namespace shadelab
