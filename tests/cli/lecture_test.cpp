// The lecture's scenes (scenes/lecture/) through the real binary: `shadelab scenes` lists each with its
// description and command, `render lecture/NAME` finds it, every one renders through the raster and ray
// back ends to a picture that is neither empty nor NaN; and the toon, gooch and outline flags.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "shadelab/image/io.hpp"
#include "support/support.hpp"

namespace {

namespace fs = std::filesystem;
using shadelab::test::expect_clean_failure;
using shadelab::test::quote;
using shadelab::test::run_shadelab;

fs::path lecture_folder() { return shadelab::test::data_path("../../scenes/lecture"); }

std::vector<std::string> lecture_names() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(lecture_folder()))
    if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(Lecture, TheFolderHoldsTheLecturesScenes) {
  const std::vector<std::string> names = lecture_names();
  for (const char* wanted : {"inverse-square", "cosine-law", "lambert-phong-blinn", "phong-blinn-highlight",
                             "flat-gouraud-phong", "mach-bands", "two-sided", "spot-cone", "gl-attenuation",
                             "local-viewer", "bump-normal-geometry", "cornell", "toon", "gooch"})
    EXPECT_NE(std::find(names.begin(), names.end(), wanted), names.end()) << wanted;
}

TEST(Lecture, ScenesListsEachWithItsDescriptionAndCommand) {
  const auto r = run_shadelab("scenes");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("showcase"), std::string::npos) << "the built-ins stay";
  for (const std::string& name : lecture_names()) {
    std::ifstream in(lecture_folder() / (name + ".json"));
    const nlohmann::json scene = nlohmann::json::parse(in);
    const std::string description = scene.at("description"), command = scene.at("command");
    EXPECT_FALSE(description.empty()) << name;
    EXPECT_NE(command.find("shadelab "), std::string::npos) << name << ": " << command;
    EXPECT_NE(command.find("lecture/" + name), std::string::npos) << name << ": the command shows this scene";
    EXPECT_NE(r.output.find("lecture/" + name), std::string::npos) << name;
    EXPECT_NE(r.output.find(description), std::string::npos) << name;
    EXPECT_NE(r.output.find(command), std::string::npos) << name;
  }
}

TEST(Lecture, EverySceneRendersThroughRasterAndRay) {
  const fs::path dir = shadelab::test::output_dir();
  for (const std::string& name : lecture_names())
    for (const char* backend : {"raster", "ray"}) {
      const fs::path out = dir / (name + "-" + backend + ".pfm");
      const auto r = run_shadelab("render lecture/" + name + " -q --width 64 --height 48 --backend " + backend +
                                  " -o " + quote(out.string()));
      ASSERT_EQ(r.exit_code, 0) << name << " " << backend << ": " << r.output;
      const shadelab::Image image = shadelab::read_image(out.string());
      ASSERT_EQ(image.width, 64);
      bool finite = true;
      float lowest = 1e30f, highest = -1e30f;
      for (const shadelab::Vec3& p : image.pixels)
        for (int c = 0; c < 3; ++c) {
          finite = finite && std::isfinite(p[c]);
          lowest = std::min(lowest, p[c]);
          highest = std::max(highest, p[c]);
        }
      EXPECT_TRUE(finite) << name << " " << backend << ": a NaN or infinite pixel";
      EXPECT_GT(highest - lowest, 0.05f) << name << " " << backend << ": the picture is one flat colour";
    }
}

TEST(Lecture, TheCornellSceneRendersThroughThePathTracer) {
  const fs::path out = shadelab::test::output_dir() / "cornell-path.pfm";
  const auto r = run_shadelab("render lecture/cornell -q --width 32 --height 32 --backend path --spp 4 -o " +
                              quote(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(shadelab::read_image(out.string()).width, 32);
}

// The command each scene file names (and `shadelab scenes` prints) is what a student will type: it must run.
TEST(Lecture, TheCommandEverySceneNamesRuns) {
  const fs::path dir = shadelab::test::output_dir();
  for (const std::string& name : lecture_names()) {
    std::ifstream in(lecture_folder() / (name + ".json"));
    const nlohmann::json scene = nlohmann::json::parse(in);
    ASSERT_TRUE(scene.contains("command")) << name;
    std::string command = scene["command"].get<std::string>();
    const std::string prefix = "shadelab ";
    ASSERT_EQ(command.rfind(prefix, 0), 0u) << name << ": " << command;
    command = command.substr(prefix.size());
    if (command.rfind("compare", 0) == 0 && command.find("path") != std::string::npos) command += " --spp 4 --width 64 --height 48";
    const auto run = shadelab::test::run_program(
        "/bin/sh", "-c " + quote("cd " + quote(dir.string()) + " && exec " + quote(SHADELAB_BINARY) + " " + command));
    EXPECT_EQ(run.exit_code, 0) << name << ": shadelab " << command << "\n" << run.output;
  }
}

TEST(Lecture, AnUnknownLectureSceneIsOneClearLine) {
  const fs::path out = shadelab::test::output_dir() / "nope.png";
  expect_clean_failure(run_shadelab("render lecture/no-such-scene -o " + quote(out.string())), "lecture/no-such-scene");
  EXPECT_FALSE(fs::exists(out));
}

TEST(NprFlags, ToonAndGoochAndTheOutlineFromTheCommandLine) {
  const fs::path dir = shadelab::test::output_dir();
  for (const char* flags : {"--lighting toon --bands 3 --rim", "--lighting gooch", "--lighting toon --outline 2",
                            "--outline-width 1 --crease-angle 30 --outline-color 1 0 0", "--backend ray --outline 1"}) {
    const fs::path out = dir / "npr.png";
    const auto r = run_shadelab(std::string("render showcase -q --width 48 --height 36 ") + flags + " -o " +
                                quote(out.string()));
    EXPECT_EQ(r.exit_code, 0) << flags << ": " << r.output;
  }
  const auto sheet = run_shadelab("sheet spheres --rows toon gooch --columns phong --cell-width 32 --cell-height 24 -o " +
                                  quote((dir / "sheet.png").string()));
  EXPECT_EQ(sheet.exit_code, 0) << sheet.output;
}

TEST(NprFlags, MistakesAreOneClearLine) {
  const std::string out = quote((shadelab::test::output_dir() / "bad.png").string());
  expect_clean_failure(run_shadelab("render showcase --bands 0 -o " + out), "--bands");
  expect_clean_failure(run_shadelab("render showcase --outline 0 -o " + out), "--outline");
  expect_clean_failure(run_shadelab("render showcase --crease-angle 200 -o " + out), "--crease-angle");
  expect_clean_failure(run_shadelab("render showcase --outline 2 --no-outline -o " + out), "--no-outline");
  expect_clean_failure(run_shadelab("render showcase --outline 2 --backend path -o " + out), "outline");
  expect_clean_failure(run_shadelab("render cornell --lighting gooch --backend path --path-brdf lecture -o " + out),
                       "lecture BRDF");
}

}  // namespace
