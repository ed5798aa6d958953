// src/tools/explain.cpp — explain a pixel (tools/explain.hpp).
//
// Owns: turning a probe of the render (raster/probe.hpp, ray/ray_caster.hpp's probe_ray) into an account
// of the pixel, and its text. Must not touch: the lighting models (every sum comes from
// shading/breakdown.hpp), the pipelines themselves.
#include "shadelab/tools/explain.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "shadelab/core/error.hpp"
#include "shadelab/core/transform.hpp"
#include "shadelab/image/encode.hpp"
#include "shadelab/raster/probe.hpp"
#include "shadelab/raster/raster.hpp"
#include "shadelab/ray/accelerator.hpp"
#include "shadelab/ray/ray_caster.hpp"
#include "shadelab/ray/world.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/render/renderer.hpp"
#include "shadelab/shading/shade_batch.hpp"
#include "shadelab/shading/texture.hpp"

namespace shadelab {

std::string_view to_string(LitWhere where) {
  switch (where) {
    case LitWhere::pixel: return "pixel";
    case LitWhere::vertices: return "vertices";
    case LitWhere::centroid: return "centroid";
    case LitWhere::provoking_vertex: return "provoking-vertex";
  }
  return "pixel";
}

namespace {

void check_request(const RenderSettings& settings, std::span<const PixelCoord> pixels) {
  validate_settings(settings);
  if (settings.backend == Backend::path)
    throw InputError({}, "--backend", "explain follows the raster and ray back ends; a path-traced pixel is an average "
                                      "of random paths, with no one sum to show");
  if (settings.samples != 1)
    throw InputError({}, "--samples", fmt::format("explain needs samples 1 (got {}): an anti-aliased pixel is the mean "
                                                  "of {} sums; explain it at --samples 1, or at a larger --width/--height",
                                                  settings.samples, settings.samples));
  for (const PixelCoord p : pixels)
    if (p.x < 0 || p.y < 0 || p.x >= settings.width || p.y >= settings.height)
      throw InputError({}, "--pixel", fmt::format("({}, {}) is outside the {}x{} image; expected x in 0..{} and y in 0..{}",
                                                  p.x, p.y, settings.width, settings.height, settings.width - 1,
                                                  settings.height - 1));
}

// Object and local triangle of a triangle index over all objects in order (the raster's primitive ids and
// the ray back end's world triangles both count this way).
struct Located {
  std::size_t object = 0, triangle = 0;
};
Located locate(const Scene& scene, std::size_t global) {
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const std::size_t count = scene.meshes[scene.objects[o].mesh].triangle_count();
    if (global < count) return {o, global};
    global -= count;
  }
  return {};
}

// The world corners of a triangle, as the vertex stage and the world geometry place them: M·p.
std::array<Vec3, 3> world_corners(const Scene& scene, const Located& at) {
  const Object& object = scene.objects[at.object];
  const Mesh& mesh = scene.meshes[object.mesh];
  std::array<Vec3, 3> p;
  for (std::size_t k = 0; k < 3; ++k)
    p[k] = Vec3(object.transform * Vec4(mesh.positions[mesh.indices[3 * at.triangle + k]], 1.0f));
  return p;
}

Vec3 unit_or_zero(Vec3 v) {
  const float len = glm::length(v);
  return len > 0.0f ? v / len : Vec3(0.0f);
}

// The part of the explanation every back end shares: what the pixel sees.
void describe_hit(const Scene& scene, const Located& at, bool front_facing, bool back_material, PixelExplanation& e) {
  const Object& object = scene.objects[at.object];
  e.hit = true;
  e.object = at.object;
  e.mesh = object.mesh;
  e.triangle = at.triangle;
  e.material = scene.materials[object.material].name;
  e.front_facing = front_facing;
  e.back_material = back_material;
  const std::array<Vec3, 3> p = world_corners(scene, at);
  e.geometric_normal = unit_or_zero(glm::cross(p[1] - p[0], p[2] - p[0]));
}

LitWhere lit_where(const RenderSettings& s) {
  switch (s.shading) {
    case ShadingModel::phong: return LitWhere::pixel;
    case ShadingModel::gouraud: return LitWhere::vertices;
    case ShadingModel::flat: return is_opengl_model(s.lighting) ? LitWhere::provoking_vertex : LitWhere::centroid;
  }
  return LitWhere::pixel;
}

// Exposure, encoding and rounding of the render's value, as write_image does them (image/encode.hpp).
void encode(const RenderSettings& settings, PixelExplanation& e) {
  e.exposure = settings.exposure;
  const float gain = std::exp2(settings.exposure);
  e.linear = gain != 1.0f ? e.radiance * gain : e.radiance;
  e.srgb = settings.output.value_or(OutputEncoding::srgb) == OutputEncoding::srgb;
  for (int c = 0; c < 3; ++c) {
    e.encoded[c] = e.srgb ? linear_to_srgb(e.linear[c]) : e.linear[c];
    e.srgb8[static_cast<std::size_t>(c)] = quantize_8bit(e.encoded[c]);
  }
}

// The side of the material a vertex or point is lit with, and its normal oriented for it.
ShadingBreakdown explain_side(const ShadingContext& context, const Material& m, Vec3 p, Vec3 n, bool back,
                              std::span<const float> visibility) {
  return back ? explain_shade_side(context, p, -n, colours_of(m.back), visibility)
              : explain_shade_side(context, p, n, colours_of(m.front), visibility);
}

// What the rasterizer's SIMD shading (shade_batch) gives for one point lit on the chosen side, the normal
// already oriented: the render's own evaluation of the inputs the breakdown explains.
Vec3 batched_colour(const ShadingContext& context, Vec3 p, Vec3 lit_normal, const SurfaceColours& colours,
                    std::span<const float> visibility) {
  ShadingContext side = context;
  side.two_sided = false;  // the side is chosen, and the normal flipped, by the caller (as shade_oriented does)
  float px = p.x, py = p.y, pz = p.z, nx = lit_normal.x, ny = lit_normal.y, nz = lit_normal.z, r = 0, g = 0, b = 0;
  const auto one = [](float& f) { return std::span<float>(&f, 1); };
  shade_batch(side, PointBatch{one(px), one(py), one(pz), one(nx), one(ny), one(nz), {}}, colours,
              ColourBatch{one(r), one(g), one(b)}, visibility);
  return Vec3(r, g, b);
}

// A textured Phong pixel: the side's colours (ρa, ρd times the texel and the vertex colour) and its normal
// after the normal and bump maps, lit as the textured shaders light them (shade_side).
void explain_mapped(const ShadingContext& context, const SurfacePoint& point, const TexturedSide& side,
                    std::span<const float> visibility, PixelExplanation& e) {
  e.mapped_normal = side.normal;
  e.at_point = explain_shade_side(context, point.position, side.normal, side.colours, visibility);
  e.explained = e.at_point->colour;
}

const char* kTexturedNote =
    "this object has texture maps or vertex colours: the diffuse texel and the vertex colour scale rho_a and rho_d "
    "(shading/surface.hpp); under Gouraud and flat shading the lit colour is split into a part the diffuse texel "
    "multiplies and one it does not, which is not broken down yet: only the render's value is shown";

// A textured pixel whose terms are not broken down (Gouraud, flat): the render's value, with the note.
PixelExplanation textured_without_terms(PixelExplanation e, Vec3 colour) {
  e.textured = true;
  e.explained = colour;
  e.notes.emplace_back(kTexturedNote);
  return e;
}

// ---- raster ----------------------------------------------------------------------------------------

// The world point a raster pixel sees: its perspective-correct barycentrics applied to the corners.
Vec3 seen_point(const std::array<Vec3, 3>& corners, const std::array<float, 3>& weights) {
  return weights[0] * corners[0] + weights[1] * corners[1] + weights[2] * corners[2];
}

PixelExplanation explain_fragment(const Scene& scene, const RenderSettings& settings, const ShadingContext& context,
                                  PixelCoord pixel, const FragmentRecord& r) {
  PixelExplanation e;
  e.radiance = r.covered ? r.colour : settings.background;
  if (!r.covered) return e;
  const Located at = locate(scene, r.primitive_id);
  const Object& object = scene.objects[at.object];
  const Material& material = scene.materials[object.material];
  const bool back = !r.front_facing && settings.two_sided;
  describe_hit(scene, at, r.front_facing, back, e);
  e.lit_where = lit_where(settings);
  if (!r.described) return textured_without_terms(std::move(e), r.colour);
  e.visibility = r.visibility;
  const std::span<const float> visibility(r.visibility);
  if (r.textured_side) {  // textured Phong: the terms with the maps applied (surface.hpp), scalar as the shader
    e.textured = true;
    e.position = r.point.position;
    e.interpolated_normal = r.interpolated_normal;
    explain_mapped(context, r.point, *r.textured_side, visibility, e);
    return e;
  }
  switch (r.lit_at) {
    case LitAt::pixel:
      e.position = r.point.position;
      e.interpolated_normal = r.interpolated_normal;
      e.at_point = explain_shade(context, r.point, material, visibility);
      e.explained = r.batched ? batched_colour(context, r.point.position, e.at_point->normal, e.at_point->colours, visibility)
                              : e.at_point->colour;
      return e;
    case LitAt::centroid:
      e.position = seen_point(world_corners(scene, at), r.weights);
      e.at_point = explain_shade(context, r.point, material, visibility);
      e.explained = e.at_point->colour;
      return e;
    case LitAt::vertices:
    case LitAt::provoking_vertex: break;
  }
  // The vertices as the vertex stage lit them: world position M·p, normal normalize(N·n) (shaders.hpp).
  const Mesh& mesh = scene.meshes[object.mesh];
  const Mat3 to_world_normal = normal_matrix(object.transform);
  const std::array<Vec3, 3> corners = world_corners(scene, at);
  e.position = seen_point(corners, r.weights);
  const bool provoking = r.lit_at == LitAt::provoking_vertex;
  for (std::size_t k = provoking ? 2 : 0; k < 3; ++k) {
    VertexExplanation v;
    v.index = mesh.indices[3 * at.triangle + k];
    v.position = corners[k];
    v.normal = unit_or_zero(to_world_normal * mesh.normals[v.index]);
    v.weight = provoking ? 1.0f : r.weights[k];
    v.lighting = explain_side(context, material, v.position, v.normal, back, visibility);
    // A shadowed pixel re-lights its vertices (shadowed_shaders.hpp); the vertex stage's colours are unshadowed.
    v.colour = v.lighting.colour;
    if (!r.relit) {
      v.rendered = r.vertex_colour[k];
      if (r.batched) v.colour = batched_colour(context, v.position, v.lighting.normal, v.lighting.colours, {});
    }
    e.vertices.push_back(std::move(v));
  }
  if (provoking) {
    e.explained = e.vertices.front().colour;
    return e;
  }
  const std::array<Vec3, 3> colours{e.vertices[0].colour, e.vertices[1].colour, e.vertices[2].colour};
  if (r.relit) {  // a shadowed pixel: the shader's own sum, with the 3D barycentrics it took (shadowed_shaders.hpp)
    for (std::size_t k = 0; k < 3; ++k) e.explained += r.weights[k] * colours[k];
    return e;
  }
  // Σ weight·colour, evaluated as the rasterizer interpolates (its planes in float): the same triangle
  // through the pipeline with these vertex colours.
  const std::optional<Vec3> interpolated =
      pipeline_interpolation(r.clip, colours, pixel, settings.width, settings.height);
  e.explained = interpolated ? *interpolated
                             : r.weights[0] * colours[0] + r.weights[1] * colours[1] + r.weights[2] * colours[2];
  return e;
}

// ---- ray -------------------------------------------------------------------------------------------

PixelExplanation explain_hit(const Scene& scene, const RenderSettings& settings, const ShadingContext& context,
                             const WorldGeometry& world, const RayPixelRecord& r) {
  PixelExplanation e;
  e.radiance = r.hit ? r.colour : settings.background;
  if (!r.hit) return e;
  const Located at = locate(scene, r.triangle);
  const Material& material = scene.materials[scene.objects[at.object].material];
  describe_hit(scene, at, r.front_facing, r.back_side, e);
  e.position = r.position;
  e.lit_where = lit_where(settings);
  if (r.textured_side) {
    e.textured = true;
    explain_mapped(context, SurfacePoint{r.position, r.normal, r.front_facing}, *r.textured_side, r.visibility, e);
    return e;
  }
  if (r.textured) return textured_without_terms(std::move(e), r.colour);
  e.visibility = r.visibility;
  const std::span<const float> visibility(r.visibility);
  const std::size_t t = r.triangle;
  switch (e.lit_where) {
    case LitWhere::pixel:
      e.at_point = explain_shade(context, SurfacePoint{r.position, r.normal, r.front_facing}, material, visibility);
      e.explained = e.at_point->colour;
      return e;
    case LitWhere::centroid:
      e.at_point = explain_side(context, material, r.centroid, world.flat_normals[t], r.back_side, visibility);
      e.explained = e.at_point->colour;
      return e;
    case LitWhere::vertices:
    case LitWhere::provoking_vertex: break;
  }
  const bool provoking = e.lit_where == LitWhere::provoking_vertex;
  const std::uint32_t first_vertex = world.vertex(t, 0) - scene.meshes[e.mesh].indices[3 * at.triangle];
  Vec3 sum(0.0f);
  for (int k = provoking ? 2 : 0; k < 3; ++k) {
    VertexExplanation v;
    const std::uint32_t w = world.vertex(t, k);
    v.index = w - first_vertex;
    v.position = world.positions[w];
    v.normal = world.normals[w];
    v.weight = provoking ? 1.0f : r.barycentric[k];  // the hit's barycentrics: perspective-correct by construction
    v.lighting = explain_side(context, material, v.position, v.normal, r.back_side, visibility);
    v.colour = v.lighting.colour;
    sum += v.weight * v.colour;
    e.vertices.push_back(std::move(v));
  }
  e.explained = provoking ? e.vertices.front().lighting.colour : sum;
  return e;
}

}  // namespace

