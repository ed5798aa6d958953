// tests/shading/texture_test.cpp — Texture, TextureSet, bump and normal mapping against values by hand.
//
// Owns: decoding (sRGB for colour, linear for data; 8-bit PNG and JPEG, 16-bit PNG and PPM), wrap
// modes, the filters, the mip chain, the LOD rule, load errors, and the perturbed normals of a sine
// ridge and a constant tilted normal map. Must not touch: library code.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include <stb/stb_image_write.h>

#include "shadelab/core/error.hpp"
#include "shadelab/image/encode.hpp"
#include "shadelab/image/io.hpp"
#include "shadelab/scene/load.hpp"
#include "shadelab/scene/primitives.hpp"
#include "shadelab/shading/surface.hpp"
#include "shadelab/shading/texture.hpp"
#include "support/support.hpp"

namespace {

using namespace shadelab;

// A W×H image of grey values g(i, j), j counted from the BOTTOM row (texture convention).
template <class F>
Image grey_image(int w, int h, F g) {
  Image image(w, h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) image.at(i, h - 1 - j) = Vec3(static_cast<float>(g(i, j)));
  return image;
}

// ---- a 16-bit PNG by hand: stored (uncompressed) deflate blocks, CRC-32 and Adler-32 -------------------

std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c ^ 0xFFFFFFFFu;
}
void put32(std::string& s, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) s.push_back(static_cast<char>((v >> shift) & 0xFF));
}
void chunk(std::string& png, const std::string& type, const std::string& data) {
  put32(png, static_cast<std::uint32_t>(data.size()));
  const std::string body = type + data;
  png += body;
  put32(png, crc32(body));
}
// A 16-bit greyscale PNG of width×1 samples (big-endian, as PNG stores them).
std::string png16_grey(const std::vector<std::uint16_t>& samples) {
  std::string raw(1, '\0');  // filter type 0 for the one row
  for (std::uint16_t v : samples) {
    raw.push_back(static_cast<char>(v >> 8));
    raw.push_back(static_cast<char>(v & 0xFF));
  }
  std::string z = "\x78\x01";
  z.push_back('\x01');  // one final stored block
  const auto len = static_cast<std::uint16_t>(raw.size());
  z.push_back(static_cast<char>(len & 0xFF));
  z.push_back(static_cast<char>(len >> 8));
  z.push_back(static_cast<char>(~len & 0xFF));
  z.push_back(static_cast<char>((~len >> 8) & 0xFF));
  z += raw;
  std::uint32_t a = 1, b = 0;
  for (unsigned char c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  put32(z, (b << 16) | a);
  std::string ihdr;
  put32(ihdr, static_cast<std::uint32_t>(samples.size()));
  put32(ihdr, 1);
  ihdr += std::string("\x10\x00\x00\x00\x00", 5);  // bit depth 16, colour type 0 (grey), deflate, no filter, no interlace
  std::string png = "\x89PNG\r\n\x1a\n";
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", z);
  chunk(png, "IEND", "");
  return png;
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

// ---- decoding --------------------------------------------------------------------------------------

TEST(Texture, SrgbDecodesColourTexturesAndLeavesDataLinear) {
  const Image image(1, 1, Vec3(128.0f / 255.0f));
  const Texture colour = Texture::from_image(image, TextureEncoding::srgb);
  const Texture data = Texture::from_image(image, TextureEncoding::linear);
  EXPECT_NEAR(colour.texel(0, 0, 0, TextureWrap::repeat).r, 0.2158605f, 1e-6f);  // ((128/255 + 0.055)/1.055)^2.4
  EXPECT_FLOAT_EQ(data.texel(0, 0, 0, TextureWrap::repeat).r, 128.0f / 255.0f);
}

TEST(Texture, DecodesBeforeFilteringSoMipsAverageLight) {
  // Black and white texels: the level-1 texel is half the light, linear 0.5 (sRGB 0.735), not sRGB 0.5.
  const Texture t = Texture::from_image(grey_image(2, 1, [](int i, int) { return i; }), TextureEncoding::srgb);
  ASSERT_EQ(t.level_count(), 2);
  EXPECT_FLOAT_EQ(t.level(1).texels[0].r, 0.5f);
}

TEST(Texture, ReadsEightBitPngAndJpegAndSixteenBitPngAndPpm) {
  const auto dir = test::output_dir();
  // 8-bit PNG through write_image (linear: the byte is round(255·c)).
  const std::string png8 = (dir / "grey8.png").string();
  write_image(png8, Image(2, 2, Vec3(64.0f / 255.0f)), EncodeSettings{0.0f, OutputEncoding::linear});
  EXPECT_FLOAT_EQ(Texture::from_image(read_image(png8), TextureEncoding::linear).texel(0, 0, 0, TextureWrap::repeat).r,
                  64.0f / 255.0f);
  // 8-bit JPEG through stb (a flat grey survives JPEG within a step or two).
  const std::string jpg = (dir / "grey.jpg").string();
  std::vector<unsigned char> pixels(8 * 8 * 3, 200);
  ASSERT_NE(stbi_write_jpg(jpg.c_str(), 8, 8, 3, pixels.data(), 95), 0);
  EXPECT_NEAR(Texture::from_image(read_image(jpg), TextureEncoding::linear).texel(0, 3, 3, TextureWrap::repeat).g,
              200.0f / 255.0f, 2.5f / 255.0f);
  // 16-bit PNG (written by hand above): 1000/65535 and 40000/65535 have no 8-bit equivalent.
  const std::string png16 = (dir / "grey16.png").string();
  write_bytes(png16, png16_grey({1000, 40000}));
  const Texture t16 = Texture::from_image(read_image(png16), TextureEncoding::linear);
  EXPECT_FLOAT_EQ(t16.texel(0, 0, 0, TextureWrap::repeat).r, 1000.0f / 65535.0f);
  EXPECT_FLOAT_EQ(t16.texel(0, 1, 0, TextureWrap::repeat).r, 40000.0f / 65535.0f);
  // 16-bit PPM (maxval 65535).
  const std::string ppm16 = (dir / "grey16.ppm").string();
  std::string ppm = "P6\n1 1\n65535\n";
  for (int c = 0; c < 3; ++c) ppm += std::string{static_cast<char>(0x12), static_cast<char>(0x34)};
  write_bytes(ppm16, ppm);
  EXPECT_FLOAT_EQ(Texture::from_image(read_image(ppm16), TextureEncoding::linear).texel(0, 0, 0, TextureWrap::repeat).b,
                  static_cast<float>(0x1234) / 65535.0f);
}

// ---- addressing and filtering ----------------------------------------------------------------------

TEST(Texture, WrapModesAtMinusAQuarterAndOneAndAQuarter) {
  const Texture t = Texture::from_image(grey_image(4, 1, [](int i, int) { return i; }), TextureEncoding::linear);
  // u = −0.25 is texel −1, u = 1.25 texel 5 (of 0..3).
  EXPECT_EQ(t.sample_nearest({-0.25f, 0.5f}, 0, TextureWrap::repeat).r, 3.0f);
  EXPECT_EQ(t.sample_nearest({-0.25f, 0.5f}, 0, TextureWrap::clamp).r, 0.0f);
  EXPECT_EQ(t.sample_nearest({-0.25f, 0.5f}, 0, TextureWrap::mirror).r, 0.0f);
  EXPECT_EQ(t.sample_nearest({1.25f, 0.5f}, 0, TextureWrap::repeat).r, 1.0f);
  EXPECT_EQ(t.sample_nearest({1.25f, 0.5f}, 0, TextureWrap::clamp).r, 3.0f);
  EXPECT_EQ(t.sample_nearest({1.25f, 0.5f}, 0, TextureWrap::mirror).r, 2.0f);
  // Mirror repeats with period 2: u = −0.875 is texel −4 → 3; u = 2.125 is texel 8 → 0.
  EXPECT_EQ(t.sample_nearest({-0.875f, 0.5f}, 0, TextureWrap::mirror).r, 3.0f);
  EXPECT_EQ(t.sample_nearest({2.125f, 0.5f}, 0, TextureWrap::mirror).r, 0.0f);
}

TEST(Texture, BilinearIsExactAtTexelCentresAndAveragesAtMidpoints) {
  const Texture t = Texture::from_image(grey_image(4, 2, [](int i, int j) { return i + 10 * j; }), TextureEncoding::linear);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 4; ++i)
      EXPECT_FLOAT_EQ(t.sample_bilinear({(i + 0.5f) / 4.0f, (j + 0.5f) / 2.0f}, 0).r, static_cast<float>(i + 10 * j));
  EXPECT_FLOAT_EQ(t.sample_bilinear({0.5f, 0.25f}, 0).r, 1.5f);    // between texels 1 and 2
  EXPECT_FLOAT_EQ(t.sample_bilinear({0.375f, 0.5f}, 0).r, 6.0f);   // texel 1, between rows 0 (1) and 1 (11)
  EXPECT_FLOAT_EQ(t.sample_bilinear({0.0f, 0.25f}, 0, TextureWrap::repeat).r, 1.5f);  // texels 3 and 0
  EXPECT_FLOAT_EQ(t.sample_bilinear({0.0f, 0.25f}, 0, TextureWrap::clamp).r, 0.0f);
}

TEST(Texture, MipChainSizesAndBoxAverages) {
  const Texture even = Texture::from_image(grey_image(8, 4, [](int, int) { return 1.0; }), TextureEncoding::linear);
  const std::array<std::array<int, 2>, 4> sizes{{{8, 4}, {4, 2}, {2, 1}, {1, 1}}};
  ASSERT_EQ(even.level_count(), 4);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(even.level(k).width, sizes[static_cast<std::size_t>(k)][0]);
    EXPECT_EQ(even.level(k).height, sizes[static_cast<std::size_t>(k)][1]);
  }
  const Texture odd = Texture::from_image(grey_image(5, 3, [](int, int) { return 1.0; }), TextureEncoding::linear);
  ASSERT_EQ(odd.level_count(), 3);  // 5×3, 2×1, 1×1
  EXPECT_EQ(odd.level(1).width, 2);
  EXPECT_EQ(odd.level(1).height, 1);
  EXPECT_FLOAT_EQ(odd.level(2).texels[0].r, 1.0f);  // a box filter keeps a constant constant
  // A 2×2 checker averages to ½ at level 1; 3 texels 0, 3, 6 box down to their mean 3.
  const Texture checker = Texture::from_image(grey_image(2, 2, [](int i, int j) { return (i + j) % 2; }), TextureEncoding::linear);
  EXPECT_FLOAT_EQ(checker.level(1).texels[0].r, 0.5f);
  const Texture three = Texture::from_image(grey_image(3, 1, [](int i, int) { return 3 * i; }), TextureEncoding::linear);
  EXPECT_FLOAT_EQ(three.level(1).texels[0].r, 3.0f);
}

