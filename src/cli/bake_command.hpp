// cli/bake_command.hpp — `shadelab bake SCENE -o baked.ply|.glb` (tools/bake.hpp) and `render --orbit`.
#pragma once

#include <cstddef>
#include <string>

#include "cli/commands.hpp"

namespace shadelab::cli {

struct BakeCommandOptions {
  std::string scene = "showcase";
  std::string output;
  SettingsOverrides settings;  // --lighting, --ambient, --shadows, --threads ...
  float tolerance = 0.02f;
  int max_depth = 4;
  std::size_t max_triangles = 2'000'000;
  bool quiet = false;
  bool indirect = false;
  int indirect_samples = 64;
};
int bake_command(const BakeCommandOptions& options);

// `render --orbit --frames N -o frame.png`: N frames turning the camera about its target (a full turn about
// the up axis, 360/N degrees apart), written frame-0000.png, frame-0001.png, ... from one prepared Renderer;
// to an .apng output, one animated PNG of the N frames at 25 frames a second instead.
int orbit_command(const RenderOptions& options, int frames);

}  // namespace shadelab::cli
