// src/tools/overlay.cpp — wireframe, vertices, normals, lights and one pixel's vectors over a render.
#include "shadelab/tools/overlay.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <unordered_set>

#include <fmt/format.h>

#include "shadelab/core/error.hpp"
#include "shadelab/core/transform.hpp"
#include "shadelab/ray/world.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/render/renderer.hpp"
#include "shadelab/shading/lighting.hpp"
#include "shadelab/tools/text.hpp"
#include "shadelab/tools/terms.hpp"

namespace shadelab {
namespace {

Vec3 unit_or_zero(Vec3 v) {
  const float len = glm::length(v);
  return len > 0.0f && std::isfinite(len) ? v / len : Vec3(0.0f);
}

std::optional<int> whole_number(std::string_view s) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

// Blends `colour` over pixel (x, y) by `coverage` ("over"; with coverage in alpha, whose colours are not
// premultiplied, the result's alpha is a + (1 − a)·c and its colour the blend weighted by each part's).
void blend(Image& image, int x, int y, Vec3 colour, float coverage) {
  if (coverage <= 0.0f) return;
  coverage = std::min(coverage, 1.0f);
  Vec3& p = image.at(x, y);
  if (!image.has_alpha()) {
    p += (colour - p) * coverage;
    return;
  }
  float& a = image.alpha[image.index(x, y)];
  const float out = a + (1.0f - a) * coverage;
  p = (p * a * (1.0f - coverage) + colour * coverage) / out;
  a = out;
}

// ---- the camera, from world space to the window ---------------------------------------------------

// A segment after clipping to the near and far planes, in window coordinates, with what perspective-
// correct depth needs: 1/w and depth/w at each end interpolate linearly on screen.
struct ScreenSegment {
  Vec2 a, b;
  float inv_w[2];
  float depth_over_w[2];
  // The eye depth at screen parameter s ∈ [0,1] along a → b.
  float depth_at(float s) const {
    const float iw = inv_w[0] + s * (inv_w[1] - inv_w[0]);
    return (depth_over_w[0] + s * (depth_over_w[1] - depth_over_w[0])) / iw;
  }
};

struct Projector {
  Mat4 view_projection;
  int width, height;
  Vec3 eye, forward;

  Projector(const Camera& camera, int w, int h) : width(w), height(h), eye(camera.eye) {
    view_projection = camera.projection(static_cast<float>(w) / static_cast<float>(h)) * camera.view();
    forward = unit_or_zero(camera.target - camera.eye);
  }

  float depth(Vec3 p) const { return glm::dot(p - eye, forward); }

  Vec2 window(Vec4 clip) const {
    const float x = clip.x / clip.w, y = clip.y / clip.w;
    return Vec2((x + 1.0f) * 0.5f * static_cast<float>(width), (1.0f - y) * 0.5f * static_cast<float>(height));
  }

  // The segment p0 → p1 clipped to −w ≤ z ≤ w (near and far) in clip space; nothing when it lies outside.
  std::optional<ScreenSegment> segment(Vec3 p0, Vec3 p1) const {
    Vec4 c0 = view_projection * Vec4(p0, 1.0f), c1 = view_projection * Vec4(p1, 1.0f);
    float d0 = depth(p0), d1 = depth(p1);
    for (const float sign : {1.0f, -1.0f}) {  // near: z + w ≥ 0; far: w − z ≥ 0
      const float f0 = c0.w + sign * c0.z, f1 = c1.w + sign * c1.z;
      if (f0 < 0.0f && f1 < 0.0f) return std::nullopt;
      if (f0 < 0.0f || f1 < 0.0f) {
        const float t = f0 / (f0 - f1);
        const Vec4 c = c0 + t * (c1 - c0);
        const float d = d0 + t * (d1 - d0);
        if (f0 < 0.0f) c0 = c, d0 = d;
        else c1 = c, d1 = d;
      }
    }
    if (!(c0.w > 0.0f) || !(c1.w > 0.0f)) return std::nullopt;
    return ScreenSegment{window(c0), window(c1), {1.0f / c0.w, 1.0f / c1.w}, {d0 / c0.w, d1 / c1.w}};
  }

