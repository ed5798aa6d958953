#include "cli/bake_command.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "shadelab/core/error.hpp"
#include "shadelab/core/transform.hpp"
#include "shadelab/image/io.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/render/renderer.hpp"
#include "shadelab/scene/load.hpp"
#include "shadelab/tools/bake.hpp"

namespace shadelab::cli {

int bake_command(const BakeCommandOptions& options) {
  std::string extension = std::filesystem::path(options.output).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension != ".ply" && extension != ".glb")
    throw InputError(options.output, "-o", "a bake is written as .ply or .glb; got '" + extension + "'");
  const auto start = std::chrono::steady_clock::now();
  Scene scene = load_any(options.scene);
  validate_object_indices(scene);
  validate_scene(scene);
  RenderSettings settings = scene.settings;
  apply_overrides(options.settings, settings);
  if (settings.lighting == LightingModel::baked)
    throw InputError({}, "--lighting", "a bake lights with a lighting model (lambert, phong, blinn-phong, gl); 'baked' has nothing to bake");
  BakeOptions bake;
  bake.shadows = settings.shadows;
  bake.tolerance = options.tolerance;
  bake.max_depth = options.max_depth;
  bake.max_triangles = options.max_triangles;
  bake.indirect = options.indirect;
  bake.indirect_samples = options.indirect_samples;
  const BakeResult result = bake_lighting(scene, settings, bake);
  write_baked_mesh(options.output, result.mesh);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!options.quiet)
    std::printf("shadelab: baked %s (%s lighting%s, %zu triangles in, %zu out, %zu cut, %zu vertices, %.2f s)\n",
                std::filesystem::absolute(options.output).string().c_str(), std::string(to_string(settings.lighting)).c_str(),
                bake.shadows ? (bake.indirect ? ", shadows, indirect" : ", shadows") : (bake.indirect ? ", indirect" : ""), result.input_triangles, result.mesh.triangle_count(), result.triangles_cut,
                result.mesh.vertex_count(), seconds);
  return 0;
}

namespace {

// frame.png -> frame-0007.png
std::string numbered(const std::string& output, int frame) {
  const std::filesystem::path path(output);
  return (path.parent_path() / fmt::format("{}-{:04d}{}", path.stem().string(), frame, path.extension().string())).string();
}

}  // namespace

// The eye turned about the up axis through the target: P' = T + R(θ, up)·(P − T), θ = 360°·frame/N.
int orbit_command(const RenderOptions& options, int frames) {
  std::string extension = std::filesystem::path(options.output).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const bool animated = extension == ".apng";
  if (!animated) image_format_for(options.output);  // a bad extension fails before any work
  constexpr int kFrameMilliseconds = 40;  // 25 frames a second
  const auto start = std::chrono::steady_clock::now();
  Scene scene = load_viewed_scene(options.scene, options.view, options.settings);
  validate_scene(scene);
  RenderSettings settings = scene.settings;
  apply_overrides(options.settings, settings);
  Renderer renderer(std::move(scene));
  const Camera first = renderer.scene().camera;
  renderer.prepare(settings);
  const double prepared = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto frames_start = std::chrono::steady_clock::now();
  std::vector<std::string> animation;  // the frames' PNG files, for an .apng
  for (int frame = 0; frame < frames; ++frame) {
    Camera camera = first;
    const Mat4 turn = rotate(360.0f * static_cast<float>(frame) / static_cast<float>(frames), first.up);
    camera.eye = first.target + Vec3(turn * Vec4(first.eye - first.target, 0.0f));
    renderer.set_camera(camera);
    const Image image = renderer.render(settings);
    if (animated) animation.push_back(png_bytes(image, encode_settings(settings)));
    else write_image(numbered(options.output, frame), image, encode_settings(settings));
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - frames_start).count();
  if (animated) {
    write_animated_png(options.output, animation, kFrameMilliseconds);
    if (!options.quiet)
      std::printf("shadelab: wrote %s (%d frames of %dx%d, %s lighting, %s, prepared in %.2f s, %.1f frames/s)\n",
                  std::filesystem::absolute(options.output).string().c_str(), frames, settings.width, settings.height,
                  std::string(to_string(settings.lighting)).c_str(), std::string(to_string(settings.backend)).c_str(),
                  prepared, frames / seconds);
    return 0;
  }
  if (!options.quiet)
    std::printf("shadelab: wrote %d frames %s ... %s (%dx%d, %s lighting, %s, prepared in %.2f s, %.1f frames/s)\n", frames,
                numbered(options.output, 0).c_str(), numbered(options.output, frames - 1).c_str(), settings.width,
                settings.height, std::string(to_string(settings.lighting)).c_str(),
                std::string(to_string(settings.backend)).c_str(), prepared, frames / seconds);
  return 0;
}

}  // namespace shadelab::cli
