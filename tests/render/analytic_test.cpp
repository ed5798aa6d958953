// Radiance you can compute by hand, read back from the real binary's PFM output (exact floats).
//
// A camera looks straight down at a plane through the origin; the 33x33 image's centre pixel (16, 16)
// is sampled at (16.5, 16.5), the exact centre, so its ray hits the origin: the foot point of a
// light straight above it.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "shadelab/image/encode.hpp"
#include "shadelab/image/io.hpp"
#include "support/support.hpp"

namespace {

namespace fs = std::filesystem;
using shadelab::test::quote;

constexpr double kPi = 3.14159265358979323846;

// Renders `lights_json` over a plane (rotated by `rotate_x` degrees about +X) to a file of `extension`
// with no encoding flag unless `flags` gives one, and returns the centre pixel as the file holds it.
shadelab::Vec3 centre_pixel(const std::string& name, const std::string& lighting, const std::string& lights_json,
                            float rotate_x, const std::string& extension, const std::string& flags = "") {
  const fs::path dir = shadelab::test::output_dir();
  const fs::path scene = dir / (name + ".json");
  std::ofstream(scene) << fmt::format(R"({{
    "camera": {{ "eye": [0, 6, 0], "target": [0, 0, 0], "up": [0, 0, -1], "fov_y": 30 }},
    "settings": {{ "width": 33, "height": 33, "lighting": "{}", "shading": "phong",
                  "ambient": [0, 0, 0] }},
    "materials": {{ "grey": {{ "ambient": [0.2, 0.2, 0.2], "diffuse": [0.8, 0.6, 0.4], "specular": [0, 0, 0] }} }},
    "lights": {},
    "objects": [ {{ "primitive": "plane", "size": [4, 4], "material": "grey",
                   "transform": {{ "rotate": [{}, 1, 0, 0] }} }} ]
  }})",
                                      lighting, lights_json, rotate_x);
  const fs::path out = dir / (name + extension);
  const auto r = shadelab::test::run_shadelab("render " + quote(scene.string()) + " -q " + flags + " -o " + quote(out.string()));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const shadelab::Image image = shadelab::read_image(out.string());
  EXPECT_EQ(image.width, 33);
  return image.at(16, 16);
}

// The radiance at the centre, read back from the default PFM: float files hold linear radiance.
shadelab::Vec3 centre_radiance(const std::string& name, const std::string& lighting, const std::string& lights_json,
                               float rotate_x = 0.0f) {
  return centre_pixel(name, lighting, lights_json, rotate_x, ".pfm");
}

std::string point_light(double height, double power) {
  return fmt::format(R"([{{ "type": "point", "position": [0, {}, 0], "power": {} }}])", height, power);
}

void expect_relative(shadelab::Vec3 actual, shadelab::Vec3 expected, double rel) {
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(actual[c], expected[c], rel * std::abs(expected[c])) << "channel " << c;
}

TEST(Analytic, PointLightOverAPlaneAtTheFootPoint) {
  // L = (ρd/π)·Φ/(4πd²) for a surface facing an isotropic point light.
  const double power = 150.0, d = 1.5;
  const shadelab::Vec3 rho(0.8f, 0.6f, 0.4f);
  const double e = power / (4 * kPi * d * d);
  const shadelab::Vec3 expected = rho * static_cast<float>(e / kPi);
  const shadelab::Vec3 actual = centre_radiance("foot", "lambert", point_light(d, power));
  std::cout << "radiance at the foot point: " << actual.x << " (expected " << expected.x << ")\n";
  expect_relative(actual, expected, 1e-5);
}

// Float images are linear radiance unless asked otherwise; 8-bit images are sRGB-encoded unless asked
// otherwise; --encoding applies to every format.
TEST(Analytic, FloatFilesHoldLinearRadianceAndEightBitFilesTheSrgbEncoding) {
  const double power = 150.0, d = 1.5;
  const shadelab::Vec3 rho(0.8f, 0.6f, 0.4f);
  const shadelab::Vec3 radiance = rho * static_cast<float>(power / (4 * kPi * d * d) / kPi);
  const std::string light = point_light(d, power);
  expect_relative(centre_pixel("default-pfm", "lambert", light, 0.0f, ".pfm"), radiance, 1e-5);
  expect_relative(centre_pixel("default-exr", "lambert", light, 0.0f, ".exr"), radiance, 1e-3);  // half floats
  const shadelab::Vec3 encoded(shadelab::linear_to_srgb(radiance.x), shadelab::linear_to_srgb(radiance.y),
                               shadelab::linear_to_srgb(radiance.z));
  expect_relative(centre_pixel("srgb-pfm", "lambert", light, 0.0f, ".pfm", "--encoding srgb"), encoded, 1e-5);
  expect_relative(centre_pixel("srgb-exr", "lambert", light, 0.0f, ".exr", "--encoding srgb"), encoded, 1e-3);
  // 8-bit: round(255·C) of the sRGB encoding C by default, of the radiance itself with --encoding linear.
  const shadelab::Vec3 png = centre_pixel("default-png", "lambert", light, 0.0f, ".png");
  const shadelab::Vec3 linear_png = centre_pixel("linear-png", "lambert", light, 0.0f, ".png", "--encoding linear");
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(std::lround(png[c] * 255.0f), shadelab::quantize_8bit(encoded[c])) << "channel " << c;
    EXPECT_EQ(std::lround(linear_png[c] * 255.0f), shadelab::quantize_8bit(radiance[c])) << "channel " << c;
  }
}

