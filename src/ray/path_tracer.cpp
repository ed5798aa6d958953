// src/ray/path_tracer.cpp — unbiased path tracing with next-event estimation and MIS.
//
// Owns: the path loop, the BRDF (Lambert + normalised Phong; or, with --path-brdf lecture, the local model
// called through shade_side() for the lights), light and emitter sampling, the progressive accumulation.
// Must not touch: the local lighting models (it only calls them), the rasterizer, encoding.
// (The radiometric conventions are stated in path_tracer.hpp.)
#include "shadelab/ray/path_tracer.hpp"

#include <algorithm>
#include <array>
#include <span>
#include <chrono>
#include <vector>

#include "shadelab/core/parallel.hpp"
#include "shadelab/ray/ray_caster.hpp"
#include "shadelab/ray/visibility.hpp"
#include "shadelab/ray/world.hpp"
#include "shadelab/shading/shadow_terminator.hpp"
#include "shadelab/shading/surface.hpp"
#include "sampling.hpp"

namespace shadelab {
namespace {

constexpr int kTileSize = 16;
constexpr int kRouletteDepth = 3;  // Russian roulette from the fourth path vertex on
constexpr int kMaxPassSamples = 8;  // samples per pass, so the time-based callback can come often
constexpr std::size_t kMaxLectureLights = 64;  // lights the lecture BRDF sums (the rest are left out)

float luminance(Vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

// One side of a material as the path tracer reads it.
struct Brdf {
  Vec3 diffuse{0.0f};   // ρd, scaled so that ρd + ρs ≤ 1 per channel
  Vec3 specular{0.0f};  // ρs, likewise
  float shininess = 0.0f;
  Vec3 emission{0.0f};
  float diffuse_probability = 1.0f;  // chance of sampling the diffuse lobe rather than the Phong lobe
  bool scatters = false;
  SurfaceColours local;  // for --path-brdf lecture: the side's ρd, ρs, n as the local model reads them (ρa, Le 0)
};

Brdf make_brdf(const SurfaceColours& m) {
  Brdf b;
  b.diffuse = glm::max(m.diffuse, Vec3(0.0f));
  b.specular = glm::max(m.specular, Vec3(0.0f));
  // Energy conservation: the lobes' albedos are at most ρd and ρs, so ρd + ρs ≤ 1 is enough.
  for (int c = 0; c < 3; ++c) {
    const float sum = b.diffuse[c] + b.specular[c];
    if (sum > 1.0f) {
      b.diffuse[c] /= sum;
      b.specular[c] /= sum;
    }
  }
  b.shininess = glm::max(m.shininess, 0.0f);
  b.emission = m.emission;
  b.local = SurfaceColours{Vec3(0.0f), m.diffuse, m.specular, Vec3(0.0f), m.shininess};
  const float d = b.diffuse.r + b.diffuse.g + b.diffuse.b, s = b.specular.r + b.specular.g + b.specular.b;
  b.scatters = d + s > 0.0f;
  b.diffuse_probability = b.scatters ? d / (d + s) : 1.0f;
  return b;
}

// f(ωo, ωi) = ρd/π + ρs·(n+2)/(2π)·max(ωi·r, 0)^n, with r the mirror direction of ωo about n.
Vec3 evaluate_brdf(const Brdf& b, Vec3 r, Vec3 wi) {
  Vec3 f = b.diffuse * (1.0f / kPi);
  if (b.specular != Vec3(0.0f)) {
    const float cos_alpha = glm::dot(r, wi);
    if (cos_alpha > 0.0f) f += b.specular * ((b.shininess + 2.0f) / (2.0f * kPi) * std::pow(cos_alpha, b.shininess));
  }
  return f;
}

// p(ωi) of the mixture: P(diffuse)·cosθ/π + P(Phong)·(n+1)/(2π)·max(ωi·r, 0)^n.
float brdf_pdf(const Brdf& b, Vec3 n, Vec3 r, Vec3 wi) {
  float pdf = b.diffuse_probability * glm::max(glm::dot(n, wi), 0.0f) / kPi;
  if (b.diffuse_probability < 1.0f) {
    const float cos_alpha = glm::dot(r, wi);
    if (cos_alpha > 0.0f)
      pdf += (1.0f - b.diffuse_probability) * (b.shininess + 1.0f) / (2.0f * kPi) * std::pow(cos_alpha, b.shininess);
  }
  return pdf;
}

struct PathTracer {
  const Scene& scene;
  const RenderSettings& settings;
  const WorldGeometry& world;  // the scene's, built by render_path or prepared once (Renderer)
  std::vector<ShadingLight> lights;
  // --path-brdf lecture: the local model lights with `lights`, without any ambient term (the light
  // paths stand for it) — shade_side() with the shadow rays' visibilities, exactly the ray caster's sum.
  std::vector<ShadingLight> lecture_lights;
  ShadingContext lecture;
  std::vector<Brdf> front, back;  // per material; back = front without two_sided, but without emission
  // Textures (surface.hpp): the albedo ρd (and ρa, unused here) times the diffuse texel and the vertex
  // colour, the shading normal bumped / normal-mapped, at every hit; the mip level from the primary
  // ray's differentials at the first hit, level 0 (bilinear) after a bounce.
  TextureSet textures;
  std::vector<std::uint8_t> textured_object;
  CameraDifferentials differentials;
  // Emissive triangles, chosen with probability ∝ area × luminance of their brighter side.
  std::vector<std::uint32_t> emitters;
  std::vector<float> emitter_cdf;
  std::vector<float> emitter_area_pdf;  // per triangle: P(choose it)/area, 0 if it does not emit

  PathTracer(const Scene& s, const RenderSettings& rs, const WorldGeometry& w)
      : scene(s), settings(rs), world(w), lights(prepare_lights(lights_for_global_illumination(s.lights))),
        textures(load_textures(s)), differentials(camera_differentials(s.camera, rs.width, rs.height)) {
    if (settings.path_brdf == PathBrdf::lecture) {
      lecture_lights = lights;
      for (ShadingLight& l : lecture_lights) l.ambient = Vec3(0.0f);
      lecture = make_shading_context(scene, settings, lecture_lights);
      lecture.global_ambient = Vec3(0.0f);
    }
    for (const Object& o : scene.objects)
      textured_object.push_back(o.mesh < scene.meshes.size() && needs_texturing(textures.of(o.material), scene.meshes[o.mesh]));
    for (const Material& m : scene.materials) {
      front.push_back(make_brdf(colours_of(m.front)));
      back.push_back(make_brdf(colours_of(settings.two_sided ? m.back : m.front)));
      // An area light emits from its front; from its back only with two_sided (the back material's Le).
      if (!settings.two_sided) back.back().emission = Vec3(0.0f);
    }
    emitter_area_pdf.assign(world.triangle_count(), 0.0f);
    double total = 0.0;
    std::vector<double> weights;
    for (std::size_t t = 0; t < world.triangle_count(); ++t) {
      const std::uint32_t m = world.triangle_material[t];
      const float le = glm::max(luminance(front[m].emission), luminance(back[m].emission));
      const float area = world.area(t);
      if (!(le > 0.0f) || !(area > 0.0f)) continue;
      emitters.push_back(static_cast<std::uint32_t>(t));
      weights.push_back(static_cast<double>(le) * area);
      total += weights.back();
    }
    double running = 0.0;
    for (std::size_t i = 0; i < emitters.size(); ++i) {
      running += weights[i];
      emitter_cdf.push_back(static_cast<float>(running / total));
      emitter_area_pdf[emitters[i]] = static_cast<float>(weights[i] / total / world.area(emitters[i]));
    }
    if (!emitter_cdf.empty()) emitter_cdf.back() = 1.0f;
  }

  // Which side of triangle t a ray along `direction` sees: the side's BRDF, as shade() chooses it.
  const Brdf& side_of(std::size_t t, Vec3 direction) const {
    const bool back_face = glm::dot(world.geometric_normals[t], direction) > 0.0f;
    const std::uint32_t m = world.triangle_material[t];
    return back_face ? back[m] : front[m];
  }

  // The textured BRDF (into `out`, emission as `untextured` has it) and shading normal of triangle t at
  // barycentrics b, from the front-side normal n.
  Vec3 textured_surface(std::size_t t, Vec3 b, Vec3 p, Vec3 n, bool primary, Vec3 direction, const Brdf& untextured,
                        Brdf& out) const {
    const std::uint32_t mi = world.triangle_material[t];
    const bool back_side = settings.two_sided && glm::dot(world.geometric_normals[t], direction) > 0.0f;
    const Material& m = scene.materials[mi];
    const MaterialTextures& maps = textures.of(mi);
    SurfaceAttributes a = surface_attributes(world, t, b);
    if (primary) a.footprint = hit_footprint(differentials, world, t, p);
    const TexturedSide side = back_side ? apply_textures(m.back, maps.back, a, n) : apply_textures(m.front, maps.front, a, n);
    out = make_brdf(side.colours);
    out.emission = untextured.emission;
    return side.normal;
  }

  // A path vertex as direct lighting reads it: the point, both normals on the side the path came from,
  // ωo and its mirror direction r about ns, the side's BRDF, the hit's magnitude (for ray offsets), where
  // its shadow rays start, and whether the path bounced before (the lecture BRDF's viewer).
  struct PathVertex {
    Vec3 p, ng, ns, wo, r;
    const Brdf& brdf;
    float magnitude;
    ShadowOrigin origin;
    bool after_bounce;
  };

  // Shadow rays start on the smooth surface of the vertex normals (flat shading: on the facet), so a
  // low-poly model keeps a smooth terminator (shading/shadow_terminator.hpp).
  ShadowOrigin shadow_origin(std::size_t t, Vec3 b, Vec3 p, Vec3 ng) const {
    return settings.shading == ShadingModel::flat ? flat_shadow_origin(p, ng) : smooth_shadow_origin(world, t, b, ng);
  }

  // Next-event estimation at one vertex (pbrt's SampleLd): L += β·Ld, from the point-like lights (the
  // physical BRDF or the lecture BRDF) and from one sampled point on an emissive triangle. Each term is
  // added to `radiance` as it is found, so the sum's order (and a fixed seed's bytes) is the bounce loop's.
  void add_direct_light(const PathVertex& v, Vec3 beta, Vec3& radiance, Rng& rng, std::uint64_t& rays) const {
    if (settings.path_brdf == PathBrdf::lecture)
      radiance += beta * lecture_point_lights(v, rays);
    else
      add_point_lights(v, beta, radiance, rays);
    if (!emitters.empty()) add_emitter_sample(v, beta, radiance, rng, rays);
  }

  // Point-like lights: L += β·f·E·cosθ where unoccluded, with the irradiance at normal incidence
  // E = π·d_l·att·spot (ShadingLight's colours are OpenGL units, E/π).
  void add_point_lights(const PathVertex& v, Vec3 beta, Vec3& radiance, std::uint64_t& rays) const {
    for (const ShadingLight& light : lights) {
      const LightIncidence in = light_incidence(light, v.p);
      if (in.scale == 0.0f) continue;
      const float cos_theta = glm::dot(v.ns, in.to_light);
      if (cos_theta <= 0.0f) continue;
      ++rays;
      if (!unoccluded(world, v.origin, v.magnitude, light)) continue;
      radiance += beta * evaluate_brdf(v.brdf, v.r, in.to_light) * light.diffuse * (kPi * in.scale * cos_theta);
    }
  }

  // The lecture BRDF's point-like lights: Σ v_l·att·spot·(ρd·max(N·L,0)·d_l + ρs·S·s_l), the local model's
  // own terms with the shadow rays' visibilities v_l — shade_side(), exactly the ray caster's sum.
  Vec3 lecture_point_lights(const PathVertex& v, std::uint64_t& rays) const {
    std::array<float, kMaxLectureLights> visibility;
    const std::size_t count = std::min(lights.size(), visibility.size());
    rays += light_visibility(world, v.origin, v.magnitude, v.p, &v.ns, std::span<const ShadingLight>(lights.data(), count),
                             std::span<float>(visibility.data(), count));
    ShadingContext seen = lecture;
    seen.lights = std::span<const ShadingLight>(lecture_lights.data(), count);
    if (v.after_bounce) {  // after a bounce the viewer is where the path came from, along ωo
      seen.eye = v.p + v.wo;
      seen.orthographic = false;
      seen.local_viewer = true;
    }
    return shade_side(seen, v.p, v.ns, v.brdf.local, std::span<const float>(visibility.data(), count));
  }

  // Emissive triangles: one point q on one emitter (chosen ∝ area × luminance), its area pdf turned into
  // solid angle, p_light = P(e)/A·|q − p|²/|cos θ_l|, and L += β·f·Le·cosθ·w/p_light with the power
  // heuristic w against the BRDF sample that could have found the same direction.
  void add_emitter_sample(const PathVertex& v, Vec3 beta, Vec3& radiance, Rng& rng, std::uint64_t& rays) const {
    const float u = rng.next_float();
    const std::size_t i = static_cast<std::size_t>(
        std::upper_bound(emitter_cdf.begin(), emitter_cdf.end(), u) - emitter_cdf.begin());
    const std::uint32_t e = emitters[std::min(i, emitters.size() - 1)];
    const Vec3 b = sample_triangle(rng.next_float(), rng.next_float());
    const Vec3 q = world.position_at(e, b);
    const Vec3 d = q - v.p;
    const float dist2 = glm::dot(d, d);
    if (!(dist2 > 0.0f)) return;
    const Vec3 wi = d / std::sqrt(dist2);
    const Vec3 ng_light = world.geometric_normals[e];
    const float cos_light = std::abs(glm::dot(ng_light, wi));
    const float cos_theta = glm::dot(v.ns, wi);
    const Vec3 le = side_of(e, wi).emission;
    if (!(cos_theta > 0.0f) || behind_surface(v.ng, v.origin.smooth_normal, wi) || !(cos_light > 0.0f) ||
        le == Vec3(0.0f))
      return;
    const float light_pdf = emitter_area_pdf[e] * dist2 / cos_light;
    ++rays;
    if (!unoccluded(world, v.origin, v.magnitude, q, ng_light, hit_magnitude(world, e, q))) return;
    // Below the facet's plane a BRDF sample is absorbed: there emitter sampling is the only strategy.
    const float weight = glm::dot(v.ng, wi) > 0.0f ? power_heuristic(light_pdf, brdf_pdf(v.brdf, v.ns, v.r, wi)) : 1.0f;
    radiance += beta * evaluate_brdf(v.brdf, v.r, wi) * le * (cos_theta * weight / light_pdf);
  }

  // L(ray) by one path, the bounce loop: β the throughput, emission added with MIS weights against
  // emitter NEE, direct light at every vertex (add_direct_light), the BRDF sampled for the next ray.
  Vec3 radiance(Ray ray, Rng& rng, std::uint64_t& rays) const {
    Vec3 radiance(0.0f), beta(1.0f);
    float previous_pdf = 0.0f;  // the BRDF pdf of the direction that brought us here
    for (int depth = 0;; ++depth) {
      ++rays;
      const TriangleHit hit = world.accelerator.intersect(ray);
      if (!hit.found()) {
        if (depth == 0) radiance += settings.background;
        break;
      }
      const std::size_t t = hit.triangle;
      const Vec3 wo = -ray.direction;
      const Brdf* side = &side_of(t, ray.direction);
      const Vec3 p = world.position_at(t, hit.barycentric);
      // Both normals on the side the ray came from (a mirrored object's vertex normals point the
      // other way from its winding's, so orient the shading normal by the geometric one).
      Vec3 ng = world.geometric_normals[t];
      if (glm::dot(ng, wo) < 0.0f) ng = -ng;
      Vec3 ns = settings.shading == ShadingModel::flat ? world.flat_normals[t] : world.normal_at(t, hit.barycentric);
      const bool flip = glm::dot(ns, ng) < 0.0f;
      Brdf textured_brdf;
      if (textured_object[world.triangle_object[t]]) {
        // The side shade() would pick; the perturbed normal is turned around with the unperturbed one.
        ns = textured_surface(t, hit.barycentric, p, ns, depth == 0, ray.direction, *side, textured_brdf);
        side = &textured_brdf;
      }
      if (flip) ns = -ns;
      const Brdf& brdf = *side;

      // Emission: seen by the camera in full; found by a BRDF sample, weighed against emitter NEE.
      if (brdf.emission != Vec3(0.0f)) {
        float weight = 1.0f;
        if (depth > 0) {
          const float cos_light = glm::dot(ng, wo);
          const float light_pdf = emitter_area_pdf[t] * hit.t * hit.t / glm::max(cos_light, 1e-12f);
          weight = power_heuristic(previous_pdf, light_pdf);
        }
        radiance += beta * brdf.emission * weight;
      }
      if (depth >= settings.max_depth || !brdf.scatters) break;

      const Vec3 r = 2.0f * glm::dot(ns, wo) * ns - wo;  // mirror direction of ωo
      const float magnitude = hit_magnitude(world, t, p);
      const PathVertex vertex{p, ng, ns, wo, r, brdf, magnitude, shadow_origin(t, hit.barycentric, p, ng), depth > 0};
      add_direct_light(vertex, beta, radiance, rng, rays);

      // Continue the path by sampling the BRDF mixture.
      const float choose = rng.next_float();
      const float u1 = rng.next_float(), u2 = rng.next_float();
      const Vec3 wi = choose < brdf.diffuse_probability ? Frame(ns).to_world(sample_cosine_hemisphere(u1, u2))
                                                        : Frame(r).to_world(sample_phong_lobe(brdf.shininess, u1, u2));
      const float cos_theta = glm::dot(ns, wi);
      if (cos_theta <= 0.0f || glm::dot(ng, wi) <= 0.0f) break;  // below the surface: absorbed
      const float pdf = brdf_pdf(brdf, ns, r, wi);
      if (!(pdf > 0.0f)) break;
      beta *= evaluate_brdf(brdf, r, wi) * (cos_theta / pdf);
      previous_pdf = pdf;

      // Russian roulette: end weak paths with probability 1 − q and boost the survivors by 1/q.
      if (depth >= kRouletteDepth) {
        const float q = glm::min(max_component(beta), 0.95f);
        if (rng.next_float() >= q) break;
        beta /= q;
      }
      ray = Ray{offset_ray_origin(p, ng, wi, magnitude), wi};
    }
    return radiance;
  }

  // The radiance along `ray` less the emission of the first surface it meets (an area light's direct
  // light): what that surface reflects. A miss gathers nothing (the background is no light).
  Vec3 reflected_radiance(const Ray& ray, Rng& rng, std::uint64_t& rays) const {
    const TriangleHit hit = world.accelerator.intersect(ray);
    if (!hit.found()) return Vec3(0.0f);
    return radiance(ray, rng, rays) - side_of(hit.triangle, ray.direction).emission;
  }
};

}  // namespace

std::vector<Vec3> indirect_irradiance_over_pi(const Scene& scene, const RenderSettings& settings,
                                              const WorldGeometry& world, std::span<const std::uint32_t> triangles,
                                              std::span<const Vec3> barycentrics, int samples) {
  const PathTracer tracer(scene, settings, world);
  std::vector<Vec3> out(triangles.size(), Vec3(0.0f));
  parallel_for(triangles.size(), settings.threads, [&](std::size_t k) {
    const std::size_t t = triangles[k];
    const Vec3 b = barycentrics[k];
    const Vec3 p = world.position_at(t, b), ng = world.geometric_normals[t];
    Vec3 n = world.normal_at(t, b);
    if (glm::dot(n, ng) < 0.0f) n = -n;
    const float magnitude = hit_magnitude(world, t, p);
    std::uint64_t rays = 0;
    DVec3 sum(0.0);
    for (int s = 0; s < samples; ++s) {
      Rng rng(settings.seed, k, static_cast<std::uint64_t>(s));
      const float u1 = rng.next_float(), u2 = rng.next_float();
      const Vec3 wi = Frame(n).to_world(sample_cosine_hemisphere(u1, u2));
      if (glm::dot(ng, wi) <= 0.0f) continue;  // below the facet: no light from there
      const Vec3 l = tracer.reflected_radiance(Ray{offset_ray_origin(p, ng, wi, magnitude), wi}, rng, rays);
      if (is_finite(l)) sum += DVec3(l);
    }
    out[k] = Vec3(sum / static_cast<double>(std::max(samples, 1)));
  });
  return out;
}

PathResult render_path(const Scene& scene, const RenderSettings& settings, const PathProgress& progress,
                       PathProgressOptions options) {
  const auto build_start = std::chrono::steady_clock::now();
  const WorldGeometry world = build_world_geometry(scene, settings.threads, settings.accelerator);
  const double world_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - build_start).count();
  PathResult result = render_path(scene, settings, world, progress, options);
  result.stats.build_seconds += world_seconds;
  return result;
}

PathResult render_path(const Scene& scene, const RenderSettings& settings, const WorldGeometry& world,
                       const PathProgress& progress, PathProgressOptions options) {
  using Clock = std::chrono::steady_clock;
  const auto build_start = Clock::now();
  const PathTracer tracer(scene, settings, world);
  const auto start = Clock::now();

  PathResult result;
  result.stats.build_seconds = std::chrono::duration<double>(start - build_start).count();
  const int width = settings.width, height = settings.height;
  const TileGrid tiles = make_tile_grid(width, height, kTileSize);
  std::vector<DVec3> sum(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), DVec3(0.0));
  // Transparent: the camera rays that hit, per pixel; `sum` then holds only theirs (colour not premultiplied).
  std::vector<std::uint32_t> hits(settings.transparent ? sum.size() : 0, 0);
  std::vector<std::uint64_t> tile_rays(tiles.tile_count(), 0);

