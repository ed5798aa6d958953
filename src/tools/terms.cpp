// src/tools/terms.cpp — per-term images: edited scenes through the Renderer, geometry through a user
// shader pair (raster) or the ray caster's hits (ray).
#include "shadelab/tools/terms.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "shadelab/core/error.hpp"
#include "shadelab/core/parallel.hpp"
#include "shadelab/core/transform.hpp"
#include "shadelab/raster/pipeline.hpp"
#include "shadelab/ray/world.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/render/renderer.hpp"

namespace shadelab {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

Vec3 unit_or_zero(Vec3 v) {
  const float len = glm::length(v);
  return len > 0.0f && std::isfinite(len) ? v / len : Vec3(0.0f);
}

// ---- lighting terms: the scene edited until one term survives -------------------------------------

// The material colours a term keeps (times `scale`); the others are zeroed.
SurfaceMaterial keep_term(SurfaceMaterial side, TermKind term, float scale) {
  const bool light = term == TermKind::light;
  side.ambient = (term == TermKind::ambient || light) ? side.ambient * scale : Vec3(0.0f);
  side.diffuse = (term == TermKind::diffuse || light) ? side.diffuse * scale : Vec3(0.0f);
  side.specular = (term == TermKind::specular || light) ? side.specular * scale : Vec3(0.0f);
  side.emission = term == TermKind::emission ? side.emission * scale : Vec3(0.0f);
  return side;
}

std::vector<Light> only_light(std::vector<Light> lights, int keep) {
  for (std::size_t i = 0; i < lights.size(); ++i)
    if (static_cast<int>(i) != keep) lights[i].enabled = false;
  return lights;
}

// 2^-16: the clamping models' terms are rendered this much darker, below their clamp, and scaled back.
// A power of two, so every product and sum of the shading is scaled exactly.
constexpr float kBelowClamp = 1.0f / 65536.0f;

void scale_image(Image& image, float s) {
  for (Vec3& p : image.pixels) p *= s;
}

// ---- geometry: a user shader pair in the raster pipeline --------------------------------------------

enum class GeometryChannel { normal, uv, depth };

// Writes one geometry channel as its colour. Varyings: world position (0–2), world normal (3–5),
// uv (6–7), eye depth (8); the per-primitive stage gives the facet's normal for flat shading.
struct GeometryShader {
  static constexpr int varying_count = 9;
  struct Facet {
    Vec3 normal;
  };

  Mat4 model_view_projection;
  Mat4 model;
  Mat3 normal_matrix;
  Vec3 eye, forward;
  float handedness = 1.0f;  // sign det M: the facet normal of a mirrored object keeps pointing outward
  ShadingModel shading = ShadingModel::phong;
  bool provoking_normal = false;  // gl / none flat shading: the last vertex's normal
  bool two_sided = false;
  GeometryChannel channel = GeometryChannel::normal;

  Vec4 vertex(const VertexInput& in, Varyings<9>& out) const {
    const Vec3 world = Vec3(model * Vec4(in.position, 1.0f));
    out.set(0, world);
    out.set(3, normal_matrix * in.normal);
    out.set(6, in.uv);
    out.set(8, glm::dot(world - eye, forward));
    return model_view_projection * Vec4(in.position, 1.0f);
  }

  // The facet normal: the world winding's cross product, which is the model face normal through the
  // normal matrix up to the sign of det M (cross(Ma, Mb) = det M · M^-T · cross(a, b)).
  Facet primitive(const PrimitiveInput<9>& p) const {
    if (provoking_normal) return Facet{unit_or_zero(p.vertices[2].vec3(3))};
    const Vec3 p0 = p.vertices[0].vec3(0), p1 = p.vertices[1].vec3(0), p2 = p.vertices[2].vec3(0);
    return Facet{unit_or_zero(handedness * glm::cross(p1 - p0, p2 - p0))};
  }