TEST(Analytic, TheRenderLineNamesTheEncodingWritten) {
  const fs::path dir = shadelab::test::output_dir();
  const auto pfm = shadelab::test::run_shadelab("render cornell --width 16 --height 12 -o " + quote((dir / "c.pfm").string()));
  EXPECT_NE(pfm.output.find("linear radiance"), std::string::npos) << pfm.output;
  const auto png = shadelab::test::run_shadelab("render cornell --width 16 --height 12 -o " + quote((dir / "c.png").string()));
  EXPECT_NE(png.output.find("sRGB-encoded"), std::string::npos) << png.output;
  const auto json = shadelab::test::run_shadelab("render cornell --width 16 --height 12 --json -o " +
                                                 quote((dir / "d.exr").string()));
  EXPECT_NE(json.output.find(R"("encoding":"linear")"), std::string::npos) << json.output;
}

TEST(Analytic, DoublingTheDistanceQuartersTheRadiance) {
  const shadelab::Vec3 near = centre_radiance("near", "lambert", point_light(1.0, 100.0));
  const shadelab::Vec3 far = centre_radiance("far", "lambert", point_light(2.0, 100.0));
  expect_relative(far, near * 0.25f, 1e-5);
}

TEST(Analytic, TiltingThePlaneBySixtyDegreesHalvesTheRadiance) {
  const shadelab::Vec3 flat = centre_radiance("flat", "lambert", point_light(1.0, 100.0));
  const shadelab::Vec3 tilted = centre_radiance("tilted", "lambert", point_light(1.0, 100.0), 60.0f);
  expect_relative(tilted, flat * 0.5f, 1e-5);
}

TEST(Analytic, GlPositionalLightWithAttenuation) {
  // colour = a_m·a_global + att·max(N·L,0)·d_m·d_l, att = 1/(1 + 0.5·2 + 0.25·2²) = 1/3; a_global = 0.
  const std::string light =
      R"([{ "type": "gl", "position": [0, 2, 0, 1], "diffuse": [1, 1, 1], "attenuation": [1, 0.5, 0.25] }])";
  expect_relative(centre_radiance("gl", "gl", light), shadelab::Vec3(0.8f, 0.6f, 0.4f) / 3.0f, 1e-5);
}

TEST(Analytic, GlLightZeroWithNoColoursLightsLikeGlEnableGlLight0) {
  // GL_LIGHT0's defaults: diffuse (1, 1, 1), straight above (w = 0), so colour = d_m·N·L = d_m.
  const std::string light0 = R"([{ "type": "gl", "index": 0, "position": [0, 1, 0, 0] }])";
  expect_relative(centre_radiance("light0", "gl", light0), shadelab::Vec3(0.8f, 0.6f, 0.4f), 1e-6);
  // Without the index, GL_LIGHT1..7's black defaults: nothing.
  const std::string light1 = R"([{ "type": "gl", "position": [0, 1, 0, 0] }])";
  expect_relative(centre_radiance("light1", "gl", light1), shadelab::Vec3(0.0f), 0.0);
}

TEST(Analytic, UnlitIsTheDiffuseColour) {
  expect_relative(centre_radiance("unlit", "none", "[]"), shadelab::Vec3(0.8f, 0.6f, 0.4f), 1e-6);
}

TEST(Analytic, GlSpotLightOutsideItsConeLightsNothing) {
  const std::string light = R"([{ "type": "gl", "position": [3, 2, 0, 1], "diffuse": [1, 1, 1],
      "spot_direction": [0, -1, 0], "spot_cutoff": 20, "spot_exponent": 2 }])";
  expect_relative(centre_radiance("spot", "gl", light), shadelab::Vec3(0.0f), 0.0);
}

}  // namespace
