// src/ray/ray_caster.cpp — the ray back end: primary rays, facing, flat/Gouraud/Phong, shadow rays.
//
// Owns: where the one shading function is called for a ray hit, and the shadow test. Must not touch:
// the lighting models (it only calls shade()/shade_side()), the rasterizer, image encoding.
//
// The rasterizer's rules, restated for rays so that both back ends draw the same picture:
//  * pixel (x, y) is the ray through (x + 0.5, y + 0.5), kept between the near and far planes;
//  * a hit is a back face when the world-space winding's normal points along the ray
//    (dot(ng, d) > 0), which is the clockwise-on-screen rule for a pinhole;
//  * flat: one colour per triangle, lit at the centroid with the face normal; for `gl`, the colour of
//    the provoking (last) vertex, lit there with its normal;
//  * Gouraud: the vertex colours interpolated with the hit's barycentrics — the barycentrics of the
//    3D point, which is what perspective-correct interpolation on screen gives;
//  * Phong: the interpolated, renormalised normal at the interpolated world position;
//  * textures (objects with maps or vertex colours, shading/surface.hpp): the hit's uv, vertex colour and
//    tangent from its barycentrics, the mip level from ray differentials — the derivatives the rasterizer
//    takes analytically at the pixel centre — and the textured raster shaders' split of Gouraud / flat
//    colours into a modulated and an added part.
#include "shadelab/ray/ray_caster.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "shadelab/core/parallel.hpp"
#include "shadelab/core/transform.hpp"
#include "shadelab/shading/surface.hpp"

namespace shadelab {

void mask_lights(std::span<const ShadingLight> lights, std::span<const float> visibility,
                 std::span<ShadingLight> out) {
  for (std::size_t i = 0; i < lights.size(); ++i) {
    out[i] = lights[i];
    if (visibility[i] == 0.0f) out[i].diffuse = out[i].specular = Vec3(0.0f);
  }
}

CameraDifferentials camera_differentials(const Camera& camera, int width, int height) {
  CameraDifferentials c;
  c.orthographic = camera.orthographic();
  c.eye = camera.eye;
  const Mat3 rotation = Mat3(glm::inverse(camera.view()));  // eye -> world
  c.forward = -glm::normalize(rotation[2]);
  const float w = static_cast<float>(width), h = static_cast<float>(height), aspect = w / h;
  if (c.orthographic) {
    c.dx = rotation * Vec3(camera.height * aspect / w, 0.0f, 0.0f);
    c.dy = rotation * Vec3(0.0f, -camera.height / h, 0.0f);
  } else {
    const float tan_half = std::tan(radians(camera.fov_y) * 0.5f);
    c.dx = rotation * Vec3(2.0f * tan_half * aspect / w, 0.0f, 0.0f);
    c.dy = rotation * Vec3(0.0f, -2.0f * tan_half / h, 0.0f);
  }
  return c;
}

TextureFootprint hit_footprint(const CameraDifferentials& camera, const WorldGeometry& world, std::size_t t, Vec3 p) {
  const Vec3 p0 = world.positions[world.vertex(t, 0)];
  const Vec3 e1 = world.positions[world.vertex(t, 1)] - p0, e2 = world.positions[world.vertex(t, 2)] - p0;
  const Vec3 n = glm::cross(e1, e2);
  const float n2 = glm::dot(n, n);
  if (!(n2 > 0.0f)) return {};
  Vec3 dp_dx, dp_dy;
  if (camera.orthographic) {
    const float f_n = glm::dot(camera.forward, n);
    if (!(f_n != 0.0f)) return {};
    dp_dx = camera.dx - (glm::dot(camera.dx, n) / f_n) * camera.forward;
    dp_dy = camera.dy - (glm::dot(camera.dy, n) / f_n) * camera.forward;
  } else {
    const Vec3 to_p = p - camera.eye;
    const float depth = glm::dot(to_p, camera.forward);
    const float d_n = glm::dot(to_p, n);  // τ·(d·n)
    if (!(depth > 0.0f) || !(d_n != 0.0f)) return {};
    // τ·∂d − (τ·∂d·n)/(τ·d·n)·(τ·d), with τ·d = P − eye.
    dp_dx = depth * camera.dx - (depth * glm::dot(camera.dx, n) / d_n) * to_p;
    dp_dy = depth * camera.dy - (depth * glm::dot(camera.dy, n) / d_n) * to_p;
  }
  const Vec3 g1 = glm::cross(e2, n) / n2, g2 = glm::cross(n, e1) / n2;
  const Vec2 uv0 = world.uv(t, 0), du1 = world.uv(t, 1) - uv0, du2 = world.uv(t, 2) - uv0;
  return TextureFootprint{glm::dot(dp_dx, g1) * du1 + glm::dot(dp_dx, g2) * du2,
                          glm::dot(dp_dy, g1) * du1 + glm::dot(dp_dy, g2) * du2};
}

namespace {

constexpr int kTileSize = 16;

// Everything that is the same for every pixel of one render.
struct RayCaster {
  const Scene& scene;
  const RenderSettings& settings;
  const TextureSet& textures;
  const WorldGeometry& world;  // the scene's, built by the caller (render_ray) or prepared once (Renderer)
  std::vector<ShadingLight> lights;
  ShadingContext context;
  Vec3 forward{0.0f, 0.0f, -1.0f};  // the camera's viewing direction, for near/far clipping
  // Gouraud and gl-flat: lit vertex colours, front (and back with two_sided).
  std::vector<Vec3> vertex_front, vertex_back;
  // Flat (not gl): the colour lit at each centroid, front (and back with two_sided).
  std::vector<Vec3> face_front, face_back;
  // Textured objects (maps or vertex colours; surface.hpp): which objects, and for Gouraud / flat the lit
  // colours split into what the diffuse texel modulates and what it does not, per vertex or face.
  std::vector<std::uint8_t> textured_object;
  bool any_textured = false;
  std::vector<SplitColour> vertex_split_front, vertex_split_back, face_split_front, face_split_back;
  CameraDifferentials differentials;

