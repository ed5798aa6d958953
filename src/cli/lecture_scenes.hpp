// cli/lecture_scenes.hpp — the scene library beside the built-ins: scene files under a scenes/ folder
// (scenes/lecture/inverse-square.json is `lecture/inverse-square`), each with its one-line
// "description" and the "command" that shows it.
//
// The folder is the first of these that exists: $SHADELAB_SCENES; the installed data folder beside the
// binary (BIN/../share/shadelab/scenes, where `cmake --install` puts it); the source tree's scenes/
// (compiled in, so the build tree finds it).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::cli {

struct LibraryScene {
  std::string name;         // "lecture/inverse-square"
  std::string description;  // the file's "description"
  std::string command;      // the file's "command"
  std::filesystem::path path;
};

std::optional<std::filesystem::path> scene_library_folder();
// Every scene file of the library, sorted by name (empty without a library folder).
std::vector<LibraryScene> library_scenes();
// `name` itself where it is a file (or not of the form GROUP/NAME), else the library's GROUP/NAME.json
// where there is one.
std::string resolve_scene_name(const std::string& name);
// `shadelab scenes`' second part: the library's folder, then each scene's name and description with its
// command on the line below.
void print_library_scenes();

}  // namespace shadelab::cli
