// src/shading/surface.cpp — textures applied to a material side at a point (surface.hpp).
//
// Owns: bump and normal mapping, the diffuse and vertex-colour modulation, the Gouraud/flat split.
// Must not touch: the lighting models (every path ends in shade_side()), texture sampling itself.
#include "shadelab/shading/surface.hpp"

#include <set>

namespace shadelab {

Vec3 bump_normal(Vec3 n, Vec3 dp_du, Vec3 dp_dv, Vec2 dh_duv, float bump_scale) {
  const float d = glm::dot(n, glm::cross(dp_du, dp_dv));
  if (!(std::abs(d) > 0.0f) || !std::isfinite(d)) return n;
  const Vec3 gradient = (dh_duv.x * glm::cross(dp_dv, n) + dh_duv.y * glm::cross(n, dp_du)) / d;
  const Vec3 bumped = n - bump_scale * gradient;
  const float len = glm::length(bumped);
  return len > 0.0f && std::isfinite(len) ? bumped / len : n;
}

Vec3 normal_mapped(Vec3 n, Vec4 tangent, Vec3 rgb) {
  const Vec3 ts = 2.0f * rgb - 1.0f;
  Vec3 t = Vec3(tangent) - glm::dot(n, Vec3(tangent)) * n;
  float len = glm::length(t);
  if (!(len > 1e-12f)) {  // no usable tangent: any direction in the tangent plane
    const Vec3 axis = std::abs(n.x) < 0.9f ? Vec3(1.0f, 0.0f, 0.0f) : Vec3(0.0f, 1.0f, 0.0f);
    t = glm::cross(axis, n);
    len = glm::length(t);
  }
  t /= len;
  const float w = tangent.w < 0.0f ? -1.0f : 1.0f;
  const Vec3 b = w * glm::cross(n, t);
  const Vec3 mapped = ts.x * t + ts.y * b + ts.z * n;
  const float mapped_len = glm::length(mapped);
  return mapped_len > 0.0f && std::isfinite(mapped_len) ? mapped / mapped_len : n;
}

TexturedSide apply_textures(const SurfaceMaterial& m, const SurfaceTextures& t, const SurfaceAttributes& a, Vec3 normal,
                            bool perturb) {
  TexturedSide out{colours_of(m), normal};
  Vec3 albedo = a.colour;
  if (t.diffuse) albedo *= t.diffuse->sample(a.uv, a.footprint, t.wrap, t.filter);
  out.colours.ambient *= albedo;
  out.colours.diffuse *= albedo;
  if (!perturb) return out;
  if (t.normal) out.normal = normal_mapped(out.normal, a.tangent, t.normal->sample(a.uv, a.footprint, t.wrap, t.filter));
  if (t.bump)
    out.normal = bump_normal(out.normal, a.dp_du, a.dp_dv, t.bump->height_gradient(a.uv, a.footprint, t.wrap, t.filter),
                             t.bump_scale);
  return out;
}

TexturedSide resolve_surface(const ShadingContext& context, const SurfacePoint& point, const Material& material,
                             const MaterialTextures& textures, const SurfaceAttributes& attributes) {
  const bool back = !point.front_facing && context.two_sided;
  TexturedSide side = back ? apply_textures(material.back, textures.back, attributes, point.normal)
                           : apply_textures(material.front, textures.front, attributes, point.normal);
  if (back) side.normal = -side.normal;
  return side;
}

Vec3 shade_textured(const ShadingContext& context, const SurfacePoint& point, const Material& material,
                    const MaterialTextures& textures, const SurfaceAttributes& attributes,
                    std::span<const float> visibility) {
  const TexturedSide side = resolve_surface(context, point, material, textures, attributes);
  return shade_side(context, point.position, side.normal, side.colours, visibility);
}

SplitColour shade_split(const ShadingContext& context, Vec3 position, Vec3 normal, const SurfaceColours& colours,
                        std::span<const float> visibility) {
  // Lighting is linear in ρa, ρd, ρs and Le, so the two halves sum to the whole (before the gl clamp).
  SurfaceColours reflected = colours, rest = colours;
  reflected.specular = reflected.emission = Vec3(0.0f);
  rest.ambient = rest.diffuse = Vec3(0.0f);
  const Vec3 modulated = shade_side(context, position, normal, reflected, visibility);
  const Vec3 added = shade_side(context, position, normal, rest, visibility);
  if (context.model != LightingModel::gooch) return SplitColour{modulated, added};
  // Gooch's tones are affine in ρd, k = (0, 0, b)·(1 − t) + (y, y, 0)·t + ρd·(α(1 − t) + βt): the constant
  // part is in both halves, and only the ρd part is the texel's to multiply.
  const SurfaceColours black{Vec3(0.0f), Vec3(0.0f), Vec3(0.0f), Vec3(0.0f), colours.shininess};
  const Vec3 constant = shade_side(context, position, normal, black, visibility);
  return SplitColour{modulated - constant, added};
}

namespace {

// The warnings that follow from the scene alone: which materials have maps that the shading model
// ignores, and which are used on meshes without uvs. `perturbs(m)` and `any(m)` say what material m has.
template <class Perturbs, class Any>
void scene_texture_warnings(const Scene& scene, const RenderSettings& settings, Perturbs perturbs, Any any,
                            std::vector<std::string>& out) {
  const bool per_pixel_normal = settings.shading == ShadingModel::phong || settings.backend == Backend::path;
  std::set<std::uint32_t> ignored_maps, without_uvs;
  for (const Object& object : scene.objects) {
    if (perturbs(object.material) && !per_pixel_normal) ignored_maps.insert(object.material);
    if (any(object.material) && object.mesh < scene.meshes.size() && scene.meshes[object.mesh].uvs.empty())
      without_uvs.insert(object.material);
  }
  for (std::uint32_t m : ignored_maps)
    out.push_back("material \"" + scene.materials[m].name + "\": bump and normal maps act under phong shading only; " +
                  std::string(to_string(settings.shading)) + " shading ignores them");
  for (std::uint32_t m : without_uvs)
    out.push_back("material \"" + scene.materials[m].name +
                  "\" has texture maps but a mesh using it has no uvs: its maps are read at uv (0, 0)");
}

}  // namespace

std::vector<std::string> texture_warnings(const Scene& scene, const RenderSettings& settings,
                                          const TextureSet& textures) {
  std::vector<std::string> out = textures.warnings;
  scene_texture_warnings(
      scene, settings, [&](std::uint32_t m) { return textures.of(m).perturbs_normal(); },
      [&](std::uint32_t m) { return textures.of(m).any(); }, out);
  return out;
}

std::vector<std::string> texture_warnings(const Scene& scene, const RenderSettings& settings) {
  std::vector<std::string> out;
  auto perturbs = [&](std::uint32_t m) {
    if (m >= scene.materials.size()) return false;
    const Material& mat = scene.materials[m];
    return !mat.front.bump_map.empty() || !mat.front.normal_map.empty() || !mat.back.bump_map.empty() ||
           !mat.back.normal_map.empty();
  };
  auto any = [&](std::uint32_t m) {
    return m < scene.materials.size() && (perturbs(m) || !scene.materials[m].front.diffuse_map.empty() ||
                                          !scene.materials[m].back.diffuse_map.empty());
  };
  scene_texture_warnings(scene, settings, perturbs, any, out);
  return out;
}

}  // namespace shadelab
