// src/ray/radiosity.cpp — progressive-refinement radiosity over patches of the scene's triangles.
//
// The routine, in order: cut the world triangles into patches; let the lights shoot; shoot from the patch
// of most unshot power until little is left; average the patches into vertex radiance.
#include "shadelab/ray/radiosity.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <unordered_map>

#include <fmt/format.h>

#include "shadelab/core/error.hpp"
#include "shadelab/core/parallel.hpp"
#include "shadelab/ray/accelerator.hpp"
#include "shadelab/ray/visibility.hpp"
#include "shadelab/ray/world.hpp"
#include "shadelab/shading/lighting.hpp"

namespace shadelab {
namespace {

constexpr int kMaxSubdivisions = 8;
constexpr std::size_t kMaxPatches = 1'000'000;
constexpr int kMaxShotsPerPatch = 50;

struct Patch {
  std::uint32_t corner[3]{};
  std::uint32_t triangle = 0;  // the world triangle it lies on (for the shadow rays' offsets)
  Vec3 centroid{0.0f};
  Vec3 normal{0.0f};           // unit geometric normal of the world triangle
  float area = 0.0f;
  Vec3 reflectance{0.0f};      // ρ
  Vec3 emission{0.0f};         // E = π·Le
  float magnitude = 1.0f;      // hit_magnitude at the centroid
};

float channel_sum(Vec3 c) { return c.r + c.g + c.b; }

// The world triangles cut into patches; new vertices are edge midpoints, shared through `midpoints`.
struct Patches {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<Patch> patches;
  std::unordered_map<std::uint64_t, std::uint32_t> midpoints;

  std::uint32_t midpoint(std::uint32_t a, std::uint32_t b) {
    const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
    if (auto it = midpoints.find(key); it != midpoints.end()) return it->second;
    const auto index = static_cast<std::uint32_t>(positions.size());
    positions.push_back(0.5f * (positions[a] + positions[b]));
    const Vec3 n = normals[a] + normals[b];
    normals.push_back(glm::length(n) > 0.0f ? glm::normalize(n) : normals[a]);
    midpoints.emplace(key, index);
    return index;
  }