  // A point inside the near and far planes: its window position and eye depth.
  std::optional<std::pair<Vec2, float>> point(Vec3 p) const {
    const Vec4 c = view_projection * Vec4(p, 1.0f);
    if (!(c.w > 0.0f) || c.z < -c.w || c.z > c.w) return std::nullopt;
    return std::pair{window(c), depth(p)};
  }
};

// ---- hidden parts ---------------------------------------------------------------------------------------

struct DepthTest {
  const GeometryBuffers& buffers;
  // Visible where no farther than the farthest surface of the (2·reach + 1)² neighbourhood (by 10^-3).
  bool visible(int x, int y, float depth, int reach = 1) const {
    float farthest = 0.0f;
    for (int j = std::max(0, y - reach); j <= std::min(buffers.height - 1, y + reach); ++j)
      for (int i = std::max(0, x - reach); i <= std::min(buffers.width - 1, x + reach); ++i)
        farthest = std::max(farthest, buffers.depth[static_cast<std::size_t>(j) * buffers.width + i]);
    return depth <= farthest * (1.0f + 1e-3f) + 1e-6f;
  }
};

// An anti-aliased segment; with a depth test, each pixel compares the depth of the segment's point nearest
// its centre.
void draw_segment(Image& image, const ScreenSegment& seg, Vec3 colour, float width, const DepthTest* test) {
  const float reach = 0.5f * width + 1.0f;
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min(seg.a.x, seg.b.x) - reach)));
  const int x1 = std::min(image.width - 1, static_cast<int>(std::floor(std::max(seg.a.x, seg.b.x) + reach)));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min(seg.a.y, seg.b.y) - reach)));
  const int y1 = std::min(image.height - 1, static_cast<int>(std::floor(std::max(seg.a.y, seg.b.y) + reach)));
  const glm::dvec2 a(seg.a), ab = glm::dvec2(seg.b) - a;
  const double length2 = glm::dot(ab, ab);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const glm::dvec2 c(x + 0.5, y + 0.5);
      const double s = length2 > 0.0 ? std::clamp(glm::dot(c - a, ab) / length2, 0.0, 1.0) : 0.0;
      const double distance = glm::length(a + s * ab - c);
      const float coverage = std::clamp(static_cast<float>(0.5 * width + 0.5 - distance), 0.0f, 1.0f);
      if (coverage <= 0.0f) continue;
      if (test && !test->visible(x, y, seg.depth_at(static_cast<float>(s)))) continue;
      blend(image, x, y, colour, coverage);
    }
}

void draw_world_segment(Image& image, const Projector& camera, Vec3 p0, Vec3 p1, Vec3 colour, float width,
                        const DepthTest* test) {
  if (const auto seg = camera.segment(p0, p1)) draw_segment(image, *seg, colour, width, test);
}

// An arrow from p along `direction` (unit) of world length `length`, its head drawn on screen, labelled.
void draw_arrow(Image& image, const Projector& camera, Vec3 p, Vec3 direction, float length, Vec3 colour,
                const std::string& label) {
  const auto seg = camera.segment(p, p + length * direction);
  if (!seg) return;
  draw_segment(image, *seg, colour, 1.5f, nullptr);
  const Vec2 along = seg->b - seg->a;
  const float on_screen = glm::length(along);
  if (on_screen < 1e-3f) return;
  const Vec2 back = -along / on_screen, side(-back.y, back.x);
  const float head = std::min(7.0f, 0.4f * on_screen);
  for (const float turn : {1.0f, -1.0f})
    draw_line(image, seg->b, seg->b + head * (0.9f * back + 0.45f * turn * side), colour, 1.5f);
  const Vec2 at = seg->b - 6.0f * back;
  draw_text(image, static_cast<int>(at.x) - 4, static_cast<int>(at.y) - 7, label, 12, colour);
}

// ---- the scene's parts -----------------------------------------------------------------------------------

void draw_wireframe(Image& image, const Scene& scene, const Projector& camera, const DepthTest& test) {
  for (const Object& object : scene.objects) {
    const Mesh& mesh = scene.meshes[object.mesh];
    std::unordered_set<std::uint64_t> drawn;  // each edge once, by its vertex pair
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
      for (int k = 0; k < 3; ++k) {
        std::uint32_t i = mesh.indices[3 * t + k], j = mesh.indices[3 * t + (k + 1) % 3];
        if (i > j) std::swap(i, j);
        if (!drawn.insert((std::uint64_t{i} << 32) | j).second) continue;
        draw_world_segment(image, camera, transform_point(object.transform, mesh.positions[i]),
                           transform_point(object.transform, mesh.positions[j]), overlay_colour::wireframe, 1.0f, &test);
      }
  }
}

