#include "cli/lecture_scenes.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <system_error>

#include <nlohmann/json.hpp>

namespace shadelab::cli {
namespace fs = std::filesystem;

namespace {

std::optional<fs::path> existing_folder(const fs::path& p) {
  std::error_code ec;
  if (fs::is_directory(p, ec)) return fs::weakly_canonical(p, ec);
  return std::nullopt;
}

// The running binary's folder (Linux: /proc/self/exe), or nothing.
std::optional<fs::path> binary_folder() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return std::nullopt;
  return exe.parent_path();
}

std::string text_of(const nlohmann::json& document, const char* key) {
  const auto it = document.find(key);
  return it != document.end() && it->is_string() ? it->get<std::string>() : std::string();
}

}  // namespace

std::optional<fs::path> scene_library_folder() {
  if (const char* env = std::getenv("SHADELAB_SCENES"); env && *env)
    if (auto f = existing_folder(env)) return f;
  if (auto bin = binary_folder())
    if (auto f = existing_folder(*bin / ".." / "share" / "shadelab" / "scenes")) return f;
#ifdef SHADELAB_SOURCE_SCENES
  if (auto f = existing_folder(SHADELAB_SOURCE_SCENES)) return f;
#endif
  return std::nullopt;
}

std::vector<LibraryScene> library_scenes() {
  std::vector<LibraryScene> out;
  const auto folder = scene_library_folder();
  if (!folder) return out;
  std::error_code ec;
  for (const auto& group : fs::directory_iterator(*folder, ec)) {
    if (!group.is_directory()) continue;
    for (const auto& file : fs::directory_iterator(group.path(), ec)) {
      if (file.path().extension() != ".json") continue;
      LibraryScene scene;
      scene.name = group.path().filename().string() + "/" + file.path().stem().string();
      scene.path = file.path();
      std::ifstream in(file.path());
      const nlohmann::json document = nlohmann::json::parse(in, nullptr, false);
      if (document.is_object()) {
        scene.description = text_of(document, "description");
        scene.command = text_of(document, "command");
      }
      out.push_back(std::move(scene));
    }
  }
  std::sort(out.begin(), out.end(), [](const LibraryScene& a, const LibraryScene& b) { return a.name < b.name; });
  return out;
}

std::string resolve_scene_name(const std::string& name) {
  std::error_code ec;
  if (fs::exists(name, ec)) return name;
  const fs::path p(name);
  if (p.has_extension() || p.is_absolute() || std::distance(p.begin(), p.end()) != 2) return name;
  if (const auto folder = scene_library_folder()) {
    const fs::path file = *folder / (name + ".json");
    if (fs::is_regular_file(file, ec)) return file.string();
  }
  return name;
}

void print_library_scenes() {
  const auto folder = scene_library_folder();
  if (!folder) return;
  const std::vector<LibraryScene> scenes = library_scenes();
  std::printf("\nscene files in %s (render them by name, e.g. shadelab render %s -o picture.png):\n",
              folder->string().c_str(), scenes.empty() ? "lecture/inverse-square" : scenes.front().name.c_str());
  std::size_t width = 0;
  for (const LibraryScene& s : scenes) width = std::max(width, s.name.size());
  for (const LibraryScene& s : scenes) {
    std::printf("%-*s  %s\n", static_cast<int>(width), s.name.c_str(), s.description.c_str());
    if (!s.command.empty()) std::printf("%-*s    $ %s\n", static_cast<int>(width), "", s.command.c_str());
  }
}

}  // namespace shadelab::cli
