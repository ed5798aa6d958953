// tests/tools/profile_test.cpp — profiles: the pixels of a line, values and first differences read back
// from pictures whose values are known, the CSV, and the per-term renders adding up to the picture.
#include <cmath>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "shadelab/core/error.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/scene/load.hpp"
#include "shadelab/tools/profile.hpp"

namespace shadelab {
namespace {

using Pixels = std::vector<std::array<int, 2>>;

TEST(Profile, LinePixelsOnePerStepOfTheLongerAxis) {
  EXPECT_EQ(line_pixels({0, 0, 4, 2}), (Pixels{{0, 0}, {1, 1}, {2, 1}, {3, 2}, {4, 2}}));  // halves round away from 0
  EXPECT_EQ(line_pixels({2, 5, 2, 2}), (Pixels{{2, 5}, {2, 4}, {2, 3}, {2, 2}}));
  EXPECT_EQ(line_pixels({3, 3, 3, 3}), (Pixels{{3, 3}}));
  EXPECT_EQ(line_pixels(profile_row(1, 3)), (Pixels{{0, 1}, {1, 1}, {2, 1}}));
  EXPECT_EQ(line_pixels(profile_column(2, 2)), (Pixels{{2, 0}, {2, 1}}));
}

// A ramp v(x) = 0.1·x on row 1: the profile reads it back, its first difference is 0.1 everywhere after
// the first sample, and sRGB encoding applies the transfer curve to each value.
TEST(Profile, ReadsARampAndItsFirstDifference) {
  Image image(5, 3, Vec3(0.0f));
  for (int x = 0; x < 5; ++x) image.at(x, 1) = Vec3(0.1f * static_cast<float>(x), 0.0f, 1.0f);
  ProfileOptions options;
  options.line = profile_row(1, 5);
  const Profile p = profile_of(image, {}, options);
  ASSERT_EQ(p.samples.size(), 5u);
  EXPECT_TRUE(p.linear);
  const std::vector<Vec3> d = first_difference(p);
  EXPECT_TRUE(std::isnan(d[0].x));
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(p.samples[static_cast<std::size_t>(i)].x, i);
    EXPECT_EQ(p.samples[static_cast<std::size_t>(i)].y, 1);
    EXPECT_NEAR(p.samples[static_cast<std::size_t>(i)].value.x, 0.1f * static_cast<float>(i), 1e-7f);
    if (i > 0) {
      EXPECT_NEAR(d[static_cast<std::size_t>(i)].x, 0.1f, 1e-6f);
      EXPECT_EQ(d[static_cast<std::size_t>(i)].z, 0.0f);
    }
  }
  options.encoding = EncodeSettings{0.0f, OutputEncoding::srgb};
  const Profile encoded = profile_of(image, {}, options);
  EXPECT_FALSE(encoded.linear);
  EXPECT_NEAR(encoded.samples[2].value.x, linear_to_srgb(0.2f), 1e-6f);
  options.encoding = EncodeSettings{1.0f, OutputEncoding::linear};  // one stop: twice the radiance
  EXPECT_NEAR(profile_of(image, {}, options).samples[2].value.x, 0.4f, 1e-6f);
}

TEST(Profile, CsvHasAHeaderAndOneRowPerSample) {
  Image image(3, 1, Vec3(0.25f, 0.5f, 1.0f));
  image.at(2, 0) = Vec3(0.5f);
  ProfileOptions options;
  options.line = profile_row(0, 3);
  const std::string csv = profile_csv(profile_of(image, {}, options), true);
  std::istringstream in(csv);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "x,y,r,g,b,dr,dg,db");
  EXPECT_EQ(lines[1], "0,0,0.25,0.5,1,,,");
  EXPECT_EQ(lines[2], "1,0,0.25,0.5,1,0,0,0");
  EXPECT_EQ(lines[3], "2,0,0.5,0.5,0.5,0.25,0,-0.5");
  const std::vector<Image> terms(4, Image(3, 1, Vec3(0.125f)));
  const std::string with_terms = profile_csv(profile_of(image, terms, options), false);
  EXPECT_EQ(with_terms.substr(0, with_terms.find('\n')),
            "x,y,r,g,b,ambient_r,ambient_g,ambient_b,diffuse_r,diffuse_g,diffuse_b,specular_r,specular_g,specular_b,"
            "emission_r,emission_g,emission_b");
}

TEST(Profile, ALineOutsideThePictureIsAnInputError) {
  ProfileOptions options;
  options.line = profile_row(3, 4);
  EXPECT_THROW(profile_of(Image(4, 3), {}, options), InputError);
  options.line = {0, 0, 4, 0};
  EXPECT_THROW(profile_of(Image(4, 3), {}, options), InputError);
}

TEST(Profile, KeepingOneTermZeroesTheOthersOnBothSides) {
  Material m;
  m.front.ambient = Vec3(0.1f);
  m.front.diffuse = Vec3(0.2f);
  m.front.specular = Vec3(0.3f);
  m.front.emission = Vec3(0.4f);
  m.front.shininess = 10.0f;
  m.back = m.front;
  const std::vector<Material> kept = materials_keeping({m}, term_kind(LightingTerm::specular));
  for (const SurfaceMaterial& side : {kept[0].front, kept[0].back}) {
    EXPECT_EQ(side.ambient, Vec3(0.0f));
    EXPECT_EQ(side.diffuse, Vec3(0.0f));
    EXPECT_EQ(side.specular, Vec3(0.3f));
    EXPECT_EQ(side.emission, Vec3(0.0f));
    EXPECT_EQ(side.shininess, 10.0f);
  }
}

// Blinn-Phong does not clamp: L = emission + ambient + diffuse + specular, so the four one-term renders
// add up to the picture along the line, pixel for pixel (up to float rounding).
TEST(Profile, TheTermsAddUpToThePicture) {
  Scene scene = make_builtin_scene("spheres");
  scene.materials[0].front.emission = Vec3(0.05f, 0.0f, 0.0f);  // so that the emission term is not zero
  RenderSettings settings = scene.settings;
  settings.width = 96;
  settings.height = 54;
  settings.lighting = LightingModel::blinn_phong;
  settings.shading = ShadingModel::gouraud;
  ProfileOptions options;
  options.line = {0, 21, 95, 33};
  options.terms = true;
  const Profile p = measure_profile(scene, settings, options);
  ASSERT_TRUE(p.has_terms);
  const Image full = render(scene, settings);
  double lit = 0.0;
  std::array<double, 4> term_sums{};
  for (const ProfileSample& s : p.samples) {
    EXPECT_EQ(s.value, full.at(s.x, s.y)) << "the profile reads the render itself";
    const Vec3 sum = s.terms[0] + s.terms[1] + s.terms[2] + s.terms[3];
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(sum[c], s.value[c], 1e-5f + 1e-5f * s.value[c]) << s.x << "," << s.y;
    lit += s.value.x + s.value.y + s.value.z;
    for (std::size_t t = 0; t < 4; ++t) term_sums[t] += s.terms[t].x + s.terms[t].y + s.terms[t].z;
  }
  EXPECT_GT(lit, 1.0) << "the line crosses lit spheres";
  for (std::size_t t = 0; t < 4; ++t) EXPECT_GT(term_sums[t], 0.0) << to_string(kLightingTerms[t]);
}

}  // namespace
}  // namespace shadelab
