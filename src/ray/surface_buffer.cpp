#include "shadelab/ray/surface_buffer.hpp"

#include "shadelab/core/parallel.hpp"

namespace shadelab {

SurfaceBuffer ray_surface_buffer(const Scene& scene, const RenderSettings& settings, const WorldGeometry& world) {
  SurfaceBuffer out(settings.width, settings.height, !scene.camera.orthographic());
  Vec3 forward = scene.camera.target - scene.camera.eye;
  forward = glm::length(forward) > 0.0f ? glm::normalize(forward) : Vec3(0.0f, 0.0f, -1.0f);
  parallel_for_tiles(settings.width, settings.height, 16, settings.threads, [&](const PixelRect& tile) {
    for (int y = tile.min_y; y <= tile.max_y; ++y)
      for (int x = tile.min_x; x <= tile.max_x; ++x) {
        Ray ray = camera_ray(scene.camera, settings.width, settings.height, static_cast<float>(x) + 0.5f,
                             static_cast<float>(y) + 0.5f);
        // The rasterizer keeps what lies between the near and far planes (eye-space depth t·(d·forward)).
        const float along = glm::dot(ray.direction, forward);
        if (!(along > 0.0f)) continue;
        ray.t_min = scene.camera.near / along;
        ray.t_max = scene.camera.far / along;
        const TriangleHit hit = world.accelerator.intersect(ray, {settings.cull == CullMode::back});
        if (!hit.found()) continue;
        const std::size_t i = out.index(x, y);
        out.depth[i] = glm::dot(world.position_at(hit.triangle, hit.barycentric) - scene.camera.eye, forward);
        out.normal[i] = world.geometric_normals[hit.triangle];
      }
  });
  return out;
}

}  // namespace shadelab