  RayCaster(const Scene& s, const RenderSettings& rs, const TextureSet& ts, const WorldGeometry& w)
      : scene(s), settings(rs), textures(ts), world(w), lights(prepare_lights(s.lights)) {
    context = make_shading_context(scene, settings, lights);
    const Vec3 f = scene.camera.target - scene.camera.eye;
    if (glm::length(f) > 0.0f) forward = glm::normalize(f);
    differentials = camera_differentials(scene.camera, settings.width, settings.height);
    for (const Object& o : scene.objects) {
      const bool t = o.mesh < scene.meshes.size() && needs_texturing(textures.of(o.material), scene.meshes[o.mesh]);
      textured_object.push_back(t ? 1 : 0);
      any_textured |= t;
    }
    if (settings.shading == ShadingModel::gouraud ||
        (settings.shading == ShadingModel::flat && is_opengl_model(settings.lighting)))
      light_vertices();
    else if (settings.shading == ShadingModel::flat)
      light_faces();
  }

  const Material& material_of(std::size_t t) const { return scene.materials[world.triangle_material[t]]; }
  bool textured(std::size_t t) const { return textured_object[world.triangle_object[t]] != 0; }

  // The split colour of vertex v of textured triangle t, lit with its vertex colour (surface.hpp).
  SplitColour vertex_split(const ShadingContext& c, std::size_t t, std::uint32_t v, bool back) const {
    const Material& m = material_of(t);
    const Vec3 colour = world.colors.empty() ? Vec3(1.0f) : world.colors[v];
    if (back) return shade_split(c, world.positions[v], -world.normals[v], with_vertex_colour(m.back, colour));
    return shade_split(c, world.positions[v], world.normals[v], with_vertex_colour(m.front, colour));
  }
  // ... and of textured triangle t, at its centroid with its face normal and mean vertex colour.
  SplitColour face_split(const ShadingContext& c, std::size_t t, bool back) const {
    const Vec3 centroid = (world.positions[world.vertex(t, 0)] + world.positions[world.vertex(t, 1)] +
                           world.positions[world.vertex(t, 2)]) / 3.0f;
    const Vec3 colour = (world.color(t, 0) + world.color(t, 1) + world.color(t, 2)) / 3.0f;
    const Material& m = material_of(t);
    if (back) return shade_split(c, centroid, -world.flat_normals[t], with_vertex_colour(m.back, colour));
    return shade_split(c, centroid, world.flat_normals[t], with_vertex_colour(m.front, colour));
  }

