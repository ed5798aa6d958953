// The real binary's profile, compare and diff commands, their progress lines and their mistakes (one
// clear line, exit code 2, no file written).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "shadelab/image/io.hpp"
#include "support/support.hpp"

namespace {

namespace fs = std::filesystem;
using shadelab::Image;
using shadelab::Vec3;
using shadelab::test::expect_clean_failure;
using shadelab::test::quote;
using shadelab::test::run_shadelab;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

TEST(ProfileCli, RowCsvHasOneRowPerPixelAndTheRenderItsValues) {
  const fs::path dir = shadelab::test::output_dir();
  const std::string size = " --width 64 --height 36 --shading gouraud";
  ASSERT_EQ(run_shadelab("render spheres -q" + size + " -o " + quote((dir / "r.pfm").string())).exit_code, 0);
  const auto r = run_shadelab("profile spheres -q --row 14 --derivative --terms" + size + " -o " + quote((dir / "p.csv").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(r.output.empty()) << "-q prints nothing: " << r.output;
  const std::vector<std::string> rows = lines_of(read_text(dir / "p.csv"));
  ASSERT_EQ(rows.size(), 65u) << "a header and one row per pixel of the row";
  EXPECT_EQ(count(rows[0], ","), 4 + 12 + 3);
  EXPECT_EQ(rows[0].substr(0, 10), "x,y,r,g,b,");
  // The CSV's values are the render's linear radiance (a PFM of the same settings holds them exactly).
  const Image render = shadelab::read_image((dir / "r.pfm").string());
  for (int x = 0; x < 64; x += 7) {
    std::istringstream fields(rows[static_cast<std::size_t>(x) + 1]);
    std::string f;
    std::vector<double> v;
    while (std::getline(fields, f, ',')) v.push_back(f.empty() ? NAN : std::stod(f));
    EXPECT_EQ(v[0], x);
    EXPECT_EQ(v[1], 14);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(v[2 + static_cast<std::size_t>(c)], render.at(x, 14)[c], 1e-6) << x;
  }
}

TEST(ProfileCli, PlotsAsSvgAndPng) {
  const fs::path dir = shadelab::test::output_dir();
  const std::string base = "profile spheres -q --width 64 --height 36 --line 0,10,63,20 -o ";
  ASSERT_EQ(run_shadelab(base + quote((dir / "p.svg").string())).exit_code, 0);
  const std::string svg = read_text(dir / "p.svg");
  EXPECT_NE(svg.find("<svg xmlns"), std::string::npos);
  EXPECT_NE(svg.find("first difference"), std::string::npos) << "the second panel";
  EXPECT_EQ(count(svg, "<svg"), 1);
  ASSERT_EQ(run_shadelab(base + quote((dir / "p.png").string()) + " --terms").exit_code, 0);
  const Image png = shadelab::read_image((dir / "p.png").string());
  EXPECT_EQ(png.width, 800);
  EXPECT_GT(png.height, 600) << "three panels";
}

TEST(ProfileCli, MistakesAreOneLine) {
  const fs::path dir = shadelab::test::output_dir();
  const std::string out = quote((dir / "p.csv").string());
  expect_clean_failure(run_shadelab("profile spheres --width 64 --height 36 -o " + out), "--row");
  expect_clean_failure(run_shadelab("profile spheres --width 64 --height 36 --row 1 --column 2 -o " + out), "exactly one");
  expect_clean_failure(run_shadelab("profile spheres --width 64 --height 36 --row 36 -o " + out), "outside the 64x36");
  expect_clean_failure(run_shadelab("profile spheres --width 64 --height 36 --line 0,0,70,0 -o " + out), "(70, 0)");
  expect_clean_failure(run_shadelab("profile spheres --width 64 --height 36 --line 0,0,7 -o " + out), "--line");
  expect_clean_failure(run_shadelab("profile spheres --row 1 -o " + quote((dir / "p.txt").string())), ".csv, .svg or .png");
  EXPECT_FALSE(fs::exists(dir / "p.csv"));
  EXPECT_FALSE(fs::exists(dir / "p.txt"));
}

// Exactly the values: a = 0.5 everywhere, b = 0.5 but 0.7 in every channel of one pixel of four.
// MSE = 0.04/4 = 0.01, RMSE = 0.1, PSNR = 20 dB, max 0.2, one pixel in four over 0.1.
TEST(DiffCli, KnownImagesGiveTheAnalyticNumbers) {
  const fs::path dir = shadelab::test::output_dir();
  Image a(2, 2, Vec3(0.5f)), b = a;
  b.at(1, 0) = Vec3(0.7f);
  const shadelab::EncodeSettings linear{0.0f, shadelab::OutputEncoding::linear};
  shadelab::write_image((dir / "a.pfm").string(), a, linear);
  shadelab::write_image((dir / "b.pfm").string(), b, linear);
  const std::string ab = quote((dir / "a.pfm").string()) + " " + quote((dir / "b.pfm").string());
  const auto r = run_shadelab("diff " + ab + " --tolerance 0.1 --json -o " + quote((dir / "d.png").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_NEAR(j["rmse"].get<double>(), 0.1, 1e-6);
  EXPECT_NEAR(j["psnr"].get<double>(), 20.0, 1e-4);
  EXPECT_NEAR(j["max"].get<double>(), 0.2, 1e-6);
  EXPECT_DOUBLE_EQ(j["over_tolerance"].get<double>(), 0.25);
  const Image picture = shadelab::read_image((dir / "d.png").string());
  EXPECT_GE(picture.width, 2);
  EXPECT_GT(picture.height, 2) << "the map and its scale bar";
  // The differing pixel is the top of the colour map (viridis yellow), the others its bottom (purple).
  const int left = (picture.width - 2) / 2;  // the map is centred over the scale bar
  EXPECT_GT(picture.at(left + 1, 0).x, 0.9f);
  EXPECT_LT(picture.at(left, 0).y, 0.05f);
  EXPECT_LT(picture.at(left, 1).y, 0.05f);
  const auto text = run_shadelab("diff " + ab);
  EXPECT_EQ(text.exit_code, 0);
  EXPECT_NE(text.output.find("RMSE 0.1"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("PSNR 20.00 dB"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("tolerance 0.01"), std::string::npos) << "the default is stated: " << text.output;
  const auto same = run_shadelab("diff " + quote((dir / "a.pfm").string()) + " " + quote((dir / "a.pfm").string()) + " --json");
  EXPECT_EQ(nlohmann::json::parse(same.output)["rmse"].get<double>(), 0.0);
}

TEST(DiffCli, DifferentSizesAndBadInputAreOneLine) {
  const fs::path dir = shadelab::test::output_dir();
  shadelab::write_image((dir / "a.png").string(), Image(4, 4, Vec3(0.5f)));
  shadelab::write_image((dir / "b.png").string(), Image(4, 3, Vec3(0.5f)));
  const std::string out = quote((dir / "d.png").string());
  const auto r = run_shadelab("diff " + quote((dir / "a.png").string()) + " " + quote((dir / "b.png").string()) + " -o " + out);
  expect_clean_failure(r, "differ in size");
  EXPECT_NE(r.output.find("4x3"), std::string::npos);
  expect_clean_failure(run_shadelab("diff " + quote((dir / "a.png").string()) + " " + quote((dir / "missing.png").string())),
                       "missing.png");
  expect_clean_failure(run_shadelab("diff " + quote((dir / "a.png").string()) + " " + quote((dir / "a.png").string()) +
                                    " --tolerance -1"),
                       "--tolerance");
  EXPECT_FALSE(fs::exists(dir / "d.png"));
}

TEST(CompareCli, SheetAlongThreeAxesWithVary) {
  const fs::path dir = shadelab::test::output_dir();
  const auto r = run_shadelab("compare spheres --width 40 --height 24 --lighting phong,gl --shading gouraud,phong "
                              "--vary material.shininess=5,80 -o " + quote((dir / "c.png").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("2 x 4 tiles of 40x24"), std::string::npos) << r.output;
  const Image sheet = shadelab::read_image((dir / "c.png").string());
  EXPECT_GT(sheet.width, 4 * 40);
  EXPECT_GT(sheet.height, 2 * 24);
}

TEST(CompareCli, RasterAgainstPathPrintsTheAmbientApproximationsError) {
  const fs::path dir = shadelab::test::output_dir();
  const auto r = run_shadelab("compare cornell --width 24 --height 24 --spp 4 --backend raster,path -o " +
                              quote((dir / "c.png").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::size_t at = r.output.find("ambient approximation: raster vs path RMSE ");
  ASSERT_NE(at, std::string::npos) << r.output;
  const double rmse = std::stod(r.output.substr(at + 44));
  EXPECT_GT(rmse, 0.0);
  EXPECT_LT(rmse, 1.0);
}

TEST(CompareCli, MistakesAreOneLine) {
  const fs::path dir = shadelab::test::output_dir();
  const std::string out = " -o " + quote((dir / "c.png").string());
  expect_clean_failure(run_shadelab("compare spheres" + out), "at least one axis");
  expect_clean_failure(run_shadelab("compare spheres --lighting phong,glossy" + out), "glossy");
  expect_clean_failure(run_shadelab("compare spheres --vary light[7].power=1,2" + out), "light[7]");
  expect_clean_failure(run_shadelab("compare spheres --vary 'material.shininess=5,x'" + out), "'x'");
  expect_clean_failure(run_shadelab("compare spheres --lighting phong -o " + quote((dir / "c.gif").string())), ".gif");
  EXPECT_FALSE(fs::exists(dir / "c.png"));
}

// Off a terminal (these tests read a pipe) every stage ends with one line; -q prints nothing at all.
TEST(Progress, OneLinePerStageOffATerminalAndNothingWhenQuiet) {
  const fs::path dir = shadelab::test::output_dir();
  const std::string compare = "compare spheres --width 32 --height 18 --lighting phong,lambert --shading flat,phong -o " +
                              quote((dir / "c.png").string());
  const auto r = run_shadelab(compare);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (int t = 1; t <= 4; ++t)
    EXPECT_EQ(count(r.output, "shadelab: tile " + std::to_string(t) + "/4 ("), 1) << "one line per tile: " << r.output;
  EXPECT_EQ(count(r.output, "shadelab: rendering tiles: 4 tiles in "), 1) << r.output;
  EXPECT_EQ(count(r.output, "\r"), 0) << "no bar redrawn in place off a terminal";
  EXPECT_EQ(lines_of(r.output).size(), 6u) << r.output;  // four tiles, the stage, the "wrote" line

  const auto path = run_shadelab("render cornell --backend path --spp 8 --width 16 --height 16 -o " +
                                 quote((dir / "p.png").string()));
  ASSERT_EQ(path.exit_code, 0) << path.output;
  EXPECT_EQ(count(path.output, "shadelab: path tracing: 8 samples per pixel in "), 1) << path.output;

  for (const std::string& quiet : {compare + " -q", "render cornell --backend path --spp 8 --width 16 --height 16 -q -o " +
                                                        quote((dir / "p.png").string())}) {
    const auto q = run_shadelab(quiet);
    EXPECT_EQ(q.exit_code, 0);
    EXPECT_EQ(q.output, "") << quiet;
  }
}

// Without the font file, labels fall back to the bitmap font, and the command says why.
TEST(CompareCli, AMissingFontFallsBackToTheBitmapLabels) {
  const fs::path dir = shadelab::test::output_dir();
  const auto r = shadelab::test::run_program("env", "SHADELAB_FONT=/no/such/font.ttf " + quote(SHADELAB_BINARY) +
                                                        " compare spheres --width 40 --height 24 --lighting phong,gl -o " +
                                                        quote((dir / "c.png").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: font /no/such/font.ttf not found"), std::string::npos) << r.output;
  const Image sheet = shadelab::read_image((dir / "c.png").string());
  int white = 0;
  for (const Vec3& p : sheet.pixels) white += p == Vec3(1.0f);
  EXPECT_GT(white, 20) << "the bitmap labels are drawn";
}

}  // namespace

namespace {

// The first axis typed makes the rows, whatever its kind.
TEST(CompareCli, TheFirstAxisTypedMakesTheRows) {
  const fs::path dir = shadelab::test::output_dir();
  const std::string out = " -o " + quote((dir / "c.png").string());
  const auto vary_first = run_shadelab("compare spheres -q --width 24 --height 16 --vary material.shininess=5,20,80 --shading gouraud,phong" + out);
  ASSERT_EQ(vary_first.exit_code, 0) << vary_first.output;
  const Image a = shadelab::read_image((dir / "c.png").string());
  const auto shading_first = run_shadelab("compare spheres -q --width 24 --height 16 --shading gouraud,phong --vary material.shininess=5,20,80" + out);
  ASSERT_EQ(shading_first.exit_code, 0) << shading_first.output;
  const Image b = shadelab::read_image((dir / "c.png").string());
  EXPECT_GT(a.height, 3 * 16);
  EXPECT_LT(a.height, 4 * 16 + 60) << "three rows of tiles and the label bands";
  EXPECT_LT(b.height, 3 * 16 + 50) << "two rows of tiles and the label bands";
  EXPECT_GT(b.width, 3 * 24);
}

}  // namespace

namespace {

// What a profile is for: along the centre row of a plane under a point light at height h, seen straight
// down through an orthographic camera 4 units tall (pixel x at X = −2 + (x + ½)·4/33, row 16 at Z = 0),
// L(X) = (ρd/π)·cosθ·Φ/(4πd²) with d² = X² + h² and cosθ = h/d: the inverse-square law times the cosine.
TEST(ProfileCli, FollowsTheInverseSquareAndCosineLawsAcrossAPlane) {
  constexpr double kPi = 3.14159265358979323846, power = 150.0, h = 1.0;
  const fs::path dir = shadelab::test::output_dir();
  std::ofstream(dir / "plane.json") << R"({
    "camera": { "eye": [0, 6, 0], "target": [0, 0, 0], "up": [0, 0, -1], "projection": "orthographic", "height": 4 },
    "settings": { "width": 33, "height": 33, "lighting": "lambert", "shading": "phong", "ambient": [0, 0, 0] },
    "materials": { "grey": { "ambient": [0, 0, 0], "diffuse": [0.8, 0.6, 0.4], "specular": [0, 0, 0] } },
    "lights": [ { "type": "point", "position": [0, 1, 0], "power": 150 } ],
    "objects": [ { "primitive": "plane", "size": [6, 6], "material": "grey" } ]
  })";
  const auto r = run_shadelab("profile " + quote((dir / "plane.json").string()) + " -q --row 16 -o " +
                              quote((dir / "p.csv").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<std::string> rows = lines_of(read_text(dir / "p.csv"));
  ASSERT_EQ(rows.size(), 34u);
  for (int x = 0; x < 33; ++x) {
    std::istringstream fields(rows[static_cast<std::size_t>(x) + 1]);
    std::vector<double> v;
    for (std::string f; std::getline(fields, f, ',');) v.push_back(std::stod(f));
    const double X = -2.0 + (x + 0.5) * 4.0 / 33.0, d2 = X * X + h * h, cos_theta = h / std::sqrt(d2);
    const double irradiance = power * cos_theta / (4 * kPi * d2);
    EXPECT_NEAR(v[2], 0.8 / kPi * irradiance, 2e-5 * 0.8 / kPi * irradiance) << "x = " << x;
    EXPECT_NEAR(v[4], 0.4 / kPi * irradiance, 2e-5 * 0.4 / kPi * irradiance) << "x = " << x;
  }
}

}  // namespace
