// shadelab/raster/textured_shaders.hpp — the built-in shaders for objects with texture maps or vertex colours.
//
// Owns: where textures are sampled in flat, Gouraud and Phong shading, and the screen-space derivatives
// of the texture coordinates that pick the mip level. Objects without maps or vertex colours keep the
// shaders of shaders.hpp and shadowed_shaders.hpp, so their pictures stay bit for bit what they were.
// What each model does with the maps is stated once, in shading/surface.hpp; shadows work as in
// shadowed_shaders.hpp (a per-pixel test, the lighting re-done with the pixel's visibilities), here
// behind a null-or-not ShadowMaps pointer rather than a twin shader.
//
// Derivatives, exactly at each pixel centre, from the unclipped triangle (the 2D homogeneous form of
// Olano & Greer 1997): with A the 3×3 matrix whose columns are the clip-space (x, y, w) of the three
// vertices, the perspective-correct barycentrics at NDC (X, Y) are b = e/Σe with e = A⁻¹·(X, Y, 1).
// An attribute f = F/S with F = Σ eᵢfᵢ and S = Σ eᵢ, both linear in (X, Y), so
//   ∂f/∂X = (∂F/∂X − f·∂S/∂X)/S,   and ∂X/∂x = 2/W, ∂Y/∂y = −2/H per pixel.
// (OpenGL computes the same derivatives by differencing a 2×2 quad; these are the exact values.)
#pragma once

#include <array>

#include "shadelab/raster/shaders.hpp"
#include "shadelab/raster/shadow_map.hpp"
#include "shadelab/shading/surface.hpp"

namespace shadelab {

// What the textured shaders need beside ObjectUniforms.
struct TextureUniforms {
  const MaterialTextures* textures = nullptr;
  const ShadowMaps* maps = nullptr;  // shadow maps, or null for none
  int viewport_width = 1;
  int viewport_height = 1;
};

// u and v of one triangle as functions of the pixel (see the top), for the texture footprint.
struct ScreenUvGradient {
  Vec3 s{0.0f};            // S(X, Y) = s.x·X + s.y·Y + s.z
  Vec2 u_xy{0.0f};         // (∂F/∂X, ∂F/∂Y) for f = u − origin.x
  Vec2 v_xy{0.0f};         // the same for v − origin.y
  Vec2 origin{0.0f};       // vertex 0's uv: subtracted so that tiled (large) uvs keep their precision
  Vec2 ndc_per_pixel{0.0f};  // (2/W, −2/H)

  TextureFootprint footprint(int px, int py, Vec2 uv) const {
    const float x = (static_cast<float>(px) + 0.5f) * ndc_per_pixel.x - 1.0f;
    const float y = 1.0f + (static_cast<float>(py) + 0.5f) * ndc_per_pixel.y;
    const float s_here = s.x * x + s.y * y + s.z;
    if (!(s_here != 0.0f)) return {};
    const Vec2 f = uv - origin;
    const float inv = 1.0f / s_here;
    const Vec2 d_dx((u_xy.x - f.x * s.x) * inv, (v_xy.x - f.y * s.x) * inv);
    const Vec2 d_dy((u_xy.y - f.x * s.y) * inv, (v_xy.y - f.y * s.y) * inv);
    return TextureFootprint{d_dx * ndc_per_pixel.x, d_dy * ndc_per_pixel.y};
  }
};

inline ScreenUvGradient screen_uv_gradient(const std::array<Vec4, 3>& clip, const std::array<Vec2, 3>& uv,
                                           int width, int height) {
  ScreenUvGradient g;
  g.origin = uv[0];
  g.ndc_per_pixel = Vec2(2.0f / static_cast<float>(width), -2.0f / static_cast<float>(height));
  glm::dmat3 a;
  for (int i = 0; i < 3; ++i) a[i] = glm::dvec3(clip[i].x, clip[i].y, clip[i].w);
  const double det = glm::determinant(a);
  if (!(det != 0.0) || !std::isfinite(det)) return g;  // edge-on: culled as degenerate before this anyway
  const glm::dmat3 inv = glm::inverse(a);  // e_i = X·inv[0][i] + Y·inv[1][i] + inv[2][i]
  glm::dvec3 s(0.0), u(0.0), v(0.0);
  for (int i = 0; i < 3; ++i) {
    const glm::dvec3 row(inv[0][i], inv[1][i], inv[2][i]);
    const double du = static_cast<double>(uv[i].x) - uv[0].x, dv = static_cast<double>(uv[i].y) - uv[0].y;
    s += row;
    u += du * row;
    v += dv * row;
  }
  g.s = Vec3(s);
  g.u_xy = Vec2(static_cast<float>(u.x), static_cast<float>(u.y));
  g.v_xy = Vec2(static_cast<float>(v.x), static_cast<float>(v.y));
  return g;
}

template <int N>
ScreenUvGradient screen_uv_gradient(const PrimitiveInput<N>& tri, int uv_at, const TextureUniforms& t) {
  return screen_uv_gradient(tri.clip_positions, {tri.vertices[0].vec2(uv_at), tri.vertices[1].vec2(uv_at),
                                                 tri.vertices[2].vec2(uv_at)},
                            t.viewport_width, t.viewport_height);
}

// Phong shading with textures: every map per pixel (surface.hpp). Varyings: world position 0–2, uv 3–4,
// world normal 5–7, world tangent 8–10 and its handedness 11, vertex colour 12–14.
struct TexturedPhongShader {
  static constexpr int varying_count = 15;
  ObjectUniforms u;
  TextureUniforms t;