  Vec3 fragment(const Varyings<9>& in, const FragmentContext& ctx, const Facet& facet) const {
    switch (channel) {
      case GeometryChannel::normal: {
        const Vec3 n = shading == ShadingModel::flat ? facet.normal : unit_or_zero(in.vec3(3));
        return !ctx.front_facing && two_sided ? -n : n;
      }
      case GeometryChannel::uv: return Vec3(in.vec2(6), 0.0f);
      case GeometryChannel::depth: return Vec3(in[8]);
    }
    return Vec3(0.0f);
  }
};

GeometryBuffers raster_geometry(const Scene& scene, const RenderSettings& settings) {
  GeometryBuffers out;
  out.width = settings.width, out.height = settings.height;
  const float aspect = static_cast<float>(settings.width) / static_cast<float>(settings.height);
  const Mat4 view_projection = scene.camera.projection(aspect) * scene.camera.view();
  const Vec3 forward = unit_or_zero(scene.camera.target - scene.camera.eye);
  DrawOptions options;
  options.cull = settings.cull;
  options.threads = settings.threads;
  const auto draw_channel = [&](GeometryChannel channel) {
    RenderTarget target(settings.width, settings.height, Vec3(0.0f));
    DrawOptions o = options;
    for (const Object& object : scene.objects) {
      const Mesh& mesh = scene.meshes[object.mesh];
      GeometryShader shader{view_projection * object.transform, object.transform, normal_matrix(object.transform),
                            scene.camera.eye, forward,
                            glm::determinant(Mat3(object.transform)) < 0.0f ? -1.0f : 1.0f, settings.shading,
                            is_opengl_model(settings.lighting), settings.two_sided, channel};
      draw(shader, view_of(mesh), target, o);
      o.first_primitive_id += static_cast<std::uint32_t>(mesh.triangle_count());
    }
    return target;
  };
  out.normal = std::move(draw_channel(GeometryChannel::normal).colour);
  out.uv = std::move(draw_channel(GeometryChannel::uv).colour);
  RenderTarget depth = draw_channel(GeometryChannel::depth);
  out.depth.resize(depth.colour.pixels.size());
  for (std::size_t i = 0; i < out.depth.size(); ++i)
    out.depth[i] = depth.depth[i] < 1.0f ? depth.colour.pixels[i].x : kInfinity;  // cleared to 1: nothing drawn
  return out;
}

// ---- geometry: the ray caster's hits ------------------------------------------------------------------

GeometryBuffers ray_geometry(const Scene& scene, const RenderSettings& settings) {
  GeometryBuffers out;
  out.width = settings.width, out.height = settings.height;
  out.normal = Image(settings.width, settings.height);
  out.uv = Image(settings.width, settings.height);
  out.depth.assign(out.normal.pixels.size(), kInfinity);
  const WorldGeometry world = build_world_geometry(scene, settings.threads, settings.accelerator);
  const Camera& camera = scene.camera;
  const Vec3 forward = unit_or_zero(camera.target - camera.eye);
  const bool provoking = is_opengl_model(settings.lighting);
  parallel_for_tiles(settings.width, settings.height, 16, settings.threads, [&](const PixelRect& tile) {
    for (int y = tile.min_y; y <= tile.max_y; ++y)
      for (int x = tile.min_x; x <= tile.max_x; ++x) {
        // Clipped to the near and far planes as the ray caster and the rasterizer clip.
        Ray ray = camera_ray(camera, settings.width, settings.height, static_cast<float>(x) + 0.5f,
                             static_cast<float>(y) + 0.5f);
        const float along = glm::dot(ray.direction, forward);
        if (!(along > 0.0f)) continue;
        ray.t_min = camera.near / along;
        ray.t_max = camera.far / along;
        const TriangleHit hit = world.accelerator.intersect(ray, {settings.cull == CullMode::back});
        if (!hit.found()) continue;
        const std::size_t t = hit.triangle, i = out.normal.index(x, y);
        const Vec3 p = world.position_at(t, hit.barycentric);
        Vec3 n = settings.shading != ShadingModel::flat ? world.normal_at(t, hit.barycentric)
                 : provoking                             ? world.normals[world.vertex(t, 2)]
                                                         : world.flat_normals[t];
        const bool front = glm::dot(world.geometric_normals[t], ray.direction) <= 0.0f;
        if (!front && settings.two_sided) n = -n;
        out.normal.pixels[i] = n;
        out.uv.pixels[i] = Vec3(world.uv_at(t, hit.barycentric), 0.0f);
        out.depth[i] = glm::dot(p - camera.eye, forward);
      }
  });
  return out;
}

}  // namespace