  void cut(std::uint32_t a, std::uint32_t b, std::uint32_t c, const Patch& parent, float size, int depth) {
    const Vec3 pa = positions[a], pb = positions[b], pc = positions[c];
    const float longest = std::max({glm::length(pb - pa), glm::length(pc - pb), glm::length(pa - pc)});
    if (longest > size && depth < kMaxSubdivisions) {
      const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      cut(a, ab, ca, parent, size, depth + 1);
      cut(ab, b, bc, parent, size, depth + 1);
      cut(ca, bc, c, parent, size, depth + 1);
      cut(ab, bc, ca, parent, size, depth + 1);
      return;
    }
    if (patches.size() >= kMaxPatches)
      throw InputError({}, "patch_size",
                       fmt::format("{} makes more than {} radiosity patches; choose a larger patch size", size, kMaxPatches));
    Patch p = parent;
    p.corner[0] = a;
    p.corner[1] = b;
    p.corner[2] = c;
    p.centroid = (pa + pb + pc) / 3.0f;
    p.area = 0.5f * glm::length(glm::cross(pb - pa, pc - pa));
    patches.push_back(p);
  }
};

Patches make_patches(const Scene& scene, const WorldGeometry& world, float size) {
  Patches out;
  out.positions = world.positions;
  out.normals = world.normals;
  for (std::size_t t = 0; t < world.triangle_count(); ++t) {
    const Material& material = scene.materials[world.triangle_material[t]];
    Patch parent;
    parent.triangle = static_cast<std::uint32_t>(t);
    parent.normal = world.geometric_normals[t];
    const Vec3 colour = world.color_at(t, Vec3(1.0f / 3.0f));
    parent.reflectance = glm::clamp(material.front.diffuse * colour, Vec3(0.0f), Vec3(1.0f));
    parent.emission = kPi * glm::max(material.front.emission, Vec3(0.0f));
    out.cut(world.vertex(t, 0), world.vertex(t, 1), world.vertex(t, 2), parent, size, 0);
  }
  for (Patch& p : out.patches) p.magnitude = hit_magnitude(world, p.triangle, p.centroid);
  return out;
}

// The irradiance each patch receives from the scene's lights, shadow rays included: E = π·d_l·att·spot·max(N·L,0).
void shoot_lights(const Scene& scene, const WorldGeometry& world, const Patches& patches, int threads,
                  std::vector<Vec3>& unshot, std::vector<Vec3>& radiosity, int& rays) {
  const std::vector<ShadingLight> lights = prepare_lights(lights_for_global_illumination(scene.lights));
  if (lights.empty()) return;
  std::vector<int> rays_of(patches.patches.size(), 0);
  parallel_for(patches.patches.size(), threads, [&](std::size_t j) {
    const Patch& p = patches.patches[j];
    if (!(p.area > 0.0f) || channel_sum(p.reflectance) == 0.0f) return;
    Vec3 irradiance(0.0f);
    for (const ShadingLight& light : lights) {
      const LightIncidence in = light_incidence(light, p.centroid);
      const float cosine = glm::dot(p.normal, in.to_light);
      if (in.scale == 0.0f || cosine <= 0.0f) continue;
      ++rays_of[j];
      if (!unoccluded(world, flat_shadow_origin(p.centroid, p.normal), p.magnitude, light)) continue;
      irradiance += kPi * light.diffuse * in.scale * cosine;
    }
    unshot[j] += p.reflectance * irradiance;
    radiosity[j] += p.reflectance * irradiance;
  });
  for (int r : rays_of) rays += r;
}

// One shot of patch i's unshot radiosity to every receiver; returns the visibility rays cast.
long long shoot(const WorldGeometry& world, const Patches& patches, std::size_t i, Vec3 delta, int threads,
                std::vector<Vec3>& unshot, std::vector<Vec3>& radiosity) {
  const Patch& shooter = patches.patches[i];
  const Vec3 a = patches.positions[shooter.corner[0]], b = patches.positions[shooter.corner[1]],
             c = patches.positions[shooter.corner[2]];
  const Vec3 ab = 0.5f * (a + b), bc = 0.5f * (b + c), ca = 0.5f * (c + a);
  // The four midpoint triangles' centroids, for receivers close to the shooter.
  const Vec3 quarters[4] = {(a + ab + ca) / 3.0f, (ab + b + bc) / 3.0f, (ca + bc + c) / 3.0f, (ab + bc + ca) / 3.0f};
  const float near_squared = 4.0f * shooter.area;

  constexpr std::size_t kChunk = 256;
  const std::size_t n = patches.patches.size();
  std::vector<long long> rays_of((n + kChunk - 1) / kChunk, 0);
  parallel_for(rays_of.size(), threads, [&](std::size_t chunk) {
    const std::size_t end = std::min(n, (chunk + 1) * kChunk);
    for (std::size_t j = chunk * kChunk; j < end; ++j) {
      if (j == i) continue;
      const Patch& receiver = patches.patches[j];
      if (!(receiver.area > 0.0f) || channel_sum(receiver.reflectance) == 0.0f) continue;
      const Vec3 d = receiver.centroid - shooter.centroid;
      if (glm::dot(shooter.normal, d) <= 0.0f || glm::dot(receiver.normal, d) >= 0.0f) continue;
      float form_factor = 0.0f;
      const auto visible_part = [&](Vec3 from, float area) {
        const float f = disc_form_factor(from, shooter.normal, area, receiver.centroid, receiver.normal);
        if (f <= 0.0f) return 0.0f;
        ++rays_of[chunk];
        return unoccluded(world, flat_shadow_origin(from, shooter.normal), shooter.magnitude, receiver.centroid,
                          receiver.normal, receiver.magnitude)
                   ? f
                   : 0.0f;
      };
      if (glm::dot(d, d) < near_squared)
        for (const Vec3& q : quarters) form_factor += visible_part(q, 0.25f * shooter.area);
      else
        form_factor = visible_part(shooter.centroid, shooter.area);
      if (form_factor == 0.0f) continue;
      const Vec3 received = receiver.reflectance * delta * form_factor;
      unshot[j] += received;
      radiosity[j] += received;
    }
  });
  long long rays = 0;
  for (long long r : rays_of) rays += r;
  return rays;
}

}  // namespace

// F_ji ≈ A_i·cosθ_i·cosθ_j / (π·r² + A_i)
float disc_form_factor(Vec3 shooter, Vec3 shooter_normal, float shooter_area, Vec3 receiver, Vec3 receiver_normal) {
  const Vec3 d = receiver - shooter;
  const float r2 = glm::dot(d, d);
  if (!(r2 > 0.0f)) return 0.0f;
  const float r = std::sqrt(r2);
  const float cos_shooter = glm::dot(shooter_normal, d) / r;
  const float cos_receiver = -glm::dot(receiver_normal, d) / r;
  if (cos_shooter <= 0.0f || cos_receiver <= 0.0f) return 0.0f;
  return shooter_area * cos_shooter * cos_receiver / (kPi * r2 + shooter_area);
}

float radiosity_patch_size(const Scene& scene, const RenderSettings& settings) {
  if (settings.patch_size > 0.0f) return settings.patch_size;
  const Bounds bounds = scene.bounds();
  const float diagonal = bounds.empty() ? 1.0f : glm::length(bounds.extent());
  return diagonal > 0.0f ? diagonal / 16.0f : 1.0f;
}

RadiositySolution solve_radiosity(const Scene& scene, const RenderSettings& settings, const WorldGeometry& world,
                                  const RadiosityProgress& progress, int every) {
  const auto start = std::chrono::steady_clock::now();
  RadiositySolution out;
  const Patches patches = make_patches(scene, world, radiosity_patch_size(scene, settings));
  const std::size_t n = patches.patches.size();
  std::vector<Vec3> unshot(n), radiosity(n);
  for (std::size_t j = 0; j < n; ++j) unshot[j] = radiosity[j] = patches.patches[j].emission;

  // The lights shoot first, as point sources; what they deliver counts as power brought in.
  shoot_lights(scene, world, patches, settings.threads, unshot, radiosity, out.light_rays);
  const auto unshot_power = [&](std::size_t j) { return channel_sum(unshot[j]) * patches.patches[j].area; };
  for (std::size_t j = 0; j < n; ++j) out.power_in += unshot_power(j);

  // Shoot from the patch of most unshot power until the unshot power is a small part of what came in.
  const long long max_shots = static_cast<long long>(kMaxShotsPerPatch) * static_cast<long long>(n);
  const auto report = [&] {
    double left = 0.0;
    for (std::size_t j = 0; j < n; ++j) left += unshot_power(j);
    out.report.unshot_fraction = out.power_in > 0.0 ? left / out.power_in : 0.0;
    return out.report.unshot_fraction;
  };
  while (report() > settings.radiosity_threshold && out.report.shots < max_shots) {
    std::size_t shooter = 0;
    float most = -1.0f;
    for (std::size_t j = 0; j < n; ++j)
      if (const float p = unshot_power(j); p > most) {
        most = p;
        shooter = j;
      }
    const Vec3 delta = unshot[shooter];
    unshot[shooter] = Vec3(0.0f);
    out.form_factor_rays += shoot(world, patches, shooter, delta, settings.threads, unshot, radiosity);
    ++out.report.shots;
    if (progress && every > 0 && out.report.shots % every == 0) {
      report();
      progress(out.report);
    }
  }
  if (progress) progress(out.report);

  // Vertex radiance: the area-weighted mean of the patches around each vertex, L = B/π.
  std::vector<Vec3> weighted(patches.positions.size(), Vec3(0.0f));
  std::vector<float> weight(patches.positions.size(), 0.0f);
  Mesh mesh;
  mesh.positions = patches.positions;
  mesh.normals = patches.normals;
  mesh.indices.reserve(3 * n);
  for (std::size_t j = 0; j < n; ++j) {
    const Patch& p = patches.patches[j];
    for (std::uint32_t v : p.corner) {
      mesh.indices.push_back(v);
      weighted[v] += p.area * radiosity[j];
      weight[v] += p.area;
    }
    out.patch_area.push_back(p.area);
    out.patch_radiosity.push_back(radiosity[j]);
    out.patch_emission.push_back(p.emission);
  }
  mesh.colors.resize(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.colors.size(); ++v)
    mesh.colors[v] = weight[v] > 0.0f ? weighted[v] / (weight[v] * kPi) : Vec3(0.0f);

  out.baked.name = scene.name;
  out.baked.camera = scene.camera;
  out.baked.settings = scene.settings;
  Material white;
  white.name = "baked";
  white.front.ambient = Vec3(0.0f);
  white.front.diffuse = Vec3(1.0f);
  white.front.specular = Vec3(0.0f);
  white.back = white.front;
  out.baked.materials.push_back(white);
  out.baked.meshes.push_back(std::move(mesh));
  out.baked.objects.push_back(Object{0, 0, Mat4(1.0f)});
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

RadiositySolution solve_radiosity(const Scene& scene, const RenderSettings& settings, const RadiosityProgress& progress,
                                  int every) {
  return solve_radiosity(scene, settings, build_world_geometry(scene, settings.threads, settings.accelerator), progress,
                         every);
}

}  // namespace shadelab