  struct Face {
    ScreenUvGradient gradient;
    UvFrame frame;           // world-space ∂P/∂u, ∂P/∂v for bump mapping
    Vec3 geometric_normal;   // for the shadow test
    ShadowTriangle smooth;   // likewise: corners and vertex normals
  };

  Vec4 vertex(const VertexInput& in, Varyings<15>& out) const {
    out.set(0, Vec3(u.model * Vec4(in.position, 1.0f)));
    out.set(3, in.uv);
    out.set(5, safe_normalize(u.normal_matrix * in.normal));
    // A tangent is a direction along the surface: it transforms by M itself; a mirror turns N × T around.
    out.set(8, Mat3(u.model) * Vec3(in.tangent));
    out[11] = in.tangent.w * u.handedness;
    out.set(12, in.colour);
    return u.model_view_projection * Vec4(in.position, 1.0f);
  }
  Face primitive(const PrimitiveInput<15>& tri) const {
    const Vec3 p0 = tri.vertices[0].vec3(0), p1 = tri.vertices[1].vec3(0), p2 = tri.vertices[2].vec3(0);
    return Face{screen_uv_gradient(tri, 3, t),
                uv_frame(p0, p1, p2, tri.vertices[0].vec2(3), tri.vertices[1].vec2(3), tri.vertices[2].vec2(3)),
                glm::cross(p1 - p0, p2 - p0),
                ShadowTriangle{{p0, p1, p2},
                               {safe_normalize(tri.vertices[0].vec3(5)), safe_normalize(tri.vertices[1].vec3(5)),
                                safe_normalize(tri.vertices[2].vec3(5))}}};
  }
  // What a fragment lights: the interpolated point, and the material side with the maps applied there.
  struct LitSurface {
    SurfacePoint point;
    TexturedSide side;
  };
  LitSurface lit_surface(const Varyings<15>& in, const FragmentContext& ctx, const Face& face) const {
    const SurfacePoint point{in.vec3(0), safe_normalize(in.vec3(5)), ctx.front_facing};
    SurfaceAttributes a;
    a.uv = in.vec2(3);
    a.footprint = face.gradient.footprint(ctx.x, ctx.y, a.uv);
    a.dp_du = face.frame.dp_du;
    a.dp_dv = face.frame.dp_dv;
    a.tangent = Vec4(in.vec3(8), in[11]);
    a.colour = in.vec3(12);
    return LitSurface{point, resolve_surface(*u.context, point, *u.material, *t.textures, a)};
  }
  Vec3 fragment(const Varyings<15>& in, const FragmentContext& ctx, const Face& face) const {
    const ShadingContext& context = *u.context;
    const auto [point, side] = lit_surface(in, ctx, face);
    if (t.maps) {
      LightVisibility visibility;
      if (visibility.compute(context, *t.maps, point.position, face.geometric_normal, &side.normal, &face.smooth))
        return shade_side(context, point.position, side.normal, side.colours, visibility.visible());
    }
    return shade_side(context, point.position, side.normal, side.colours);
  }
};

// Gouraud shading with textures, and (provoking = true) flat shading with the gl model: vertices lit with
// their colours, split into M and A (surface.hpp), the diffuse texel applied per pixel. Varyings: world
// position 0–2, uv 3–4, front M 5–7, front A 8–10, back M 11–13, back A 14–16; flat: world normal 17–19,
// vertex colour 20–22 (only the per-primitive stage reads them, from each vertex).
struct TexturedGouraudShader {
  static constexpr int varying_count = 23;
  static constexpr int flat_varying_count = 6;
  ObjectUniforms u;
  TextureUniforms t;
  bool provoking = false;  // gl flat: the provoking (last) vertex's colours for the whole triangle

