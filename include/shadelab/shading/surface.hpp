// shadelab/shading/surface.hpp — a material side with its textures applied at one surface point.
//
// Owns: what the maps do to the lighting inputs — diffuse_map and vertex colours scale ρd and ρa, a
// normal map replaces the shading normal, a bump map tilts it — and the split of a lit colour that
// Gouraud and flat shading modulate per pixel. The lighting models themselves stay in lighting.hpp:
// every function here ends in shade_side(), so an untextured surface shades exactly as before.
//
// Per shading model (both back ends alike):
//   Phong   everything per pixel: L = shade_side(P, N', ρa·c·T(uv), ρd·c·T(uv), ρs, Le) with c the
//           interpolated vertex colour, T the filtered diffuse texel, N' the bumped / normal-mapped normal.
//   Gouraud lit per vertex with ρa·c_v, ρd·c_v (as glColorMaterial(GL_AMBIENT_AND_DIFFUSE)); the diffuse
//           texture is applied per pixel afterwards, OpenGL's GL_MODULATE with GL_SEPARATE_SPECULAR_COLOR:
//           colour = M·T(uv) + A, M = the vertex-lit ambient + diffuse terms, A = emission + specular
//           (the gl model clamps M and A to [0,1] apiece and the sum again, as OpenGL does).
//   flat    the same, with M and A lit once per triangle (at the centroid with the face normal and the
//           mean vertex colour; gl: at the provoking vertex with its colour), T per pixel.
// Bump and normal maps need a normal per pixel, so they act under Phong shading only; flat and Gouraud
// ignore them (texture_warnings says so once per render).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "shadelab/core/math.hpp"
#include "shadelab/shading/lighting.hpp"
#include "shadelab/shading/texture.hpp"

namespace shadelab {

// What the textures of a surface read at a point, beside its position and normal.
struct SurfaceAttributes {
  Vec2 uv{0.0f};
  TextureFootprint footprint;  // ∂uv/∂x, ∂uv/∂y per pixel (zero: level 0)
  Vec3 dp_du{0.0f};            // bump mapping: the triangle's world-space ∂P/∂u and ∂P/∂v (uv_frame)
  Vec3 dp_dv{0.0f};
  Vec4 tangent{0.0f};          // normal mapping: the interpolated world tangent (xyz) and handedness (w)
  Vec3 colour{1.0f};           // the interpolated vertex colour (1 where the mesh has none)
};

// Bump mapping (Blinn 1978), in surface-gradient form (Mikkelsen 2010): the surface displaced by
// s·h(u,v) along N, P' = P + s·h·N, has the normal
//   N' = normalize(N − s·∇h),  ∇h = ∂h/∂u·(Pv × N)/D + ∂h/∂v·(N × Pu)/D,  D = N·(Pu × Pv),
// to first order (Blinn's approximation: h·∂N/∂u is dropped). ∇h is the gradient of h on the surface in
// world units, so for an orthogonal parametrisation it is ∂h/∂u/|Pu| along Pu plus ∂h/∂v/|Pv| along Pv.
// Units: bump_scale s is the displacement in world units of a height value of 1 (a height map stores
// h ∈ [0,1]), the convention of pbrt's bump mapping. N unit; returns N where D = 0 (degenerate uvs).
Vec3 bump_normal(Vec3 n, Vec3 dp_du, Vec3 dp_dv, Vec2 dh_duv, float bump_scale);

// Normal mapping in tangent space (MikkTSpace's convention, OpenGL's green-up maps): n_ts = 2·rgb − 1,
//   N' = normalize(n_ts.x·T + n_ts.y·B + n_ts.z·N),  B = w·(N × T),
// with T the tangent made orthogonal to N (Gram–Schmidt) and normalised, w its handedness.
Vec3 normal_mapped(Vec3 n, Vec4 tangent, Vec3 rgb);

// One side of a material at a point, textures applied: its colours and its (front-oriented) normal.
struct TexturedSide {
  SurfaceColours colours;
  Vec3 normal{0.0f, 1.0f, 0.0f};
};
// ρa and ρd times the vertex colour and the diffuse texel; then the normal map, then the bump map
// (so a material with both bumps the normal-mapped normal). `normal` is the unit shading normal on the
// front side; `perturb` false leaves it alone (flat and Gouraud shading).
TexturedSide apply_textures(const SurfaceMaterial& material, const SurfaceTextures& textures,
                            const SurfaceAttributes& attributes, Vec3 normal, bool perturb = true);

// shade()'s choice of side (the back with two_sided on a back face) with its textures applied, and the
// normal oriented for lighting (flipped on the back: a bump seen from behind is a dent).
TexturedSide resolve_surface(const ShadingContext& context, const SurfacePoint& point, const Material& material,
                             const MaterialTextures& textures, const SurfaceAttributes& attributes);

// shade() with textures: shade_side() of resolve_surface() — Phong shading and ray hits.
Vec3 shade_textured(const ShadingContext& context, const SurfacePoint& point, const Material& material,
                    const MaterialTextures& textures, const SurfaceAttributes& attributes,
                    std::span<const float> visibility = {});

// A lit colour in the two parts GL_MODULATE with separate specular treats apart (see the top).
struct SplitColour {
  Vec3 modulated{0.0f};  // emission excluded: ρa and ρd terms, which the diffuse texel multiplies
  Vec3 added{0.0f};      // Le + the specular terms
};
SplitColour shade_split(const ShadingContext& context, Vec3 position, Vec3 normal, const SurfaceColours& colours,
                        std::span<const float> visibility = {});
// M·T + A (gl: clamped to [0,1]).
inline Vec3 modulate(const ShadingContext& context, const SplitColour& split, Vec3 texel) {
  const Vec3 c = split.modulated * texel + split.added;
  return clamps_colour(context.model) ? glm::clamp(c, Vec3(0.0f), Vec3(1.0f)) : c;
}
// The material side's colours times a vertex colour (glColorMaterial(GL_AMBIENT_AND_DIFFUSE)).
inline SurfaceColours with_vertex_colour(const SurfaceMaterial& m, Vec3 colour) {
  SurfaceColours c = colours_of(m);
  c.ambient *= colour;
  c.diffuse *= colour;
  return c;
}
// The diffuse texel a Gouraud / flat pixel modulates with (1 without a diffuse map).
inline Vec3 diffuse_texel(const SurfaceTextures& t, Vec2 uv, const TextureFootprint& footprint) {
  return t.diffuse ? t.diffuse->sample(uv, footprint, t.wrap, t.filter) : Vec3(1.0f);
}

// Whether an object needs the textured path: its material has a map, or its mesh vertex colours.
inline bool needs_texturing(const MaterialTextures& textures, const Mesh& mesh) {
  return textures.any() || (!mesh.colors.empty() && mesh.colors.size() == mesh.positions.size());
}

// What a user should hear once per render about textures: maps that were dropped, bump and normal maps
// under flat or Gouraud shading (which ignore them), maps on meshes without uvs.
std::vector<std::string> texture_warnings(const Scene& scene, const RenderSettings& settings,
                                          const TextureSet& textures);
// The same, from the scene's material maps alone, before any texture is decoded (the CLI's warnings).
std::vector<std::string> texture_warnings(const Scene& scene, const RenderSettings& settings);

}  // namespace shadelab