std::vector<PixelExplanation> explain_pixels(const Scene& input, const RenderSettings& settings,
                                             std::span<const PixelCoord> pixels) {
  check_request(settings, pixels);
  // The scene as render() draws it: validated, meshes completed (smooth normals where missing).
  const Renderer prepared(input);
  const Scene& scene = prepared.scene();
  const TextureSet textures = load_textures(scene);
  const std::vector<ShadingLight> lights = prepare_lights(scene.lights);
  const ShadingContext context = make_shading_context(scene, settings, lights);

  std::vector<PixelExplanation> out;
  if (settings.backend == Backend::raster) {
    std::optional<ShadowMaps> maps;
    if (settings.shadows) maps = build_scene_shadow_maps(scene, settings.threads);
    const std::vector<FragmentRecord> records = probe_raster(scene, settings, textures, maps ? &*maps : nullptr, pixels);
    for (std::size_t i = 0; i < pixels.size(); ++i)
      out.push_back(explain_fragment(scene, settings, context, pixels[i], records[i]));
  } else {
    const WorldGeometry world = build_world_geometry(scene, settings.threads, resolve_accelerator(settings.accelerator));
    const std::vector<RayPixelRecord> records = probe_ray(scene, settings, textures, world, pixels);
    for (const RayPixelRecord& r : records) out.push_back(explain_hit(scene, settings, context, world, r));
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    PixelExplanation& e = out[i];
    e.pixel = pixels[i];
    e.width = settings.width;
    e.height = settings.height;
    e.backend = settings.backend;
    e.lighting = settings.lighting;
    e.shading = settings.shading;
    if (!e.hit) e.explained = e.radiance;
    encode(settings, e);
  }
  return out;
}

PixelExplanation explain_pixel(const Scene& scene, const RenderSettings& settings, PixelCoord pixel) {
  return explain_pixels(scene, settings, std::span<const PixelCoord>(&pixel, 1)).front();
}

}  // namespace shadelab
