// shadelab/tools/overlay.hpp — drawing *where* shading is computed on top of a render.
//
// Overlays are drawn after the render, into its linear image, through the same camera: triangle edges
// (wireframe), the vertices where Gouraud shading lights (dots), the vertex normals (whiskers), the
// lights (markers, and each spot light's cone as its outline), and for one pixel the vectors of the
// lighting equation at the point it sees (N, V, and L, R, H per light, as arrows). Lines are
// anti-aliased: a pixel's coverage is 1 − (its centre's distance to the segment − half the width),
// clamped to [0,1], and the colour is blended over the render by that coverage.
//
// Hidden parts: edges, dots and whiskers are depth-tested against the eye depth the camera ray through
// each pixel centre sees (render_geometry_buffers, terms.hpp); a point of an edge or whisker counts as
// visible when it is no farther than the farthest surface of its 3 × 3 pixel neighbourhood (by a
// relative 10^-3), so edges lying on the surface and silhouettes stay drawn; a vertex, than the surface
// its own pixel sees. Hidden ones are not drawn. Light markers, cones and the pixel's arrows are drawn
// over everything (they are not surfaces).
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "shadelab/image/image.hpp"
#include "shadelab/scene/scene.hpp"

namespace shadelab {

struct OverlayRequest {
  bool wireframe = false;
  bool vertices = false;
  bool normals = false;
  bool lights = false;
  std::optional<std::pair<int, int>> light_vectors;  // the pixel (x, y), row 0 at the top
  bool any() const { return wireframe || vertices || normals || lights || light_vectors.has_value(); }
};

// The --overlay list: wireframe, vertices, normals, lights, light-vectors=X,Y, separated by commas.
// Throws InputError naming --overlay for an unknown name or a pixel that is not two whole numbers.
OverlayRequest parse_overlay_list(std::string_view text);

// Throws InputError when the pixel of light-vectors lies outside a settings.width × settings.height image.
void check_overlay(const OverlayRequest& request, const RenderSettings& settings);

// The colours, linear RGB.
namespace overlay_colour {
inline constexpr Vec3 wireframe{0.0f, 0.85f, 1.0f};   // cyan
inline constexpr Vec3 vertex{1.0f, 0.85f, 0.0f};      // yellow
inline constexpr Vec3 normal{1.0f, 0.25f, 0.85f};     // magenta
inline constexpr Vec3 light{1.0f, 0.45f, 0.0f};       // orange
inline constexpr Vec3 arrow_n{0.3f, 0.55f, 1.0f};     // N blue
inline constexpr Vec3 arrow_v{0.2f, 1.0f, 0.3f};      // V green
inline constexpr Vec3 arrow_l{1.0f, 0.95f, 0.3f};     // L pale yellow
inline constexpr Vec3 arrow_r{1.0f, 0.2f, 0.2f};      // R red
inline constexpr Vec3 arrow_h{0.85f, 0.35f, 1.0f};    // H violet
}  // namespace overlay_colour

// The vectors of the lighting equation at the point the camera ray through the centre of pixel (x, y)
// hits (ray module): N as lighting sees it (terms.hpp's normal), V toward the eye (eye-space +Z under gl
// without the local viewer, and for an orthographic camera), and for each enabled light L toward it,
// R = 2(N·L)N − L and H = normalize(L + V).
struct LightVectors {
  int light = 0;  // index in Scene::lights
  Vec3 to_light{0.0f}, reflected{0.0f}, half{0.0f};
};
struct PixelVectors {
  int x = 0, y = 0;
  Vec3 position{0.0f}, normal{0.0f}, to_eye{0.0f};
  std::vector<LightVectors> lights;
};
// Throws InputError for a pixel outside the image or one that sees no surface.
PixelVectors pixel_vectors(const Scene& scene, const RenderSettings& settings, int x, int y);

// Draws `request` onto `picture` (a render of `scene` with `settings`, any size: the overlay is drawn for
// settings.width × settings.height and must match); returns the pixel's vectors where light-vectors was
// asked for. Throws InputError as pixel_vectors does, before anything is drawn.
std::optional<PixelVectors> draw_overlays(Image& picture, const Scene& scene, const RenderSettings& settings, const OverlayRequest& request);

// The anti-aliased primitives, in window coordinates (pixel (x, y) covers [x, x+1) × [y, y+1)).
void draw_line(Image& image, Vec2 a, Vec2 b, Vec3 colour, float width = 1.0f);
void draw_dot(Image& image, Vec2 centre, Vec3 colour, float radius = 1.5f);

}  // namespace shadelab