  struct Triangle {
    ScreenUvGradient gradient;
    std::array<Vec3, 3> position, normal, colour;
    SplitColour provoking_front, provoking_back;
    Vec3 geometric_normal;
  };

  Vec4 vertex(const VertexInput& in, Varyings<23>& out) const {
    const ShadingContext& context = *u.context;
    const Vec3 world = Vec3(u.model * Vec4(in.position, 1.0f));
    const Vec3 normal = safe_normalize(u.normal_matrix * in.normal);
    const SplitColour front = shade_split(context, world, normal, with_vertex_colour(u.material->front, in.colour));
    // Without two-sided lighting a back face is lit exactly like a front face.
    const SplitColour back = context.two_sided
                                 ? shade_split(context, world, -normal, with_vertex_colour(u.material->back, in.colour))
                                 : front;
    out.set(0, world);
    out.set(3, in.uv);
    out.set(5, front.modulated);
    out.set(8, front.added);
    out.set(11, back.modulated);
    out.set(14, back.added);
    out.set(17, normal);
    out.set(20, in.colour);
    return u.model_view_projection * Vec4(in.position, 1.0f);
  }
  Triangle primitive(const PrimitiveInput<23>& tri) const {
    Triangle r;
    r.gradient = screen_uv_gradient(tri, 3, t);
    for (std::size_t k = 0; k < 3; ++k) {
      r.position[k] = tri.vertices[k].vec3(0);
      r.normal[k] = tri.vertices[k].vec3(17);
      r.colour[k] = tri.vertices[k].vec3(20);
    }
    r.provoking_front = SplitColour{tri.vertices[2].vec3(5), tri.vertices[2].vec3(8)};
    r.provoking_back = SplitColour{tri.vertices[2].vec3(11), tri.vertices[2].vec3(14)};
    r.geometric_normal = glm::cross(r.position[1] - r.position[0], r.position[2] - r.position[0]);
    return r;
  }
  Vec3 fragment(const Varyings<23>& in, const FragmentContext& ctx, const Triangle& tri) const {
    const ShadingContext& context = *u.context;
    const bool back = !ctx.front_facing && context.two_sided;
    const SurfaceTextures& textures = back ? t.textures->back : t.textures->front;
    const Vec2 uv = in.vec2(3);
    const Vec3 texel = diffuse_texel(textures, uv, tri.gradient.footprint(ctx.x, ctx.y, uv));
    if (t.maps) {
      LightVisibility visibility;
      const ShadowTriangle smooth{tri.position, tri.normal};
      if (visibility.compute(context, *t.maps, in.vec3(0), tri.geometric_normal, nullptr, &smooth))
        return modulate(context, relit(tri, in.vec3(0), back, visibility.visible()), texel);
    }
    if (provoking) return modulate(context, ctx.front_facing ? tri.provoking_front : tri.provoking_back, texel);
    return modulate(context, ctx.front_facing ? SplitColour{in.vec3(5), in.vec3(8)} : SplitColour{in.vec3(11), in.vec3(14)},
                    texel);
  }

