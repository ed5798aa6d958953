// src/render/renderer.cpp — the prepared scene: the per-scene work once, then frames.
//
// Supersampling is done here, once, for every back end that takes one sample per pixel (raster, ray):
// the scene is rendered at s× the width and height, which puts s × s samples on a regular grid inside
// each pixel (at ((i + ½)/s, (j + ½)/s)), and each s × s block is box-filtered down to one pixel. The
// path tracer already jitters its samples_per_pixel inside each pixel, so it ignores `samples`.
#include "shadelab/render/renderer.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <tuple>

#include "shadelab/core/error.hpp"
#include "shadelab/image/outline.hpp"
#include "shadelab/raster/raster.hpp"
#include "shadelab/raster/surface_buffer.hpp"
#include "shadelab/ray/accelerator.hpp"
#include "shadelab/ray/path_tracer.hpp"
#include "shadelab/ray/radiosity.hpp"
#include "shadelab/ray/ray_caster.hpp"
#include "shadelab/ray/surface_buffer.hpp"
#include "shadelab/ray/world.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/shading/texture.hpp"

namespace shadelab {
namespace {

// The side of the sample grid the back end is given: 1 for the path tracer.
int grid_side(const RenderSettings& s) { return s.backend == Backend::path ? 1 : supersampling_grid(s.samples); }

// Box filter of s × s blocks. With coverage, colour is averaged over the covered samples only
// (Σαc / Σα: the edge of a white object on any background stays white, not premultiplied) and
// coverage is averaged over all of them; a block with no coverage keeps the plain average, the
// background.
Image downsample(const Image& big, int s) {
  const int width = big.width / s, height = big.height / s;
  Image out(width, height);
  const bool coverage = big.has_alpha() && big.alpha.size() == big.pixels.size();
  if (coverage) out.alpha.assign(out.pixels.size(), 0.0f);
  const double n = static_cast<double>(s) * s;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      DVec3 plain(0.0), covered(0.0);
      double alpha = 0.0;
      for (int j = 0; j < s; ++j)
        for (int i = 0; i < s; ++i) {
          const std::size_t k = big.index(x * s + i, y * s + j);
          const DVec3 c(big.pixels[k]);
          plain += c;
          if (coverage) {
            alpha += big.alpha[k];
            covered += static_cast<double>(big.alpha[k]) * c;
          }
        }
      const std::size_t o = out.index(x, y);
      out.pixels[o] = Vec3(coverage && alpha > 0.0 ? covered / alpha : plain / n);
      if (coverage) out.alpha[o] = static_cast<float>(alpha / n);
    }
  return out;
}

bool has_normal_map(const Material& m) { return !m.front.normal_map.empty() || !m.back.normal_map.empty(); }

// Per object: whether its material has a normal map and its mesh the uvs to orient one (world.cpp's rule).
std::vector<bool> normal_mapped_objects(const Scene& scene) {
  std::vector<bool> mapped;
  for (const Object& o : scene.objects) {
    const Mesh& mesh = scene.meshes[o.mesh];
    mapped.push_back(has_normal_map(scene.materials[o.material]) && !mesh.uvs.empty() &&
                     mesh.uvs.size() == mesh.positions.size());
  }
  return mapped;
}

auto texture_fields(const SurfaceMaterial& s) { return std::tie(s.diffuse_map, s.bump_map, s.bump_scale, s.normal_map); }

bool same_textures(const std::vector<Material>& a, const std::vector<Material>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (texture_fields(a[i].front) != texture_fields(b[i].front) || texture_fields(a[i].back) != texture_fields(b[i].back))
      return false;
  return true;
}

}  // namespace

struct Renderer::Prepared {
  // The scene the frames draw: `owned`, or for the one-shot render() the caller's own where its meshes
  // need no completion (no copy of a million triangles for one frame).
  Scene owned;
  const Scene* scene = &owned;
  TextureSet textures;
  std::optional<WorldGeometry> world;
  Accelerator world_accelerator = Accelerator::automatic;  // the one `world` was built with (resolved)
  std::optional<ShadowMaps> shadow_maps;
  // The radiosity solution (view-independent: every camera draws the same one) and what it was solved for.
  std::optional<RadiositySolution> radiosity;
  std::pair<float, float> radiosity_key{0.0f, 0.0f};  // patch_size, radiosity_threshold
  PreparationCounts counts;