TEST(Texture, LevelOfDetailAndTrilinearBlend) {
  const Texture t = Texture::from_image(grey_image(256, 256, [](int i, int j) { return (i / 3 + j / 5) % 2; }),
                                        TextureEncoding::linear);
  ASSERT_EQ(t.level_count(), 9);
  // ρ = max(|(∂u/∂x·W, ∂v/∂x·H)|, |(∂u/∂y·W, ∂v/∂y·H)|): 4 texels per pixel → λ = 2.
  EXPECT_FLOAT_EQ(t.lod({{4.0f / 256.0f, 0.0f}, {0.0f, 1.0f / 256.0f}}), 2.0f);
  EXPECT_FLOAT_EQ(t.lod({{3.0f / 256.0f, 4.0f / 256.0f}, {0.0f, 0.0f}}), std::log2(5.0f));
  const Vec2 uv(0.3f, 0.6f);
  const float rho = std::pow(2.0f, 1.25f);  // λ = 1.25: levels 1 and 2, ¾ and ¼
  const Vec3 blended = t.sample_trilinear(uv, {{rho / 256.0f, 0.0f}, {0.0f, 0.0f}});
  const Vec3 expected = 0.75f * t.sample_bilinear(uv, 1) + 0.25f * t.sample_bilinear(uv, 2);
  EXPECT_NEAR(blended.r, expected.r, 1e-6f);
  // Magnified (λ ≤ 0) and no footprint: level 0; beyond the last level: the 1×1 level.
  EXPECT_EQ(t.sample_trilinear(uv, {{0.1f / 256.0f, 0.0f}, {}}), t.sample_bilinear(uv, 0));
  EXPECT_EQ(t.sample_trilinear(uv, {}), t.sample_bilinear(uv, 0));
  EXPECT_EQ(t.sample_trilinear(uv, {{4.0f, 0.0f}, {}}), t.level(8).texels[0]);
}