  // The lit colour of vertex v of triangle t (on side front/back) for `c`'s lights.
  Vec3 vertex_colour(const ShadingContext& c, std::size_t t, std::uint32_t v, bool back) const {
    const Material& m = material_of(t);
    if (back) return shade_side(c, world.positions[v], -world.normals[v], m.back);
    return shade_side(c, world.positions[v], world.normals[v], m.front);
  }
  Vec3 centroid(std::size_t t) const {
    return (world.positions[world.vertex(t, 0)] + world.positions[world.vertex(t, 1)] + world.positions[world.vertex(t, 2)]) /
           3.0f;
  }
  Vec3 face_colour(const ShadingContext& c, std::size_t t, bool back) const {
    const Vec3 centroid = this->centroid(t);
    const Material& m = material_of(t);
    if (back) return shade_side(c, centroid, -world.flat_normals[t], m.back);
    return shade_side(c, centroid, world.flat_normals[t], m.front);
  }

  // Once per render, before tracing: every vertex is lit once, whatever the number of pixels it covers.
  // A vertex belongs to one object, so its material is that of any triangle using it.
  void light_vertices() {
    const std::size_t n = world.positions.size();
    std::vector<std::uint32_t> vertex_triangle(n, 0);
    for (std::size_t t = 0; t < world.triangle_count(); ++t)
      for (int k = 0; k < 3; ++k) vertex_triangle[world.vertex(t, k)] = static_cast<std::uint32_t>(t);
    vertex_front.resize(n);
    if (settings.two_sided) vertex_back.resize(n);
    if (any_textured) {
      vertex_split_front.resize(n);
      if (settings.two_sided) vertex_split_back.resize(n);
    }
    constexpr std::size_t chunk = 4096;
    parallel_for((n + chunk - 1) / chunk, settings.threads, [&](std::size_t c) {
      for (std::size_t v = c * chunk; v < std::min(n, (c + 1) * chunk); ++v) {
        const auto vi = static_cast<std::uint32_t>(v);
        const std::size_t t = vertex_triangle[v];
        if (any_textured && t < world.triangle_count() && textured(t)) {
          vertex_split_front[v] = vertex_split(context, t, vi, false);
          if (settings.two_sided) vertex_split_back[v] = vertex_split(context, t, vi, true);
          continue;
        }
        vertex_front[v] = vertex_colour(context, t, vi, false);
        if (settings.two_sided) vertex_back[v] = vertex_colour(context, t, vi, true);
      }
    });
  }

  void light_faces() {
    const std::size_t n = world.triangle_count();
    face_front.resize(n);
    if (settings.two_sided) face_back.resize(n);
    if (any_textured) {
      face_split_front.resize(n);
      if (settings.two_sided) face_split_back.resize(n);
    }
    constexpr std::size_t chunk = 4096;
    parallel_for((n + chunk - 1) / chunk, settings.threads, [&](std::size_t c) {
      for (std::size_t t = c * chunk; t < std::min(n, (c + 1) * chunk); ++t) {
        if (any_textured && textured(t)) {
          face_split_front[t] = face_split(context, t, false);
          if (settings.two_sided) face_split_back[t] = face_split(context, t, true);
          continue;
        }
        face_front[t] = face_colour(context, t, false);
        if (settings.two_sided) face_back[t] = face_colour(context, t, true);
      }
    });
  }

  // Per-tile scratch space, so that no pixel allocates.
  struct Scratch {
    std::vector<float> visibility;
    std::vector<ShadingLight> masked;
    bool hit = false;  // whether the last trace() saw the scene (coverage for a transparent picture)
  };