// Dots of radius 2.5 pixels, smaller (down to 0.6) on a mesh whose edges are short on the screen, so that
// a fine mesh's dots stay apart: a quarter of its mean projected edge.
void draw_vertices(Image& image, const Scene& scene, const Projector& camera, const DepthTest& test) {
  for (const Object& object : scene.objects) {
    const Mesh& mesh = scene.meshes[object.mesh];
    std::vector<std::optional<std::pair<Vec2, float>>> projected;
    projected.reserve(mesh.positions.size());
    for (const Vec3& position : mesh.positions) projected.push_back(camera.point(transform_point(object.transform, position)));
    double edges = 0.0;
    std::size_t counted = 0;
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
      for (int k = 0; k < 3; ++k) {
        const auto& a = projected[mesh.indices[3 * t + k]];
        const auto& b = projected[mesh.indices[3 * t + (k + 1) % 3]];
        if (a && b) edges += glm::length(a->first - b->first), ++counted;
      }
    const float radius = counted ? std::clamp(static_cast<float>(0.25 * edges / counted), 0.6f, 2.5f) : 2.5f;
    for (const auto& at : projected) {
      if (!at) continue;
      const int x = static_cast<int>(std::floor(at->first.x)), y = static_cast<int>(std::floor(at->first.y));
      if (x < 0 || y < 0 || x >= image.width || y >= image.height || !test.visible(x, y, at->second, 0)) continue;
      draw_dot(image, at->first, overlay_colour::vertex, radius);
    }
  }
}

// Whiskers as long as 0.6 of the mesh's mean edge, at most 4% of the scene's diagonal.
void draw_normals(Image& image, const Scene& scene, const Projector& camera, const DepthTest& test) {
  const float diagonal = glm::length(scene.bounds().extent());
  for (const Object& object : scene.objects) {
    const Mesh& mesh = scene.meshes[object.mesh];
    if (mesh.normals.size() != mesh.positions.size() || mesh.triangle_count() == 0) continue;
    double edges = 0.0;
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
      for (int k = 0; k < 3; ++k)
        edges += glm::length(transform_point(object.transform, mesh.positions[mesh.indices[3 * t + k]]) -
                             transform_point(object.transform, mesh.positions[mesh.indices[3 * t + (k + 1) % 3]]));
    const float length = std::min(0.6f * static_cast<float>(edges / (3.0 * mesh.triangle_count())), 0.04f * diagonal);
    const Mat3 to_world = normal_matrix(object.transform);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      const Vec3 p = transform_point(object.transform, mesh.positions[v]);
      draw_world_segment(image, camera, p, p + length * unit_or_zero(to_world * mesh.normals[v]), overlay_colour::normal,
                         1.0f, &test);
    }
  }
}

// A ring with a cross at each positional light, labelled with its index; a spot light's cone as its base
// circle (at the distance of the scene's centre) and four lines from the apex.
void draw_lights(Image& image, const Scene& scene, const Projector& camera) {
  const Vec3 centre = scene.bounds().center();
  const float diagonal = glm::length(scene.bounds().extent());
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    if (!scene.lights[i].enabled) continue;
    const ShadingLight light = to_shading_light(scene.lights[i]);
    if (light.position.w == 0.0f) continue;  // directional: no position to mark
    const Vec3 p = Vec3(light.position);
    if (const auto at = camera.point(p)) {
      const Vec2 c = at->first;
      for (int k = 0; k < 24; ++k) {
        const float a0 = 2.0f * kPi * k / 24.0f, a1 = 2.0f * kPi * (k + 1) / 24.0f;
        draw_line(image, c + 6.0f * Vec2(std::cos(a0), std::sin(a0)), c + 6.0f * Vec2(std::cos(a1), std::sin(a1)),
                  overlay_colour::light, 1.5f);
      }
      draw_line(image, c - Vec2(4.0f, 0.0f), c + Vec2(4.0f, 0.0f), overlay_colour::light, 1.5f);
      draw_line(image, c - Vec2(0.0f, 4.0f), c + Vec2(0.0f, 4.0f), overlay_colour::light, 1.5f);
      draw_text(image, static_cast<int>(c.x) + 8, static_cast<int>(c.y) - 12, fmt::format("L{}", i), 12,
                 overlay_colour::light);
    }
    if (light.spot_cos_cutoff <= -1.0f) continue;
    const float cutoff = std::acos(std::clamp(light.spot_cos_cutoff, -1.0f, 1.0f));
    if (cutoff >= radians(89.0f)) continue;  // a cone this wide has no base to draw
    const Vec3 axis = light.spot_direction;
    float reach = glm::dot(centre - p, axis);
    if (!(reach > 0.0f)) reach = 0.25f * std::max(diagonal, 1e-3f);
    const float radius = reach * std::tan(cutoff);
    const Vec3 u = unit_or_zero(glm::cross(axis, std::abs(axis.y) < 0.9f ? Vec3(0, 1, 0) : Vec3(1, 0, 0)));
    const Vec3 v = glm::cross(axis, u);
    const auto rim = [&](float a) { return p + reach * axis + radius * (std::cos(a) * u + std::sin(a) * v); };
    for (int k = 0; k < 48; ++k)
      draw_world_segment(image, camera, rim(2.0f * kPi * k / 48.0f), rim(2.0f * kPi * (k + 1) / 48.0f),
                         overlay_colour::light, 1.0f, nullptr);
    for (int k = 0; k < 4; ++k)
      draw_world_segment(image, camera, p, rim(0.5f * kPi * k), overlay_colour::light, 1.0f, nullptr);
  }
}