// ---- loading ---------------------------------------------------------------------------------------

TEST(TextureSet, DecodesEachFileOncePerEncodingAndNamesBadFiles) {
  const auto dir = test::output_dir();
  const std::string file = (dir / "grey.png").string();
  write_image(file, Image(2, 2, Vec3(128.0f / 255.0f)), EncodeSettings{0.0f, OutputEncoding::linear});
  Scene scene;
  Material a, b;
  a.name = "a";
  a.front.diffuse_map = file;
  a.front.bump_map = file;  // the same file as data: a second, linear texture
  a.back = a.front;
  b.name = "b";
  b.front.diffuse_map = file;
  b.back = b.front;
  scene.materials = {a, b};
  const TextureSet set = load_textures(scene);
  EXPECT_EQ(set.textures.size(), 2u);
  EXPECT_EQ(set.of(0).front.diffuse, set.of(1).front.diffuse);
  EXPECT_NEAR(set.of(0).front.diffuse->texel(0, 0, 0, TextureWrap::repeat).r, 0.2158605f, 1e-6f);
  EXPECT_FLOAT_EQ(set.of(0).front.bump->texel(0, 0, 0, TextureWrap::repeat).r, 128.0f / 255.0f);
  EXPECT_FALSE(set.of(5).any());

  scene.materials[1].front.normal_map = (dir / "missing.png").string();
  try {
    load_textures(scene);
    FAIL() << "a missing texture must throw";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("missing.png"), std::string::npos) << message;
    EXPECT_NE(message.find("material \"b\" normal_map"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  write_bytes((dir / "broken.png").string(), "\x89PNG not really");
  scene.materials[1].front.normal_map = (dir / "broken.png").string();
  EXPECT_THROW(load_textures(scene), InputError);

  // "embedded:N": from the images given, else dropped with a warning.
  scene.materials[1].front.normal_map = "embedded:0";
  EXPECT_EQ(load_textures(scene).of(1).front.normal, nullptr);
  EXPECT_EQ(load_textures(scene).warnings.size(), 1u);
  const std::vector<Image> embedded{Image(1, 1, Vec3(0.5f, 0.5f, 1.0f))};
  const TextureSet with = load_textures(scene, TextureOptions{TextureFilter::trilinear, embedded});
  ASSERT_NE(with.of(1).front.normal, nullptr);
  EXPECT_EQ(with.of(1).front.normal->texel(0, 0, 0, TextureWrap::repeat), Vec3(0.5f, 0.5f, 1.0f));
}

TEST(TextureSet, SceneFilesChooseTheWrapModePerMaterialSide) {
  const Scene scene = parse_scene_json(R"({"materials": {"m": {"diffuse_map": "a.png", "wrap": "mirror",
                                                              "back": {"wrap": "clamp"}},
                                                        "n": {"diffuse_map": "a.png"}}})",
                                       "/scenes/s.json");
  EXPECT_EQ(scene.materials[0].front.wrap, TextureWrap::mirror);
  EXPECT_EQ(scene.materials[0].back.wrap, TextureWrap::clamp);
  EXPECT_EQ(scene.materials[1].front.wrap, TextureWrap::repeat);
  EXPECT_THROW(parse_scene_json(R"({"materials": {"m": {"wrap": "tile"}}})", "s.json"), InputError);
}

