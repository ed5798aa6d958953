// shadelab/scene/settings.hpp — how to render: a scene file's "settings", overridden by the CLI.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shadelab/core/math.hpp"
#include "shadelab/image/encode.hpp"

namespace shadelab {

// `none` is OpenGL with GL_LIGHTING disabled: the material's diffuse colour (times the vertex colour and
// the diffuse texel), unlit and clamped to [0,1]. `toon` and `gooch` are the non-photorealistic models
// (cel shading; Gooch et al. 1998's cool-to-warm tones), formulas in shading/lighting.hpp. `baked` shows
// the light stored in the vertex colours (by `shadelab bake` or the radiosity solver), unlit and
// unclamped: L = c; the materials are not read.
enum class LightingModel { lambert, phong, blinn_phong, gl, none, toon, gooch, baked };

// The models that follow OpenGL to the letter (gl, and none): each lit colour clamped to [0,1], and flat
// shading taking the colour of the provoking (last) vertex.
constexpr bool is_opengl_model(LightingModel m) { return m == LightingModel::gl || m == LightingModel::none; }
constexpr bool clamps_colour(LightingModel m) { return is_opengl_model(m); }
enum class ShadingModel { flat, gouraud, phong };
// radiosity: progressive-refinement radiosity (ray/radiosity.hpp), solved once, rasterised as vertex colours.
enum class Backend { raster, ray, path, radiosity };
enum class CullMode { none, back };
// The path tracer's BRDF: `physical` (Lambert + normalised Phong lobe, energy-conserving) or `lecture`
// (the local lighting model's own terms for the light sources, so that depth 1 is the ray caster's picture).
enum class PathBrdf { physical, lecture };
// What the ray back ends find triangles with: Embree where this build has it (automatic), else the
// project's own BVH; `bvh` is always there.
enum class Accelerator { automatic, embree, bvh };

// Silhouette and crease lines drawn over the picture (render/outline.hpp), from the depth and normal each
// pixel centre sees — the rasterizer's buffers or the ray caster's primary hits, by the same rule.
struct OutlineSettings {
  bool enabled = false;
  int width = 1;              // pixels: each edge pixel grows to a width × width square
  float crease_angle = 40.0f; // degrees: neighbouring normals further apart than this are a crease
  Vec3 colour{0.0f};          // linear RGB (black)
};

struct RenderSettings {
  int width = 800;
  int height = 600;
  LightingModel lighting = LightingModel::blinn_phong;
  ShadingModel shading = ShadingModel::phong;
  Backend backend = Backend::raster;
  Vec3 ambient{0.2f};        // global ambient light, GL_LIGHT_MODEL_AMBIENT
  Vec3 background{0.0f};
  bool local_viewer = false; // GL_LIGHT_MODEL_LOCAL_VIEWER (GL's default); only the gl model reads it
  bool two_sided = false;    // GL_LIGHT_MODEL_TWO_SIDE
  CullMode cull = CullMode::none;
  float exposure = 0.0f;
  // "output": not given, the file decides (srgb for PNG/PPM, linear radiance for PFM/EXR); given, it
  // applies to every format.
  std::optional<OutputEncoding> output;
  int threads = 0;           // 0 = all cores
  Accelerator accelerator = Accelerator::automatic;  // ray and path back ends
  // Shadows (off by default, as in OpenGL): shadow rays in the ray back end, shadow maps in the rasterizer.
  bool shadows = false;
  // The path tracer (backend path).
  int samples_per_pixel = 64;
  std::uint64_t seed = 1;
  int max_depth = 8;         // path vertices after the camera; 1 = direct lighting only
  PathBrdf path_brdf = PathBrdf::physical;
  // The radiosity solver (backend radiosity): the longest patch edge (0 = a 16th of the scene's diagonal)
  // and when to stop shooting (unshot power below this fraction of the emitted power).
  float patch_size = 0.0f;
  float radiosity_threshold = 0.01f;
  // Anti-aliasing (raster and ray): samples per pixel on a regular √N × √N grid, box-filtered; N a
  // perfect square. The path tracer ignores it: its `samples_per_pixel` are jittered inside each pixel.
  int samples = 1;
  // Coverage in Image::alpha: 0 where the camera saw nothing, 1 where it saw the scene, fractions on
  // anti-aliased edges (whose colour is then the covered part's, not premultiplied).
  bool transparent = false;
  // toon: the lit steps of the cosine (1 = a hard terminator) and the rim highlight.
  int toon_bands = 4;
  bool toon_rim = false;
  OutlineSettings outline;
};

// The most toon bands, and the widest outline in pixels, a render accepts.
inline constexpr int kMaxToonBands = 64;
inline constexpr int kMaxOutlineWidth = 64;

// How an image rendered with `settings` is written: its exposure and its output encoding.
inline EncodeSettings encode_settings(const RenderSettings& settings) {
  return EncodeSettings{settings.exposure, settings.output};
}

// The most samples per pixel `samples` may ask for (a 16 × 16 grid).
inline constexpr int kMaxSamples = 256;
// The most pixels a supersampled render may hold at once: 2^24, about 330 MB of colour, coverage and
// depth. Larger requests are refused rather than banded.
inline constexpr long long kMaxSupersampledPixels = 1LL << 24;

// The side of the sample grid for `samples` per pixel: √samples where that is a whole number and
// samples is in 1..kMaxSamples, else 0.
constexpr int supersampling_grid(int samples) {
  for (int side = 1; side * side <= kMaxSamples; ++side)
    if (side * side == samples) return side;
  return 0;
}

// The largest image side a render accepts (absurd sizes are refused, not attempted).
inline constexpr int kMaxImageSide = 16384;

// Names as written in scene files and on the command line ("blinn-phong", "gouraud", ...).
std::string_view to_string(LightingModel m);
std::string_view to_string(ShadingModel m);
std::string_view to_string(Backend b);
std::string_view to_string(CullMode c);
std::string_view to_string(OutputEncoding e);
std::string_view to_string(PathBrdf b);
std::string_view to_string(Accelerator a);
std::optional<LightingModel> parse_lighting_model(std::string_view s);
// Every lighting model's name, in the enum's order (for choices and messages).
std::vector<std::string> lighting_model_names();
std::optional<ShadingModel> parse_shading_model(std::string_view s);
std::optional<Backend> parse_backend(std::string_view s);
std::optional<CullMode> parse_cull_mode(std::string_view s);
std::optional<OutputEncoding> parse_output_encoding(std::string_view s);
std::optional<PathBrdf> parse_path_brdf(std::string_view s);
std::optional<Accelerator> parse_accelerator(std::string_view s);

}  // namespace shadelab
