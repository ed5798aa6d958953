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
//  * Phong: the interpolated, renormalised normal at the interpolated world position.
#include "shadelab/ray/ray_caster.hpp"

#include <algorithm>
#include <vector>

#include "shadelab/core/parallel.hpp"

namespace shadelab {

bool light_visible(const WorldGeometry& world, Vec3 p, Vec3 ng, float magnitude, const ShadingLight& light) {
  const Vec3 to_light = light.position.w == 0.0f ? Vec3(light.position) : Vec3(light.position) - p;
  // A light behind the surface, seen from this side, is blocked by the surface itself: an opaque
  // wall shadows its far side (without this, the offset would push the origin through the wall).
  if (glm::dot(ng, to_light) < 0.0f) return false;
  Ray shadow;
  shadow.origin = offset_ray_origin(p, ng, ng, magnitude);
  if (light.position.w == 0.0f) {
    shadow.direction = to_light;
  } else {
    const Vec3 d = Vec3(light.position) - shadow.origin;
    const float distance = glm::length(d);
    if (!(distance > 0.0f)) return true;
    shadow.direction = d / distance;
    shadow.t_max = distance;
  }
  return !world.bvh.occluded(shadow);
}

void mask_lights(std::span<const ShadingLight> lights, std::span<const std::uint8_t> visible,
                 std::span<ShadingLight> out) {
  for (std::size_t i = 0; i < lights.size(); ++i) {
    out[i] = lights[i];
    if (!visible[i]) out[i].diffuse = out[i].specular = Vec3(0.0f);
  }
}

namespace {

constexpr int kTileSize = 16;

// Everything that is the same for every pixel of one render.
struct RayCaster {
  const Scene& scene;
  const RenderSettings& settings;
  WorldGeometry world;
  std::vector<ShadingLight> lights;
  ShadingContext context;
  Vec3 forward{0.0f, 0.0f, -1.0f};  // the camera's viewing direction, for near/far clipping
  // Gouraud and gl-flat: lit vertex colours, front (and back with two_sided).
  std::vector<Vec3> vertex_front, vertex_back;
  // Flat (not gl): the colour lit at each centroid, front (and back with two_sided).
  std::vector<Vec3> face_front, face_back;

  RayCaster(const Scene& s, const RenderSettings& rs)
      : scene(s), settings(rs), world(build_world_geometry(s, rs.threads)), lights(prepare_lights(s.lights)) {
    context = make_shading_context(scene, settings, lights);
    const Vec3 f = scene.camera.target - scene.camera.eye;
    if (glm::length(f) > 0.0f) forward = glm::normalize(f);
    if (settings.shading == ShadingModel::gouraud ||
        (settings.shading == ShadingModel::flat && settings.lighting == LightingModel::gl))
      light_vertices();
    else if (settings.shading == ShadingModel::flat)
      light_faces();
  }

  const Material& material_of(std::size_t t) const { return scene.materials[world.triangle_material[t]]; }

  // The lit colour of vertex v of triangle t (on side front/back) for `c`'s lights.
  Vec3 vertex_colour(const ShadingContext& c, std::size_t t, std::uint32_t v, bool back) const {
    const Material& m = material_of(t);
    if (back) return shade_side(c, world.positions[v], -world.normals[v], m.back);
    return shade_side(c, world.positions[v], world.normals[v], m.front);
  }
  Vec3 face_colour(const ShadingContext& c, std::size_t t, bool back) const {
    const Vec3 centroid = (world.positions[world.vertex(t, 0)] + world.positions[world.vertex(t, 1)] +
                           world.positions[world.vertex(t, 2)]) / 3.0f;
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
    constexpr std::size_t chunk = 4096;
    parallel_for((n + chunk - 1) / chunk, settings.threads, [&](std::size_t c) {
      for (std::size_t v = c * chunk; v < std::min(n, (c + 1) * chunk); ++v) {
        const auto vi = static_cast<std::uint32_t>(v);
        vertex_front[v] = vertex_colour(context, vertex_triangle[v], vi, false);
        if (settings.two_sided) vertex_back[v] = vertex_colour(context, vertex_triangle[v], vi, true);
      }
    });
  }

  void light_faces() {
    const std::size_t n = world.triangle_count();
    face_front.resize(n);
    if (settings.two_sided) face_back.resize(n);
    constexpr std::size_t chunk = 4096;
    parallel_for((n + chunk - 1) / chunk, settings.threads, [&](std::size_t c) {
      for (std::size_t t = c * chunk; t < std::min(n, (c + 1) * chunk); ++t) {
        face_front[t] = face_colour(context, t, false);
        if (settings.two_sided) face_back[t] = face_colour(context, t, true);
      }
    });
  }