// ---- bump and normal mapping -----------------------------------------------------------------------

// h(u) = sin²(πu): one ridge across the texture; h'(u) = π·sin(2πu).
double ridge(double u) { return std::sin(kPiD * u) * std::sin(kPiD * u); }
double ridge_slope(double u) { return kPiD * std::sin(2.0 * kPiD * u); }

TEST(BumpMapping, SineRidgeGivesTheAnalyticGradientsNormal) {
  constexpr int kTexels = 256;
  const Texture height = Texture::from_image(grey_image(kTexels, 4, [](int i, int) { return ridge((i + 0.5) / kTexels); }),
                                             TextureEncoding::linear);
  // The plane primitive: P = (sx(u − ½), 0, sz(v − ½)), so ∂P/∂u = (sx, 0, 0), ∂P/∂v = (0, 0, sz), N = +Y
  // (with uvs mirrored against N: D = N·(Pu × Pv) < 0, which the formula must absorb).
  const float sx = 3.0f, sz = 2.0f, bump_scale = 0.2f;
  const Mesh plane = make_plane(Vec2(sx, sz), 1, 1);
  const UvFrame frame = uv_frame(plane.positions[0], plane.positions[1], plane.positions[3], plane.uvs[0], plane.uvs[1], plane.uvs[3]);
  ASSERT_TRUE(frame.valid);
  EXPECT_NEAR(glm::length(frame.dp_du - Vec3(sx, 0, 0)) + glm::length(frame.dp_dv - Vec3(0, 0, sz)), 0.0f, 1e-6f);
  double worst_degrees = 0.0;
  for (int k = 0; k <= 40; ++k) {
    const float u = 0.0125f + 0.975f * static_cast<float>(k) / 40.0f;
    const Vec2 gradient = height.height_gradient({u, 0.5f}, {}, TextureWrap::repeat, TextureFilter::trilinear);
    const Vec3 n = bump_normal(Vec3(0, 1, 0), frame.dp_du, frame.dp_dv, gradient, bump_scale);
    // The displaced surface y = s·h(u), x = sx(u − ½): its normal is normalize(−s·h'(u)/sx, 1, 0).
    const Vec3 analytic = glm::normalize(Vec3(static_cast<float>(-bump_scale * ridge_slope(u) / sx), 1.0f, 0.0f));
    worst_degrees = std::max(worst_degrees, static_cast<double>(degrees(std::acos(std::min(1.0f, glm::dot(n, analytic))))));
  }
  std::printf("[ bump     ] sine ridge: worst angle to the analytic normal %.4f degrees\n", worst_degrees);
  EXPECT_LT(worst_degrees, 0.05);
}

