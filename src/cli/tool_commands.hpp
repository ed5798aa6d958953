// cli/tool_commands.hpp — the commands that help see why: profile, compare (and sheet), diff.
//
// Their arguments are parsed in main.cpp; the work is in profile_command.cpp, compare_command.cpp and
// diff_command.cpp, on top of tools/. Exit codes as commands.hpp: 0, 2 bad input (one line), 1 internal.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"

namespace shadelab::cli {

// `shadelab profile SCENE --row Y | --column X | --line X0,Y0,X1,Y1 -o out.csv|.svg|.png`
struct ProfileCommandOptions {
  std::string scene = "showcase";
  std::string output;
  SettingsOverrides settings;
  std::optional<int> row, column;
  std::vector<int> line;   // X0, Y0, X1, Y1 when given
  bool terms = false;      // also the ambient, diffuse, specular and emission terms
  bool derivative = false; // the first difference in the CSV (the plots always show it)
  bool quiet = false;
};
int profile_command(const ProfileCommandOptions& options);

// `shadelab compare SCENE --lighting a,b --shading a,b --backend a,b --vary SPEC -o sheet.png`
struct CompareOptions {
  std::string scene = "showcase";
  std::string output;
  SettingsOverrides settings;  // --width and --height are one tile's size (default 320 x 240)
  std::vector<std::string> lighting, shading, backend;  // the axes given
  std::vector<std::string> vary;                        // tools/compare.hpp's syntax, one axis each
  // The order the axes were given in: "lighting", "shading", "backend", "vary" (once per --vary). The
  // first makes the rows. Empty: lighting, shading, backend, then the --vary axes.
  std::vector<std::string> axis_order;
  bool quiet = false;
};
int compare_command(const CompareOptions& options);

// `shadelab diff A B [-o diff.png] [--tolerance T] [--json]`
struct DiffOptions {
  std::string a, b;
  std::string output;       // the false-colour picture; none = numbers only
  float tolerance = 0.01f;  // a pixel is over when some channel differs by more (0..1 scale)
  std::optional<float> scale;  // the difference at the top of the false-colour map (default: the largest)
  bool json = false;
  bool quiet = false;
};
int diff_command(const DiffOptions& options);

}  // namespace shadelab::cli
