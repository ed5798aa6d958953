// Test helpers: output folders, running the real shadelab binary, golden-image comparison.
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "shadelab/image/compare.hpp"
#include "shadelab/image/image.hpp"

namespace shadelab::test {

// A fresh, empty folder under the build tree's test output, named after the running test.
std::filesystem::path output_dir();

// A path in tests/data.
std::filesystem::path data_path(const std::string& relative);

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};
// Runs the shadelab binary with `arguments` (a shell-quoted string), capturing its output.
CommandResult run_shadelab(const std::string& arguments);
// Runs any program the project builds the same way.
CommandResult run_program(const std::string& binary, const std::string& arguments);
// A failed command as a user must see it: exit code 2, exactly one line of output, and that line
// mentions `needle` (a flag, a file, a JSON path).
void expect_clean_failure(const CommandResult& result, const std::string& needle);
// Quotes a path or argument for the shell.
std::string quote(const std::string& s);

// Golden-image comparison (Filament's imagediff idea): a pixel fails when any channel differs by more
// than `tolerance` (in 8-bit steps, on the sRGB-encoded image), and the test fails when more than
// `max_failing_fraction` of the pixels fail. On failure the actual image and a diff image are written
// beside the test output, and the message names them. With SHADELAB_UPDATE_GOLDEN=1 in the
// environment, the reference is (re)written instead, on purpose.
struct GoldenTolerance {
  int channel_steps = 2;
  double max_failing_fraction = 0.001;
};
::testing::AssertionResult matches_golden(const Image& linear_actual, const std::string& golden_name,
                                          GoldenTolerance tolerance = {});

}  // namespace shadelab::test