  // Per-tile scratch space, so that no pixel allocates.
  struct Scratch {
    std::vector<std::uint8_t> visible;
    std::vector<ShadingLight> masked;
  };

  Vec3 trace(const Ray& primary, Scratch& scratch) const {
    // The rasterizer keeps what lies between the near and far planes (eye-space depth t·(d·forward)).
    const float along = glm::dot(primary.direction, forward);
    if (!(along > 0.0f)) return settings.background;
    Ray ray = primary;
    ray.t_min = scene.camera.near / along;
    ray.t_max = scene.camera.far / along;
    const TriangleHit hit = world.bvh.intersect(ray, {settings.cull == CullMode::back});
    if (!hit.found()) return settings.background;

    const std::size_t t = hit.triangle;
    const Vec3 b = hit.barycentric;
    const Vec3 ng = world.geometric_normals[t];
    const bool front = glm::dot(ng, ray.direction) <= 0.0f;
    // With two_sided false a back face is lit as the front (OpenGL): only two_sided picks the back side.
    const bool back_side = !front && settings.two_sided;
    const Vec3 p = world.position_at(t, b);
    const Vec3 phong_normal = settings.shading == ShadingModel::phong ? world.normal_at(t, b) : Vec3(0.0f);

    // Shadows: which lights reach p. A light behind the Phong normal adds no diffuse or specular
    // anyway, so its shadow ray is skipped.
    const ShadingContext* c = &context;
    ShadingContext shadowed = context;
    if (settings.shadows && !lights.empty()) {
      bool any_occluded = false;
      const float magnitude = hit_magnitude(world, t, p);
      const Vec3 viewer_side_normal = front ? ng : -ng;
      const Vec3 lit_normal = back_side ? -phong_normal : phong_normal;
      for (std::size_t i = 0; i < lights.size(); ++i) {
        scratch.visible[i] = 1;
        const LightIncidence in = light_incidence(lights[i], p);
        if (in.scale == 0.0f) continue;
        if (settings.shading == ShadingModel::phong && glm::dot(lit_normal, in.to_light) <= 0.0f) continue;
        if (!light_visible(world, p, viewer_side_normal, magnitude, lights[i])) {
          scratch.visible[i] = 0;
          any_occluded = true;
        }
      }
      if (any_occluded) {
        mask_lights(lights, scratch.visible, scratch.masked);
        shadowed.lights = scratch.masked;
        c = &shadowed;
      }
    }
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
        if (settings.lighting == LightingModel::gl) {
          const std::uint32_t v = world.vertex(t, 2);  // the provoking vertex is the last one
          return recompute ? vertex_colour(*c, t, v, back_side) : (back_side ? vertex_back[v] : vertex_front[v]);
        }
        return recompute ? face_colour(*c, t, back_side) : (back_side ? face_back[t] : face_front[t]);
    }
    return settings.background;
  }
};

}  // namespace

Image render_ray(const Scene& scene, const RenderSettings& settings) {
  const RayCaster caster(scene, settings);
  Image image(settings.width, settings.height, settings.background);
  const int tiles_x = (settings.width + kTileSize - 1) / kTileSize;
  const int tiles_y = (settings.height + kTileSize - 1) / kTileSize;
  parallel_for(static_cast<std::size_t>(tiles_x) * static_cast<std::size_t>(tiles_y), settings.threads,
               [&](std::size_t tile) {
                 RayCaster::Scratch scratch{std::vector<std::uint8_t>(caster.lights.size(), 1),
                                            std::vector<ShadingLight>(caster.lights.size())};
                 const int x0 = static_cast<int>(tile % static_cast<std::size_t>(tiles_x)) * kTileSize;
                 const int y0 = static_cast<int>(tile / static_cast<std::size_t>(tiles_x)) * kTileSize;
                 for (int y = y0; y < std::min(y0 + kTileSize, settings.height); ++y)
                   for (int x = x0; x < std::min(x0 + kTileSize, settings.width); ++x) {
                     const Ray ray = camera_ray(scene.camera, settings.width, settings.height,
                                                static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
                     image.at(x, y) = caster.trace(ray, scratch);
                   }
               });
  return image;
}

}  // namespace shadelab