TEST(NormalMapping, ConstantTiltedNormalIsTheTiltedPlane) {
  // n_ts = (sin 30°, 0, cos 30°), encoded as rgb = (n + 1)/2, on the frame T = +X, N = +Y (w = −1, so
  // B = w·(N × T) = +Z): the normal of the plane tilted by 30° toward T, cos 30°·N + sin 30°·T.
  const Vec3 ts(0.5f, 0.0f, std::sqrt(3.0f) / 2.0f);
  const Vec3 rgb = (ts + 1.0f) * 0.5f;
  const Vec3 n = normal_mapped(Vec3(0, 1, 0), Vec4(1, 0, 0, -1), rgb);
  EXPECT_NEAR(glm::length(n - Vec3(0.5f, std::sqrt(3.0f) / 2.0f, 0.0f)), 0.0f, 1e-6f);
  // The bitangent follows w: the green channel tilts toward B = w·(N × T).
  const Vec3 green_up = normal_mapped(Vec3(0, 1, 0), Vec4(1, 0, 0, 1), (Vec3(0.0f, 0.6f, 0.8f) + 1.0f) * 0.5f);
  EXPECT_NEAR(glm::length(green_up - Vec3(0.0f, 0.8f, -0.6f)), 0.0f, 1e-6f);  // N × T = +Y × +X = −Z
  // An unnormalised, non-orthogonal interpolated tangent is made orthogonal first.
  const Vec3 skew = normal_mapped(Vec3(0, 1, 0), Vec4(2, 0.7f, 0, -1), rgb);
  EXPECT_NEAR(glm::length(skew - n), 0.0f, 1e-6f);
}

TEST(TexturedShading, VertexColourAndDiffuseMapScaleAmbientAndDiffuseOnly) {
  Material m;
  m.front.ambient = Vec3(0.2f);
  m.front.diffuse = Vec3(0.8f);
  m.front.specular = Vec3(0.5f);
  m.front.emission = Vec3(0.1f);
  m.front.shininess = 10.0f;
  const Texture texture = Texture::from_image(Image(1, 1, Vec3(0.5f)), TextureEncoding::linear);
  SurfaceTextures maps;
  maps.diffuse = &texture;
  SurfaceAttributes a;
  a.colour = Vec3(1.0f, 0.5f, 0.25f);
  const TexturedSide side = apply_textures(m.front, maps, a, Vec3(0, 0, 1));
  EXPECT_EQ(side.colours.diffuse, Vec3(0.8f) * Vec3(0.5f, 0.25f, 0.125f));
  EXPECT_EQ(side.colours.ambient, Vec3(0.2f) * Vec3(0.5f, 0.25f, 0.125f));
  EXPECT_EQ(side.colours.specular, Vec3(0.5f));
  EXPECT_EQ(side.colours.emission, Vec3(0.1f));
  // The split halves add up to the whole.
  const std::vector<ShadingLight> lights{to_shading_light(Light{PointLight{Vec3(1, 2, 3), 50.0f, Vec3(1.0f)}})};
  ShadingContext context;
  context.lights = lights;
  context.eye = Vec3(0, 0, 4);
  context.model = LightingModel::phong;
  const SplitColour split = shade_split(context, Vec3(0.0f), Vec3(0, 0, 1), side.colours);
  const Vec3 whole = shade_side(context, Vec3(0.0f), Vec3(0, 0, 1), side.colours);
  EXPECT_NEAR(glm::length(split.modulated + split.added - whole), 0.0f, 1e-6f);
}

}  // namespace