  // Smooth normals where a mesh has none, tangents where a normal-mapped object's mesh has none: what
  // the back ends would each do per frame, done here once (the same functions, so the same numbers).
  void complete_meshes() {
    std::vector<bool> wants_tangents(scene->meshes.size(), false);
    const std::vector<bool> mapped = normal_mapped_objects(*scene);
    for (std::size_t i = 0; i < scene->objects.size(); ++i)
      if (mapped[i]) wants_tangents[scene->objects[i].mesh] = true;
    const auto incomplete = [&](const Mesh& mesh, std::size_t m) {
      return mesh.normals.size() != mesh.positions.size() || (wants_tangents[m] && mesh.tangents.size() != mesh.positions.size());
    };
    for (std::size_t m = 0; m < scene->meshes.size(); ++m) {
      if (!incomplete(scene->meshes[m], m)) continue;
      Mesh& mesh = editable().meshes[m];  // a borrowed scene is copied before it is changed
      if (mesh.normals.size() != mesh.positions.size()) compute_smooth_normals(mesh);
      if (wants_tangents[m] && mesh.tangents.size() != mesh.positions.size()) compute_tangents(mesh);
    }
    ++counts.mesh_completions;
  }

  // The scene to edit: the caller's borrowed one is copied first.
  Scene& editable() {
    if (scene != &owned) {
      owned = *scene;
      scene = &owned;
    }
    return owned;
  }

  void load() {
    textures = load_textures(*scene);
    ++counts.texture_loads;
  }

  // Built on first use, and again only when a frame asks for another accelerator.
  const WorldGeometry& world_geometry(const RenderSettings& settings) {
    const Accelerator wanted = resolve_accelerator(settings.accelerator);
    if (!world || world_accelerator != wanted) {
      world = build_world_geometry(*scene, settings.threads, wanted);
      world_accelerator = wanted;
      ++counts.world_builds;
    }
    return *world;
  }

  const ShadowMaps& maps(int threads) {
    if (!shadow_maps) {
      shadow_maps = build_scene_shadow_maps(*scene, threads);
      ++counts.shadow_map_builds;
    }
    return *shadow_maps;
  }

  // Solved on first use, again only for another patch size or threshold (or new lights or materials).
  RadiositySolution& radiosity_solution(const RenderSettings& settings, const RadiosityProgress& progress = {},
                                        int every = 0) {
    const std::pair<float, float> key{settings.patch_size, settings.radiosity_threshold};
    if (!radiosity || radiosity_key != key) {
      radiosity = shadelab::solve_radiosity(*scene, settings, world_geometry(settings), progress, every);
      radiosity_key = key;
      ++counts.radiosity_solutions;
    }
    return *radiosity;
  }

  Image render_once(const RenderSettings& settings) {
    if (settings.lighting == LightingModel::baked && settings.backend != Backend::path &&
        settings.backend != Backend::radiosity)
      return render_baked(settings);
    switch (settings.backend) {
      case Backend::raster:
        return render_raster(*scene, settings, textures, settings.shadows ? &maps(settings.threads) : nullptr);
      case Backend::ray: return render_ray(*scene, settings, textures, world_geometry(settings));
      case Backend::path: return render_path(*scene, settings, world_geometry(settings)).image;
      case Backend::radiosity: {
        // The solution drawn as vertex colours: the rasterizer with baked light, from this frame's camera.
        RadiositySolution& solution = radiosity_solution(settings);
        solution.baked.camera = scene->camera;
        RenderSettings draw = settings;
        draw.backend = Backend::raster;
        draw.lighting = LightingModel::baked;
        draw.shading = ShadingModel::gouraud;
        draw.shadows = false;
        return render_raster(solution.baked, draw, TextureSet{});
      }
    }
    return {};
  }

  // The outline pass (image/outline.hpp) over the finished picture, from the back end's own depth and
  // normals at the picture's pixel centres (one sample per pixel, whatever `samples` is).
  void draw_outline(Image& image, const RenderSettings& settings) {
    const SurfaceBuffer surface = settings.backend == Backend::raster
                                      ? raster_surface_buffer(*scene, settings)
                                      : ray_surface_buffer(*scene, settings, world_geometry(settings));
    const OutlineSettings& o = settings.outline;
    draw_lines(image, widen_edges(edge_pixels(surface, o.crease_angle), image.width, image.height, o.width), o.colour);
  }

