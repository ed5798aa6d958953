// Output safety through the real binary: no leftovers even when killed, EFBIG under `ulimit -f` as one
// line, long names, and outputs that must not be written (a device, an input of the run).
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <sstream>
#include <thread>

#include "shadelab/image/io.hpp"
#include "support/support.hpp"

namespace {

namespace fs = std::filesystem;
using shadelab::test::expect_clean_failure;
using shadelab::test::quote;
using shadelab::test::run_shadelab;

// Every name in `dir` but the ones listed.
std::vector<std::string> other_files(const fs::path& dir, std::initializer_list<std::string> expected) {
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (std::find(expected.begin(), expected.end(), name) == expected.end()) found.push_back(name);
  }
  return found;
}

TEST(OutputSafety, AFileSizeLimitIsOneLineAndLeavesNothing) {
  const fs::path dir = shadelab::test::output_dir();
  // 2 MB of PFM against a 100 KB limit: without SIGXFSZ ignored the process would be killed.
  const auto r = shadelab::test::run_program(
      "/bin/sh", "-c " + quote("ulimit -f 100; exec " + quote(SHADELAB_BINARY) + " render showcase --width 640 --height 480 -o " +
                               quote((dir / "big.pfm").string())));
  expect_clean_failure(r, "size limit");
  EXPECT_EQ(other_files(dir, {}), std::vector<std::string>{});
}

TEST(OutputSafety, ANameAsLongAsTheFileSystemAllowsIsWritten) {
  const fs::path dir = shadelab::test::output_dir();
  const std::string name = std::string(251, 'n') + ".png";  // 255 bytes, NAME_MAX
  const auto r = run_shadelab("render showcase --width 16 --height 12 -q -o " + quote((dir / name).string()));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(dir / name));
  EXPECT_EQ(other_files(dir, {name}), std::vector<std::string>{});
}

TEST(OutputSafety, ADeviceAtTheOutputPathIsNeverReplaced) {
  const fs::path dir = shadelab::test::output_dir();
  fs::create_symlink("/dev/null", dir / "null.png");
  expect_clean_failure(run_shadelab("render showcase --width 16 --height 12 -o " + quote((dir / "null.png").string())),
                       "is not a regular file (a device)");
  EXPECT_TRUE(fs::is_symlink(dir / "null.png"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  expect_clean_failure(run_shadelab("render showcase --width 16 --height 12 -o " + quote(dir.string() + "/.png")), ".png");
}

TEST(OutputSafety, AnInputOfTheRunIsNeverTheOutput) {
  const fs::path dir = shadelab::test::output_dir();
  ASSERT_EQ(run_shadelab("render showcase --width 8 --height 8 -q -o " + quote((dir / "tex.png").string())).exit_code, 0);
  std::ofstream(dir / "scene.json") << R"({"materials": {"m": {"diffuse_map": "tex.png"}},
      "objects": [{"primitive": "plane", "material": "m", "transform": {"rotate": [90, 1, 0, 0]}}]})";
  const auto before = fs::file_size(dir / "tex.png");
  fs::create_symlink(dir / "tex.png", dir / "link.png");
  expect_clean_failure(run_shadelab("render " + quote((dir / "scene.json").string()) + " -o " + quote((dir / "link.png").string())),
                       "is one of this render's inputs");
  EXPECT_EQ(fs::file_size(dir / "tex.png"), before);
  expect_clean_failure(
      run_shadelab("render " + quote((dir / "scene.json").string()) + " -o " + quote((dir / "." / "tex.png").string())),
      "is one of this render's inputs");
}

TEST(OutputSafety, SigtermDuringAProgressiveRenderLeavesAWholePictureAndNoTemporaryFile) {
  const fs::path dir = shadelab::test::output_dir();
  const fs::path out = dir / "path.pfm";
  const std::string command = quote(SHADELAB_BINARY) + " render cornell --backend path --spp 100000 --width 96 --height 96 -q -o " +
                              quote(out.string()) + " >/dev/null 2>&1 & pid=$!; " +
                              "for i in $(seq 100); do [ -f " + quote(out.string()) + " ] && break; sleep 0.05; done; " +
                              "sleep 0.3; kill -TERM $pid; wait $pid; echo status=$?";
  const auto r = shadelab::test::run_program("/bin/sh", "-c " + quote(command));
  EXPECT_NE(r.output.find("status=143"), std::string::npos) << r.output;  // 128 + SIGTERM: ended by the signal
  ASSERT_TRUE(fs::is_regular_file(out)) << r.output;
  EXPECT_EQ(other_files(dir, {"path.pfm"}), std::vector<std::string>{});
  const shadelab::Image picture = shadelab::read_image(out.string());  // whole: the last complete write
  EXPECT_EQ(picture.width, 96);
  EXPECT_EQ(picture.height, 96);
}

}  // namespace

namespace {

TEST(MachineLimits, ThreadsPastFourPerCoreAreCappedWithAWarning) {
  const std::filesystem::path dir = shadelab::test::output_dir();
  const auto r = shadelab::test::run_shadelab("render showcase --threads 1024 --width 32 --height 24 -o " +
                                              shadelab::test::quote((dir / "t.png").string()));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: --threads 1024 is more than 4 per core; using"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "t.png"));
}

TEST(MachineLimits, ANegativeColourIsRefusedOnTheCommandLineAsInAScene) {
  const std::filesystem::path dir = shadelab::test::output_dir();
  shadelab::test::expect_clean_failure(
      shadelab::test::run_shadelab("render showcase --background -1 -1 -1 -o " + shadelab::test::quote((dir / "b.png").string())),
      "--background");
  EXPECT_FALSE(std::filesystem::exists(dir / "b.png"));
}

}  // namespace