  // The colour of the pixel that `primary` goes through; `record`, when given, gets the hit (probe_ray).
  Vec3 trace(const Ray& primary, Scratch& scratch, RayPixelRecord* record = nullptr) const {
    scratch.hit = false;
    // The rasterizer keeps what lies between the near and far planes (eye-space depth t·(d·forward)).
    const float along = glm::dot(primary.direction, forward);
    if (!(along > 0.0f)) return settings.background;
    Ray ray = primary;
    ray.t_min = scene.camera.near / along;
    ray.t_max = scene.camera.far / along;
    const TriangleHit hit = world.accelerator.intersect(ray, {settings.cull == CullMode::back});
    if (!hit.found()) return settings.background;
    scratch.hit = true;

    const std::size_t t = hit.triangle;
    const Vec3 b = hit.barycentric;
    const Vec3 ng = world.geometric_normals[t];
    const bool front = glm::dot(ng, ray.direction) <= 0.0f;
    // With two_sided false a back face is lit as the front (OpenGL): only two_sided picks the back side.
    const bool back_side = !front && settings.two_sided;
    const Vec3 p = world.position_at(t, b);
    const bool textured_hit = any_textured && textured(t);
    const Vec3 phong_normal =
        settings.shading == ShadingModel::phong && !textured_hit ? world.normal_at(t, b) : Vec3(0.0f);
    if (record) {
      *record = RayPixelRecord{true, t, b, p, front, back_side, phong_normal, centroid(t), textured_hit, {}, {}, Vec3(0.0f)};
    }
    if (textured_hit) return trace_textured(hit, front, back_side, p, scratch, record);

    // Shadows: which lights reach p. A light behind the Phong normal adds no diffuse or specular
    // anyway, so its shadow ray is skipped.
    const Vec3 lit_normal = back_side ? -phong_normal : phong_normal;
    ShadingContext shadowed;
    const ShadingContext* c = &shadow_context(t, b, p, front, settings.shading == ShadingModel::phong ? &lit_normal : nullptr,
                                              scratch, shadowed);
    const bool recompute = c != &context;  // cached colours assume every light visible

    switch (settings.shading) {
      case ShadingModel::phong:
        return shade(*c, SurfacePoint{p, phong_normal, front}, material_of(t));
      case ShadingModel::gouraud: {
        Vec3 colour(0.0f);
        for (int k = 0; k < 3; ++k) {
          const std::uint32_t v = world.vertex(t, k);
          const Vec3 vc = recompute ? vertex_colour(*c, t, v, back_side)
                                    : (back_side ? vertex_back[v] : vertex_front[v]);
          colour += b[k] * vc;
        }
        return colour;
      }
      case ShadingModel::flat:
        if (is_opengl_model(settings.lighting)) {
          const std::uint32_t v = world.vertex(t, 2);  // the provoking vertex is the last one
          return recompute ? vertex_colour(*c, t, v, back_side) : (back_side ? vertex_back[v] : vertex_front[v]);
        }
        return recompute ? face_colour(*c, t, back_side) : (back_side ? face_back[t] : face_front[t]);
    }
    return settings.background;
  }

  // The context a shadowed hit is lit with: `context` itself where every light reaches p, else one whose
  // occluded lights are masked (in `shadowed`, with scratch's storage). A light behind `lit_normal` (the
  // shading normal on the lit side, when given) adds nothing anyway, so its shadow ray is skipped. Where
  // the vertex normals light the hit (all but flat shading of lambert, phong and blinn-phong), the rays
  // start on their smooth surface (smooth_shadow_origin), so low-poly models keep a smooth terminator.
  const ShadingContext& shadow_context(std::size_t t, Vec3 b, Vec3 p, bool front, const Vec3* lit_normal,
                                       Scratch& scratch, ShadingContext& shadowed) const {
    if (!settings.shadows || lights.empty()) return context;
    const float magnitude = hit_magnitude(world, t, p);
    const Vec3 ng = world.geometric_normals[t];
    const Vec3 viewer_side_normal = front ? ng : -ng;
    const bool smooth = settings.shading != ShadingModel::flat || settings.lighting == LightingModel::gl;
    const ShadowOrigin origin = smooth ? smooth_shadow_origin(world, t, b, viewer_side_normal)
                                       : flat_shadow_origin(p, viewer_side_normal);
    light_visibility(world, origin, magnitude, p, lit_normal, lights, scratch.visibility);
    if (std::find(scratch.visibility.begin(), scratch.visibility.end(), 0.0f) == scratch.visibility.end()) return context;
    mask_lights(lights, scratch.visibility, scratch.masked);
    shadowed = context;
    shadowed.lights = scratch.masked;
    return shadowed;
  }