// N, V, and L, R, H per light from the point pixel (x, y) sees, each 15% of the picture's height at that depth.
void draw_pixel_vectors(Image& image, const Scene& scene, const Projector& camera, const PixelVectors& at) {
  const Camera& c = scene.camera;
  const float view_height =
      c.orthographic() ? c.height : 2.0f * camera.depth(at.position) * std::tan(radians(c.fov_y) * 0.5f);
  const float length = 0.15f * view_height;
  const bool several = at.lights.size() > 1;
  for (const LightVectors& l : at.lights) {
    const std::string i = several ? std::to_string(l.light) : "";
    draw_arrow(image, camera, at.position, l.to_light, length, overlay_colour::arrow_l, "L" + i);
    if (glm::dot(l.reflected, l.reflected) > 0.0f)
      draw_arrow(image, camera, at.position, l.reflected, length, overlay_colour::arrow_r, "R" + i);
    if (glm::dot(l.half, l.half) > 0.0f) draw_arrow(image, camera, at.position, l.half, length, overlay_colour::arrow_h, "H" + i);
  }
  draw_arrow(image, camera, at.position, at.to_eye, length, overlay_colour::arrow_v, "V");
  draw_arrow(image, camera, at.position, at.normal, length, overlay_colour::arrow_n, "N");
  const Vec2 centre(static_cast<float>(at.x) + 0.5f, static_cast<float>(at.y) + 0.5f);
  for (int k = 0; k < 16; ++k) {
    const float a0 = 2.0f * kPi * k / 16.0f, a1 = 2.0f * kPi * (k + 1) / 16.0f;
    draw_line(image, centre + 3.0f * Vec2(std::cos(a0), std::sin(a0)), centre + 3.0f * Vec2(std::cos(a1), std::sin(a1)),
              Vec3(1.0f), 1.0f);
  }
}

}  // namespace

// ---- the public functions ----------------------------------------------------------------------------------

OverlayRequest parse_overlay_list(std::string_view text) {
  OverlayRequest request;
  std::vector<std::string_view> items;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    items.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  for (std::size_t k = 0; k < items.size(); ++k) {
    const std::string_view item = items[k];
    if (item == "wireframe") request.wireframe = true;
    else if (item == "vertices") request.vertices = true;
    else if (item == "normals") request.normals = true;
    else if (item == "lights") request.lights = true;
    else if (item.starts_with("light-vectors=")) {
      const std::optional<int> x = whole_number(item.substr(14));
      const std::optional<int> y = k + 1 < items.size() ? whole_number(items[k + 1]) : std::nullopt;
      if (!x || !y)
        throw InputError({}, "--overlay",
                         fmt::format("'{}' needs a pixel as two whole numbers: light-vectors=X,Y", item));
      request.light_vectors = std::pair{*x, *y};
      ++k;
    } else {
      throw InputError({}, "--overlay",
                       fmt::format("'{}' is not an overlay; expected wireframe, vertices, normals, lights or "
                                   "light-vectors=X,Y",
                                   item));
    }
  }
  return request;
}

void check_overlay(const OverlayRequest& request, const RenderSettings& settings) {
  if (!request.light_vectors) return;
  const auto [x, y] = *request.light_vectors;
  if (x < 0 || y < 0 || x >= settings.width || y >= settings.height)
    throw InputError({}, "--overlay",
                     fmt::format("light-vectors={},{} is outside the {}x{} image (x 0 to {}, y 0 to {})", x, y,
                                 settings.width, settings.height, settings.width - 1, settings.height - 1));
}