  auto average = [&](int samples) {
    Image image(width, height, Vec3(0.0f));
    if (samples == 0) return image;
    for (std::size_t i = 0; i < sum.size(); ++i) image.pixels[i] = Vec3(sum[i] / static_cast<double>(samples));
    if (settings.transparent) {
      image.alpha.resize(sum.size());
      for (std::size_t i = 0; i < sum.size(); ++i) {
        image.alpha[i] = static_cast<float>(hits[i]) / static_cast<float>(samples);
        image.pixels[i] = hits[i] > 0 ? Vec3(sum[i] / static_cast<double>(hits[i])) : settings.background;
      }
    }
    return image;
  };

  const int total = std::max(0, settings.samples_per_pixel);
  const int every = std::max(1, options.every_samples);
  int done = 0, reported = 0;
  auto last_report = Clock::now();
  while (done < total) {
    const int pass = std::min({total - done, kMaxPassSamples, every});
    // Each pixel adds its samples in index order, so the sums do not depend on the thread count.
    parallel_for_tiles(tiles, settings.threads, [&](std::size_t tile, const PixelRect& rect) {
      std::uint64_t rays = 0;
      for (int y = rect.min_y; y <= rect.max_y; ++y)
        for (int x = rect.min_x; x <= rect.max_x; ++x) {
          const std::size_t pixel = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
          for (int s = done; s < done + pass; ++s) {
            Rng rng(settings.seed, pixel, static_cast<std::uint64_t>(s));
            const float jx = rng.next_float(), jy = rng.next_float();
            const Ray ray = camera_ray(scene.camera, width, height, static_cast<float>(x) + jx, static_cast<float>(y) + jy);
            const bool covered = !settings.transparent || tracer.world.accelerator.occluded(ray);
            if (settings.transparent && covered) ++hits[pixel];
            const Vec3 l = tracer.radiance(ray, rng, rays);
            if (is_finite(l) && covered) sum[pixel] += DVec3(l);  // a NaN or infinity would spoil the pixel for good
          }
        }
      tile_rays[tile] += rays;
    });
    done += pass;
    if (progress && done < total) {
      const auto now = Clock::now();
      const bool by_samples = done - reported >= every;
      const bool by_time = options.every_seconds > 0.0 &&
                           std::chrono::duration<double>(now - last_report).count() >= options.every_seconds;
      if (by_samples || by_time) {
        reported = done;
        last_report = now;
        if (!progress(average(done), done)) {
          result.stats.stopped = true;
          break;
        }
      }
    }
  }

  result.stats.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  result.stats.samples_per_pixel = done;
  for (std::uint64_t r : tile_rays) result.stats.rays += r;
  result.stats.samples_per_second =
      result.stats.seconds > 0.0 ? static_cast<double>(done) * static_cast<double>(sum.size()) / result.stats.seconds : 0.0;
  result.image = average(done);
  if (progress && !result.stats.stopped) progress(result.image, done);
  return result;
}

}  // namespace shadelab