  // A hit on an object with maps or vertex colours, shaded as the textured raster shaders do.
  Vec3 trace_textured(const TriangleHit& hit, bool front, bool back_side, Vec3 p, Scratch& scratch,
                      RayPixelRecord* record) const {
    const std::size_t t = hit.triangle;
    const Vec3 b = hit.barycentric;
    const MaterialTextures& maps = textures.of(world.triangle_material[t]);
    const Vec2 uv = world.uv_at(t, b);
    const TextureFootprint footprint = hit_footprint(differentials, world, t, p);
    ShadingContext shadowed;
    switch (settings.shading) {
      case ShadingModel::phong: {
        SurfaceAttributes a = surface_attributes(world, t, b);
        a.footprint = footprint;
        const SurfacePoint point{p, world.normal_at(t, b), front};
        const TexturedSide side = resolve_surface(context, point, material_of(t), maps, a);
        if (record) {
          record->normal = point.normal;
          record->textured_side = side;
        }
        const ShadingContext& c = shadow_context(t, b, p, front, &side.normal, scratch, shadowed);
        return shade_side(c, p, side.normal, side.colours);
      }
      case ShadingModel::gouraud: {
        const ShadingContext& c = shadow_context(t, b, p, front, nullptr, scratch, shadowed);
        const bool recompute = &c != &context;
        const Vec3 texel = diffuse_texel(back_side ? maps.back : maps.front, uv, footprint);
        SplitColour sum;
        for (int k = 0; k < 3; ++k) {
          const std::uint32_t v = world.vertex(t, k);
          const SplitColour vc = recompute ? vertex_split(c, t, v, back_side)
                                           : (back_side ? vertex_split_back[v] : vertex_split_front[v]);
          sum.modulated += b[k] * vc.modulated;
          sum.added += b[k] * vc.added;
        }
        return modulate(context, sum, texel);
      }
      case ShadingModel::flat: {
        const ShadingContext& c = shadow_context(t, b, p, front, nullptr, scratch, shadowed);
        const bool recompute = &c != &context;
        const Vec3 texel = diffuse_texel(back_side ? maps.back : maps.front, uv, footprint);
        if (is_opengl_model(settings.lighting)) {
          const std::uint32_t v = world.vertex(t, 2);  // the provoking vertex is the last one
          return modulate(context, recompute ? vertex_split(c, t, v, back_side)
                                             : (back_side ? vertex_split_back[v] : vertex_split_front[v]), texel);
        }
        return modulate(context, recompute ? face_split(c, t, back_side)
                                           : (back_side ? face_split_back[t] : face_split_front[t]), texel);
      }
    }
    return settings.background;
  }
};

}  // namespace

std::vector<RayPixelRecord> probe_ray(const Scene& scene, const RenderSettings& settings, const TextureSet& textures,
                                      const WorldGeometry& world, std::span<const PixelCoord> pixels) {
  const RayCaster caster(scene, settings, textures, world);
  std::vector<RayPixelRecord> records(pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    RayCaster::Scratch scratch{std::vector<float>(caster.lights.size(), 1.0f),
                               std::vector<ShadingLight>(caster.lights.size()), false};
    const Ray ray = camera_ray(scene.camera, settings.width, settings.height, static_cast<float>(pixels[i].x) + 0.5f,
                               static_cast<float>(pixels[i].y) + 0.5f);
    RayPixelRecord& r = records[i];
    r.colour = caster.trace(ray, scratch, &r);
    // The shadow rays' verdicts, as the hit was lit with them (light_visibility).
    if (r.hit && settings.shadows) r.visibility = scratch.visibility;
  }
  return records;
}

Image render_ray(const Scene& scene, const RenderSettings& settings) {
  // Every texture is read before the first ray: a bad file fails the render up front.
  return render_ray(scene, settings, load_textures(scene));
}

Image render_ray(const Scene& scene, const RenderSettings& settings, const TextureSet& textures) {
  return render_ray(scene, settings, textures, build_world_geometry(scene, settings.threads, settings.accelerator));
}

Image render_ray(const Scene& scene, const RenderSettings& settings, const TextureSet& textures,
                 const WorldGeometry& world) {
  const RayCaster caster(scene, settings, textures, world);
  Image image(settings.width, settings.height, settings.background);
  if (settings.transparent) image.alpha.assign(image.pixels.size(), 0.0f);
  parallel_for_tiles(settings.width, settings.height, kTileSize, settings.threads, [&](const PixelRect& tile) {
    RayCaster::Scratch scratch{std::vector<float>(caster.lights.size(), 1.0f),
                               std::vector<ShadingLight>(caster.lights.size()), false};
    for (int y = tile.min_y; y <= tile.max_y; ++y)
      for (int x = tile.min_x; x <= tile.max_x; ++x) {
        const Ray ray = camera_ray(scene.camera, settings.width, settings.height, static_cast<float>(x) + 0.5f,
                                   static_cast<float>(y) + 0.5f);
        image.at(x, y) = caster.trace(ray, scratch);
        if (settings.transparent) image.alpha[image.index(x, y)] = scratch.hit ? 1.0f : 0.0f;
      }
  });
  return image;
}

}  // namespace shadelab