PixelVectors pixel_vectors(const Scene& scene, const RenderSettings& settings, int x, int y) {
  check_overlay(OverlayRequest{.light_vectors = std::pair{x, y}}, settings);
  validate_object_indices(scene);
  const WorldGeometry world = build_world_geometry(scene, settings.threads, settings.accelerator);
  const Camera& camera = scene.camera;
  const Vec3 forward = unit_or_zero(camera.target - camera.eye);
  Ray ray = camera_ray(camera, settings.width, settings.height, static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
  const float along = glm::dot(ray.direction, forward);
  TriangleHit hit;
  if (along > 0.0f) {
    ray.t_min = camera.near / along;
    ray.t_max = camera.far / along;
    hit = world.accelerator.intersect(ray, {settings.cull == CullMode::back});
  }
  if (!hit.found())
    throw InputError({}, "--overlay", fmt::format("light-vectors={},{}: that pixel sees no surface (only the background)", x, y));

  const std::size_t t = hit.triangle;
  PixelVectors out;
  out.x = x, out.y = y;
  out.position = world.position_at(t, hit.barycentric);
  out.normal = settings.shading != ShadingModel::flat ? world.normal_at(t, hit.barycentric)
               : is_opengl_model(settings.lighting)   ? world.normals[world.vertex(t, 2)]
                                                      : world.flat_normals[t];
  if (glm::dot(world.geometric_normals[t], ray.direction) > 0.0f && settings.two_sided) out.normal = -out.normal;
  const std::vector<ShadingLight> lights = prepare_lights(scene.lights);
  const ShadingContext context = make_shading_context(scene, settings, lights);
  const bool infinite_viewer = context.orthographic || (settings.lighting == LightingModel::gl && !context.local_viewer);
  out.to_eye = infinite_viewer ? context.infinite_view : unit_or_zero(context.eye - out.position);
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    if (!scene.lights[i].enabled) continue;
    const Vec3 l = light_incidence(to_shading_light(scene.lights[i]), out.position).to_light;
    const Vec3 n = out.normal;
    out.lights.push_back({static_cast<int>(i), l, unit_or_zero(2.0f * glm::dot(n, l) * n - l), half_vector(l, out.to_eye)});
  }
  return out;
}

std::optional<PixelVectors> draw_overlays(Image& picture, const Scene& scene, const RenderSettings& settings,
                                          const OverlayRequest& request) {
  if (!request.any()) return std::nullopt;
  check_overlay(request, settings);
  const Renderer prepared(scene);  // smooth normals where a mesh has none: what the renders lit with
  const Scene& s = prepared.scene();
  const Projector camera(s.camera, settings.width, settings.height);
  RenderSettings one_sample = settings;
  one_sample.samples = 1;
  const bool tested = request.wireframe || request.vertices || request.normals;
  const GeometryBuffers buffers = tested ? render_geometry_buffers(s, one_sample) : GeometryBuffers{};
  const DepthTest test{buffers};
  // The pixel's vectors first, so that a pixel that sees nothing fails before anything is drawn.
  std::optional<PixelVectors> at;
  if (request.light_vectors) at = pixel_vectors(s, settings, request.light_vectors->first, request.light_vectors->second);
  if (request.wireframe) draw_wireframe(picture, s, camera, test);
  if (request.normals) draw_normals(picture, s, camera, test);
  if (request.vertices) draw_vertices(picture, s, camera, test);
  if (request.lights) draw_lights(picture, s, camera);
  if (at) draw_pixel_vectors(picture, s, camera, *at);
  return at;
}

void draw_line(Image& image, Vec2 a, Vec2 b, Vec3 colour, float width) {
  draw_segment(image, ScreenSegment{a, b, {1.0f, 1.0f}, {0.0f, 0.0f}}, colour, width, nullptr);
}

void draw_dot(Image& image, Vec2 centre, Vec3 colour, float radius) {
  const int x0 = std::max(0, static_cast<int>(std::floor(centre.x - radius - 1.0f)));
  const int x1 = std::min(image.width - 1, static_cast<int>(std::floor(centre.x + radius + 1.0f)));
  const int y0 = std::max(0, static_cast<int>(std::floor(centre.y - radius - 1.0f)));
  const int y1 = std::min(image.height - 1, static_cast<int>(std::floor(centre.y + radius + 1.0f)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const float distance = glm::length(Vec2(x + 0.5f, y + 0.5f) - centre);
      blend(image, x, y, colour, std::clamp(radius + 0.5f - distance, 0.0f, 1.0f));
    }
}

}  // namespace shadelab
