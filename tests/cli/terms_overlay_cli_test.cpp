// The real binary's --output-terms, --aov and --overlay: the files each writes, that the written terms
// add up to the written beauty, and every bad value as one line and exit code 2 with no file written.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "shadelab/image/io.hpp"
#include "support/support.hpp"

namespace {

namespace fs = std::filesystem;
using shadelab::test::expect_clean_failure;
using shadelab::test::quote;
using shadelab::test::run_shadelab;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(TermsCli, OutputTermsWritesEveryTermAndTheyAddUpToTheBeauty) {
  const fs::path dir = shadelab::test::output_dir();
  const fs::path terms = dir / "terms";
  const auto r = run_shadelab("render showcase --width 48 --height 36 --shading gouraud -o " + quote((dir / "out.png").string()) +
                              " --output-terms " + quote(terms.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("depth: 0 = "), std::string::npos) << "the depth range is printed: " << r.output;
  for (const char* name : {"beauty", "ambient", "diffuse", "specular", "emission", "light0", "light1", "light2", "normal",
                           "depth", "uv"}) {
    EXPECT_TRUE(fs::exists(terms / (std::string(name) + ".pfm"))) << name;
    EXPECT_TRUE(fs::exists(terms / (std::string(name) + ".png"))) << name;
  }
  EXPECT_NE(read_text(terms / "depth.txt").find("depth: 0 = "), std::string::npos);
  const shadelab::Image beauty = shadelab::read_image((terms / "beauty.pfm").string());
  shadelab::Image sum(beauty.width, beauty.height);
  for (const char* name : {"ambient", "diffuse", "specular", "emission"}) {
    const shadelab::Image t = shadelab::read_image((terms / (std::string(name) + ".pfm")).string());
    for (std::size_t i = 0; i < sum.pixels.size(); ++i) sum.pixels[i] += t.pixels[i];
  }
  // The showcase's background is not black: compare where the scene is seen (depth below 1).
  const shadelab::Image depth = shadelab::read_image((terms / "depth.pfm").string());
  int seen = 0;
  for (std::size_t i = 0; i < sum.pixels.size(); ++i) {
    if (depth.pixels[i].x >= 1.0f) continue;
    ++seen;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(sum.pixels[i][c], beauty.pixels[i][c], 1e-5f + 1e-5f * beauty.pixels[i][c]) << i;
  }
  EXPECT_GT(seen, 500);
}

TEST(TermsCli, AovWritesTheChosenTermsBesideTheOutput) {
  const fs::path dir = shadelab::test::output_dir();
  const fs::path out = dir / "pic.exr";
  const auto r = run_shadelab("render spheres -q --width 32 --height 24 -o " + quote(out.string()) +
                              " --aov diffuse,normal,lights=0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"pic.diffuse.pfm", "pic.diffuse.png", "pic.diffuse.exr", "pic.normal.png", "pic.light0.pfm"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "pic.specular.pfm"));
  EXPECT_FALSE(fs::exists(dir / "pic.beauty.pfm")) << "the beauty is -o itself";
  // The normal PNG holds n·0.5 + 0.5 as is: a unit vector's channels, unencoded.
  const shadelab::Image normal = shadelab::read_image((dir / "pic.normal.pfm").string());
  bool unit = false;
  for (const auto& p : normal.pixels)
    if (p != shadelab::Vec3(0.0f)) unit = std::abs(glm::length(p * 2.0f - 1.0f) - 1.0f) < 1e-4f;
  EXPECT_TRUE(unit);
}

TEST(TermsCli, OverlayIsDrawnOnTheOutput) {
  const fs::path dir = shadelab::test::output_dir();
  const fs::path plain = dir / "plain.ppm", wire = dir / "wire.ppm";
  const std::string common = "render spheres -q --width 64 --height 48 --shading gouraud -o ";
  ASSERT_EQ(run_shadelab(common + quote(plain.string())).exit_code, 0);
  const auto r = run_shadelab(common + quote(wire.string()) + " --overlay wireframe,vertices,lights");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const shadelab::Image a = shadelab::read_image(plain.string()), b = shadelab::read_image(wire.string());
  int changed = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) changed += a.pixels[i] != b.pixels[i];
  EXPECT_GT(changed, 200) << "the edges and dots are drawn";
  EXPECT_LT(changed, static_cast<int>(a.pixels.size())) << "not over everything";

  const auto v = run_shadelab("render spheres --width 64 --height 48 -o " + quote((dir / "v.png").string()) +
                              " --overlay light-vectors=37,18");
  ASSERT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find("pixel (37, 18) sees P = "), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("light 0: L = "), std::string::npos) << v.output;
}

TEST(TermsCli, BadValuesAreOneLineAndExitCode2) {
  const fs::path dir = shadelab::test::output_dir();
  const fs::path out = dir / "never.png";
  const std::string render = "render spheres --width 32 --height 24 -o " + quote(out.string()) + " ";
  expect_clean_failure(run_shadelab(render + "--overlay glow"), "glow");
  expect_clean_failure(run_shadelab(render + "--overlay light-vectors=32,0"), "outside the 32x24 image");
  expect_clean_failure(run_shadelab(render + "--overlay light-vectors=3"), "light-vectors");
  expect_clean_failure(run_shadelab(render + "--overlay light-vectors=0,0"), "sees no surface");
  expect_clean_failure(run_shadelab(render + "--aov glossy"), "glossy");
  expect_clean_failure(run_shadelab(render + "--aov lights=7"), "lights=7");
  expect_clean_failure(run_shadelab(render + "--backend path --aov diffuse"), "--backend raster or ray");
  const fs::path file = dir / "a-file";
  std::ofstream(file) << "not a folder";
  expect_clean_failure(run_shadelab(render + "--output-terms " + quote((file / "terms").string())), "--output-terms");
  EXPECT_FALSE(fs::exists(out)) << "no output file is written for a bad value";
}

}  // namespace