std::vector<Material> materials_keeping(const std::vector<Material>& materials, TermKind term, float scale) {
  std::vector<Material> out = materials;
  for (Material& m : out) {
    m.front = keep_term(m.front, term, scale);
    m.back = keep_term(m.back, term, scale);
  }
  return out;
}


// ---- names -------------------------------------------------------------------------------------------

std::string term_name(const TermRequest& term) {
  switch (term.kind) {
    case TermKind::ambient: return "ambient";
    case TermKind::diffuse: return "diffuse";
    case TermKind::specular: return "specular";
    case TermKind::emission: return "emission";
    case TermKind::light: return fmt::format("light{}", term.light);
    case TermKind::normal: return "normal";
    case TermKind::depth: return "depth";
    case TermKind::uv: return "uv";
  }
  return "?";
}

bool is_geometry_term(TermKind kind) {
  return kind == TermKind::normal || kind == TermKind::depth || kind == TermKind::uv;
}

std::vector<TermRequest> all_terms(const Scene& scene) {
  std::vector<TermRequest> terms{{TermKind::ambient}, {TermKind::diffuse}, {TermKind::specular}, {TermKind::emission}};
  for (std::size_t i = 0; i < scene.lights.size(); ++i) terms.push_back({TermKind::light, static_cast<int>(i)});
  for (TermKind k : {TermKind::normal, TermKind::depth, TermKind::uv}) terms.push_back({k});
  return terms;
}

namespace {

std::optional<int> whole_number(std::string_view s) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

void add_unique(std::vector<TermRequest>& terms, TermRequest t) {
  if (std::find(terms.begin(), terms.end(), t) == terms.end()) terms.push_back(t);
}

void add_light(std::vector<TermRequest>& terms, std::string_view text, const Scene& scene) {
  const std::optional<int> k = whole_number(text);
  if (!k) throw InputError({}, "--aov", fmt::format("'lights={}': expected a light index, a whole number", text));
  if (*k < 0 || *k >= static_cast<int>(scene.lights.size()))
    throw InputError({}, "--aov",
                     scene.lights.empty()
                         ? fmt::format("lights={}: the scene has no lights", *k)
                         : fmt::format("lights={}: the scene has lights 0 to {}", *k, scene.lights.size() - 1));
  add_unique(terms, {TermKind::light, *k});
}

}  // namespace

std::vector<TermRequest> parse_term_list(std::string_view text, const Scene& scene) {
  static constexpr std::pair<std::string_view, TermKind> kNames[] = {
      {"ambient", TermKind::ambient}, {"diffuse", TermKind::diffuse}, {"specular", TermKind::specular},
      {"emission", TermKind::emission}, {"normal", TermKind::normal}, {"depth", TermKind::depth},
      {"uv", TermKind::uv}};
  std::vector<TermRequest> terms;
  bool after_lights = false;  // bare whole numbers after lights=K are more lights
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string_view item = text.substr(start, comma - start);
    start = comma + 1;
    if (item.empty()) throw InputError({}, "--aov", fmt::format("'{}' has an empty name", text));
    if (after_lights && whole_number(item)) {
      add_light(terms, item, scene);
      continue;
    }
    after_lights = false;
    if (item == "lights") {
      for (std::size_t i = 0; i < scene.lights.size(); ++i) add_unique(terms, {TermKind::light, static_cast<int>(i)});
      continue;
    }
    if (item.starts_with("lights=")) {
      add_light(terms, item.substr(7), scene);
      after_lights = true;
      continue;
    }
    const auto* named = std::find_if(std::begin(kNames), std::end(kNames), [&](const auto& n) { return n.first == item; });
    if (named == std::end(kNames))
      throw InputError({}, "--aov",
                       fmt::format("'{}' is not a term; expected ambient, diffuse, specular, emission, normal, depth, uv, "
                                   "lights or lights=K",
                                   item));
    add_unique(terms, {named->second});
  }
  return terms;
}

// ---- geometry ----------------------------------------------------------------------------------------

