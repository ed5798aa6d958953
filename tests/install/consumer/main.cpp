// Renders the built-in Cornell box through the installed library and checks that something is lit.
#include <cstdio>

#include <shadelab/render/render.hpp>
#include <shadelab/scene/load.hpp>

int main() {
  shadelab::Scene scene = shadelab::make_builtin_scene("cornell");
  shadelab::RenderSettings settings = scene.settings;
  settings.width = 32;
  settings.height = 24;
  const shadelab::Image image = shadelab::render(scene, settings);
  float brightest = 0.0f;
  for (const auto& p : image.pixels) brightest = std::max(brightest, shadelab::max_component(p));
  std::printf("consumer: %dx%d, brightest %.3f\n", image.width, image.height, brightest);
  return brightest > 0.0f ? 0 : 1;
}
