// tests/cli/examples_test.cpp — the example programs, through their real binaries, handle their
// arguments as the shadelab command does: --help prints the usage and exits 0, a mistake is one line
// and exit code 2 with no file written, and the ordinary call writes its picture.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "shadelab/image/io.hpp"
#include "support/support.hpp"

namespace {

namespace fs = std::filesystem;
using shadelab::test::expect_clean_failure;
using shadelab::test::quote;

shadelab::test::CommandResult run_lecture_shader(const std::string& arguments) {
  return shadelab::test::run_program(SHADELAB_LECTURE_SHADER, arguments);
}

TEST(Examples, LectureShaderHelpPrintsTheUsageAndExitsZero) {
  for (const char* flag : {"--help", "-h"}) {
    SCOPED_TRACE(flag);
    const auto r = run_lecture_shader(flag);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("output"), std::string::npos) << r.output;
  }
}

TEST(Examples, LectureShaderMistakesAreOneLineAndExitCodeTwo) {
  const fs::path dir = shadelab::test::output_dir();
  expect_clean_failure(run_lecture_shader("--frobnicate"), "--frobnicate");
  expect_clean_failure(run_lecture_shader(quote((dir / "a.png").string()) + " " + quote((dir / "b.png").string())),
                       "b.png");
  expect_clean_failure(run_lecture_shader(quote((dir / "picture.jpeg").string())), "unsupported image format");
  expect_clean_failure(run_lecture_shader(quote((dir / "missing" / "picture.png").string())), "does not exist");
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(Examples, LectureShaderWritesItsPicture) {
  const fs::path out = shadelab::test::output_dir() / "cel.png";
  const auto r = run_lecture_shader(quote(out.string()));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "wrote " + out.string() + "\n");
  const shadelab::Image image = shadelab::read_image(out.string());
  EXPECT_EQ(image.width, 640);
  EXPECT_EQ(image.height, 480);
}

}  // namespace