GeometryBuffers render_geometry_buffers(const Scene& scene, const RenderSettings& settings) {
  validate_settings(settings);
  validate_object_indices(scene);
  return settings.backend == Backend::raster ? raster_geometry(scene, settings) : ray_geometry(scene, settings);
}

Image normalised_depth(const GeometryBuffers& buffers, float& nearest, float& farthest) {
  nearest = kInfinity, farthest = -kInfinity;
  for (float d : buffers.depth)
    if (std::isfinite(d)) nearest = std::min(nearest, d), farthest = std::max(farthest, d);
  Image out(buffers.width, buffers.height, Vec3(1.0f));
  const float range = farthest - nearest;
  for (std::size_t i = 0; i < buffers.depth.size(); ++i) {
    const float d = buffers.depth[i];
    if (std::isfinite(d)) out.pixels[i] = Vec3(range > 0.0f ? (d - nearest) / range : 0.0f);
  }
  return out;
}

// ---- the terms ---------------------------------------------------------------------------------------

std::vector<TermImage> render_terms(const Scene& scene, const RenderSettings& settings,
                                    std::span<const TermRequest> which) {
  validate_settings(settings);
  if (settings.backend == Backend::path)
    throw InputError({}, "--aov",
                     "per-term images need --backend raster or ray: the path tracer's picture is not a sum of local terms");
  for (const TermRequest& t : which)
    if (t.kind == TermKind::light && (t.light < 0 || t.light >= static_cast<int>(scene.lights.size())))
      throw InputError(scene.name, "--aov", fmt::format("the scene has no light {}", t.light));

  Renderer renderer(scene);  // prepared once: completed meshes, textures, world geometry
  const std::vector<Material> materials = renderer.scene().materials;
  const std::vector<Light> lights = renderer.scene().lights;
  RenderSettings s = settings;
  s.background = Vec3(0.0f);
  s.transparent = false;
  const float scale = clamps_colour(settings.lighting) ? kBelowClamp : 1.0f;

  std::vector<TermImage> out;
  std::optional<GeometryBuffers> geometry;
  int lights_alone = -1;  // the light the renderer holds alone, -1 = the scene's own lights
  for (const TermRequest& t : which) {
    TermImage term{term_name(t), {}, is_geometry_term(t.kind), {}};
    if (term.geometry) {
      if (!geometry) geometry = render_geometry_buffers(renderer.scene(), s);
      if (t.kind == TermKind::normal) {
        term.image = geometry->normal;
        for (std::size_t i = 0; i < term.image.pixels.size(); ++i)
          if (std::isfinite(geometry->depth[i])) term.image.pixels[i] = term.image.pixels[i] * 0.5f + 0.5f;
      } else if (t.kind == TermKind::uv) {
        term.image = geometry->uv;
      } else {
        float nearest = 0.0f, farthest = 0.0f;
        term.image = normalised_depth(*geometry, nearest, farthest);
        term.note = std::isfinite(nearest)
                        ? fmt::format("depth: 0 = {:.6g}, 1 = {:.6g} (eye-space distance along the view direction, "
                                      "scene units); 1 also where nothing was hit",
                                      nearest, farthest)
                        : "depth: the camera sees nothing; every pixel is 1 (the far plane)";
      }
      out.push_back(std::move(term));
      continue;
    }
    if (t.kind == TermKind::light && settings.lighting == LightingModel::none) {
      term.image = Image(settings.width, settings.height);  // unlit: no light adds anything
      out.push_back(std::move(term));
      continue;
    }
    const int wanted = t.kind == TermKind::light ? t.light : -1;
    RenderSettings ts = s;
    if (t.kind == TermKind::light) ts.ambient = Vec3(0.0f);  // the global ambient is no light's
    if (wanted != lights_alone) {
      renderer.set_lights(wanted < 0 ? lights : only_light(lights, wanted));
      lights_alone = wanted;
    }
    renderer.set_materials(materials_keeping(materials, t.kind, scale));
    term.image = renderer.render(ts);
    if (scale != 1.0f) scale_image(term.image, 1.0f / scale);
    out.push_back(std::move(term));
  }
  return out;
}

}  // namespace shadelab