  // Baked light (LightingModel::baked): every material white (ρd = 1, so L = c, the vertex colour) and
  // without its maps; the scene's own materials are put back after the frame.
  Image render_baked(const RenderSettings& settings) {
    std::vector<Material> white = scene->materials;
    for (Material& m : white)
      for (SurfaceMaterial* side : {&m.front, &m.back}) {
        *side = SurfaceMaterial{};
        side->ambient = side->specular = side->emission = Vec3(0.0f);
        side->diffuse = Vec3(1.0f);
      }
    Scene& drawn = editable();
    std::swap(drawn.materials, white);
    struct PutBack {
      Scene& scene;
      std::vector<Material>& materials;
      ~PutBack() { std::swap(scene.materials, materials); }
    } put_back{drawn, white};
    if (settings.backend == Backend::ray) return render_ray(drawn, settings, TextureSet{}, world_geometry(settings));
    return render_raster(drawn, settings, TextureSet{}, nullptr);
  }
};

Renderer::Renderer(Scene scene) : p_(std::make_unique<Prepared>()) {
  p_->owned = std::move(scene);
  validate_object_indices(p_->owned);  // first: validate_scene counts triangles through them
  validate_scene(p_->owned);
  p_->complete_meshes();
  p_->load();
}

Renderer::Renderer(const Scene* borrowed) : p_(std::make_unique<Prepared>()) {
  p_->scene = borrowed;
  validate_object_indices(*borrowed);
  validate_scene(*borrowed);
  p_->complete_meshes();
  p_->load();
}

Image render(const Scene& scene, const RenderSettings& settings) {
  validate_settings(settings);  // before the preparation: a bad size fails at once
  return Renderer(&scene).render(settings);
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

const Scene& Renderer::scene() const { return *p_->scene; }
const PreparationCounts& Renderer::preparation_counts() const { return p_->counts; }

void Renderer::set_camera(const Camera& camera) { p_->editable().camera = camera; }

void Renderer::set_lights(std::vector<Light> lights) {
  p_->editable().lights = std::move(lights);
  p_->shadow_maps.reset();
  p_->radiosity.reset();
}

void Renderer::set_materials(std::vector<Material> materials) {
  Scene& scene = p_->editable();
  if (materials.size() != scene.materials.size())
    throw InputError(scene.name, "materials",
                     "a prepared scene keeps its " + std::to_string(scene.materials.size()) + " materials; got " +
                         std::to_string(materials.size()));
  const std::vector<bool> mapped_before = normal_mapped_objects(scene);
  const bool reload = !same_textures(scene.materials, materials);
  scene.materials = std::move(materials);
  // World geometry carries tangents only while some object is normal-mapped (world.cpp).
  if (normal_mapped_objects(scene) != mapped_before) {
    p_->complete_meshes();
    p_->world.reset();
  }
  if (reload) p_->load();
  p_->radiosity.reset();
}

void Renderer::prepare(const RenderSettings& settings) {
  validate_settings(settings);
  if (settings.backend == Backend::radiosity) p_->radiosity_solution(settings);
  else if (settings.backend != Backend::raster) p_->world_geometry(settings);
  else if (settings.shadows) p_->maps(settings.threads);
}

const RadiositySolution& Renderer::solve_radiosity(const RenderSettings& settings, const RadiosityProgress& progress,
                                                   int every) {
  validate_settings(settings);
  return p_->radiosity_solution(settings, progress, every);
}

Image Renderer::render(const RenderSettings& settings) {
  validate_settings(settings);
  const int s = grid_side(settings);
  Image image;
  if (s == 1) {
    image = p_->render_once(settings);
  } else {
    RenderSettings big = settings;
    big.width *= s;
    big.height *= s;
    big.samples = 1;
    image = downsample(p_->render_once(big), s);
  }
  if (settings.outline.enabled) p_->draw_outline(image, settings);
  return image;
}

}  // namespace shadelab
