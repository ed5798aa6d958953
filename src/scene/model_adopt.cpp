// src/scene/model_adopt.cpp — a model file's materials and images joining a scene.
#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "shadelab/scene/load.hpp"

namespace shadelab {
namespace {

constexpr std::string_view kEmbedded = "embedded:";

bool is_file(const std::string& p) {
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec);
}

// Returns false when the map names a file that is not there (the map is then cleared).
bool adopt_map(std::string& map, std::size_t image_offset) {
  if (map.empty()) return true;
  if (map.starts_with(kEmbedded)) {
    map = fmt::format("embedded:{}", image_offset + std::stoul(map.substr(kEmbedded.size())));
    return true;
  }
  if (is_file(map)) return true;
  // Files written on Windows often name their textures ".\\bricks.jpg".
  std::string forward = map;
  std::replace(forward.begin(), forward.end(), '\\', '/');
  if (is_file(forward)) {
    map = std::filesystem::path(forward).lexically_normal().string();
    return true;
  }
  return false;
}

}  // namespace

std::uint32_t adopt_model_materials(Scene& scene, ModelData& model, const std::string& path) {
  const auto first = static_cast<std::uint32_t>(scene.materials.size());
  const std::size_t image_offset = scene.images.size();
  for (Image& image : model.embedded_textures) scene.images.push_back(std::move(image));
  for (Material& m : model.materials) {
    for (SurfaceMaterial* side : {&m.front, &m.back}) {
      const std::pair<std::string*, const char*> maps[] = {
          {&side->diffuse_map, "diffuse_map"}, {&side->bump_map, "bump_map"}, {&side->normal_map, "normal_map"}};
      for (auto [map, key] : maps) {
        const std::string written = *map;
        if (adopt_map(*map, image_offset)) continue;
        const std::string warning =
            fmt::format("{}: material \"{}\": {} \"{}\" not found; the map is left out", path, m.name, key, written);
        if (scene.warnings.empty() || scene.warnings.back() != warning) scene.warnings.push_back(warning);
        map->clear();
      }
    }
    scene.materials.push_back(std::move(m));
  }
  return first;
}

}  // namespace shadelab