  // A shadowed pixel: the vertices lit again with its visibilities, interpolated with its barycentrics
  // b_k = ((p_k+1 − p) × (p_k+2 − p))·n/|n|² (the provoking vertex alone for gl flat).
  SplitColour relit(const Triangle& tri, Vec3 p, bool back, std::span<const float> visible) const {
    const ShadingContext& context = *u.context;
    const SurfaceMaterial& m = back ? u.material->back : u.material->front;
    const auto light_vertex = [&](std::size_t k) {
      return shade_split(context, tri.position[k], back ? -tri.normal[k] : tri.normal[k],
                         with_vertex_colour(m, tri.colour[k]), visible);
    };
    if (provoking) return light_vertex(2);
    const Vec3 n = tri.geometric_normal;
    const float area = glm::dot(n, n);
    SplitColour sum;
    for (std::size_t k = 0; k < 3; ++k) {
      const Vec3 a = tri.position[(k + 1) % 3] - p, b = tri.position[(k + 2) % 3] - p;
      const float weight = area > 0.0f ? glm::dot(glm::cross(a, b), n) / area : 1.0f / 3.0f;
      const SplitColour c = light_vertex(k);
      sum.modulated += weight * c.modulated;
      sum.added += weight * c.added;
    }
    return sum;
  }
};

// Flat shading with textures (lambert, phong, blinn-phong): M and A lit once per triangle at its centroid
// with its face normal and its mean vertex colour, the diffuse texel per pixel. Varyings: world position
// 0–2 and uv 3–4; flat: vertex colour 5–7 (read per vertex by the per-primitive stage).
struct TexturedFlatShader {
  static constexpr int varying_count = 8;
  static constexpr int flat_varying_count = 3;
  ObjectUniforms u;
  TextureUniforms t;

  struct Triangle {
    ScreenUvGradient gradient;
    SplitColour colour;
    Vec3 centroid, normal;  // the lit side's normal (flipped on a two-sided back face)
    Vec3 vertex_colour;     // the mean of the three
    bool back;              // lit with the back material
  };

  Vec4 vertex(const VertexInput& in, Varyings<8>& out) const {
    out.set(0, Vec3(u.model * Vec4(in.position, 1.0f)));
    out.set(3, in.uv);
    out.set(5, in.colour);
    return u.model_view_projection * Vec4(in.position, 1.0f);
  }
  Triangle primitive(const PrimitiveInput<8>& tri) const {
    const Vec3 p0 = tri.vertices[0].vec3(0), p1 = tri.vertices[1].vec3(0), p2 = tri.vertices[2].vec3(0);
    Triangle r;
    r.gradient = screen_uv_gradient(tri, 3, t);
    r.centroid = (p0 + p1 + p2) / 3.0f;
    r.back = !tri.front_facing && u.context->two_sided;
    const Vec3 normal = safe_normalize(u.handedness * glm::cross(p1 - p0, p2 - p0));
    r.normal = r.back ? -normal : normal;
    r.vertex_colour = (tri.vertices[0].vec3(5) + tri.vertices[1].vec3(5) + tri.vertices[2].vec3(5)) / 3.0f;
    r.colour = shade_split(*u.context, r.centroid, r.normal,
                           with_vertex_colour(r.back ? u.material->back : u.material->front, r.vertex_colour));
    return r;
  }
  Vec3 fragment(const Varyings<8>& in, const FragmentContext& ctx, const Triangle& tri) const {
    const ShadingContext& context = *u.context;
    const Vec2 uv = in.vec2(3);
    const Vec3 texel =
        diffuse_texel(tri.back ? t.textures->back : t.textures->front, uv, tri.gradient.footprint(ctx.x, ctx.y, uv));
    if (t.maps) {
      LightVisibility visibility;
      if (visibility.compute(context, *t.maps, in.vec3(0), tri.normal, nullptr)) {
        const SurfaceColours colours =
            with_vertex_colour(tri.back ? u.material->back : u.material->front, tri.vertex_colour);
        return modulate(context, shade_split(context, tri.centroid, tri.normal, colours, visibility.visible()), texel);
      }
    }
    return modulate(context, tri.colour, texel);
  }
};

static_assert(RasterShader<TexturedPhongShader> && RasterShader<TexturedGouraudShader> &&
              RasterShader<TexturedFlatShader>);

}  // namespace shadelab
