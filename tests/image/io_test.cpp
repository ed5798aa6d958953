// Tests of image/io: format by extension, round trips through every format, the on-disk layout of
// PFM, atomic writes, and malformed files (always an InputError, never a crash).
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <spng.h>
#include <zlib.h>

#include "shadelab/core/error.hpp"
#include "shadelab/image/encode.hpp"
#include "shadelab/image/io.hpp"
#include "support/support.hpp"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

const EncodeSettings kLinear{0.0f, OutputEncoding::linear};

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::vector<std::string> folder_entries(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename().string());
  return names;
}

// A 4×3 image with 8-bit-exact values, every pixel different, the top row distinct.
Image eight_bit_image() {
  Image image(4, 3);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      image.at(x, y) = Vec3(static_cast<float>(17 * x + 3 * y), static_cast<float>(255 - 40 * y),
                            static_cast<float>(60 * x + y)) / 255.0f;
  return image;
}

void expect_same_pixels(const Image& expected, const Image& actual, float tolerance = 0.0f) {
  ASSERT_EQ(actual.width, expected.width);
  ASSERT_EQ(actual.height, expected.height);
  for (int y = 0; y < expected.height; ++y)
    for (int x = 0; x < expected.width; ++x)
      for (int c = 0; c < 3; ++c) {
        if (tolerance == 0.0f)
          EXPECT_EQ(actual.at(x, y)[c], expected.at(x, y)[c]) << "pixel (" << x << ", " << y << ") channel " << c;
        else
          EXPECT_NEAR(actual.at(x, y)[c], expected.at(x, y)[c], tolerance)
              << "pixel (" << x << ", " << y << ") channel " << c;
      }
}

// A read that must fail with an InputError naming the file.
void expect_read_error(const fs::path& path) {
  try {
    (void)read_image(path.string());
    ADD_FAILURE() << "read_image accepted " << path << " (" << fs::file_size(path) << " bytes)";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_FALSE(e.message().empty());
  }
}

// ---- format by extension -------------------------------------------------------------------------

TEST(ImageFormat, ByExtensionCaseInsensitive) {
  EXPECT_EQ(image_format_for("a.png"), ImageFormat::png);
  EXPECT_EQ(image_format_for("dir.x/A.PNG"), ImageFormat::png);
  EXPECT_EQ(image_format_for("b.Ppm"), ImageFormat::ppm);
  EXPECT_EQ(image_format_for("c.pfm"), ImageFormat::pfm);
  EXPECT_EQ(image_format_for("/tmp/d.EXR"), ImageFormat::exr);
}

TEST(ImageFormat, UnknownExtensionIsAnInputError) {
  try {
    image_format_for("out/picture.xyz");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "out/picture.xyz");
    EXPECT_EQ(e.message(), "unsupported image format '.xyz'; expected .png, .ppm, .pfm or .exr");
  }
  EXPECT_THROW(image_format_for("noextension"), InputError);
  const fs::path dir = test::output_dir();
  EXPECT_THROW(write_image((dir / "x.jpg").string(), Image(1, 1)), InputError);
  EXPECT_TRUE(folder_entries(dir).empty());
}

// ---- PFM -------------------------------------------------------------------------------------------

TEST(Pfm, RoundTripIsBitExactIncludingValuesAboveOne) {
  Image image(3, 2);
  image.at(0, 0) = Vec3(1.0f, 2.5f, 1e6f);       // top row: values above 1
  image.at(1, 0) = Vec3(-0.25f, 0.0f, 1e-30f);   // negative, zero, denormal-ish small
  image.at(2, 0) = Vec3(0.1f, 0.2f, 0.3f);
  image.at(0, 1) = Vec3(0.7f, 0.8f, 0.9f);       // bottom row
  image.at(1, 1) = Vec3(3.14159f, 65504.0f, 70000.0f);
  image.at(2, 1) = Vec3(1.0f / 3.0f, 2.0f / 3.0f, 0.999999f);
  const fs::path path = test::output_dir() / "round.pfm";
  write_image(path.string(), image, kLinear);
  expect_same_pixels(image, read_image(path.string()));
}

TEST(Pfm, RowsAreStoredBottomToTop) {
  Image image(2, 2, Vec3(0.0f));
  image.at(0, 0) = Vec3(9.0f, 8.0f, 7.0f);  // top-left: distinct
  image.at(0, 1) = Vec3(1.0f, 2.0f, 3.0f);  // bottom-left
  const fs::path path = test::output_dir() / "rows.pfm";
  write_image(path.string(), image, kLinear);

  const std::string bytes = read_bytes(path);
  const std::string header = "PF\n2 2\n-1.0\n";
  ASSERT_EQ(bytes.size(), header.size() + 2 * 2 * 3 * 4);
  EXPECT_EQ(bytes.substr(0, header.size()), header);
  auto stored = [&](std::size_t i) {  // the i-th stored float, little-endian
    std::uint32_t bits = 0;
    for (int b = 0; b < 4; ++b)
      bits |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[header.size() + 4 * i + b])) << (8 * b);
    float f;
    std::memcpy(&f, &bits, 4);
    return f;
  };
  // The first stored row is the bottom of the picture, the last the top.
  EXPECT_EQ(stored(0), 1.0f);
  EXPECT_EQ(stored(1), 2.0f);
  EXPECT_EQ(stored(2), 3.0f);
  EXPECT_EQ(stored(6), 9.0f);
  EXPECT_EQ(stored(7), 8.0f);
  EXPECT_EQ(stored(8), 7.0f);
}

TEST(Pfm, ReadsBigEndianAndGrey) {
  const fs::path dir = test::output_dir();
  // Big-endian (positive scale), 1×2 colour: bottom row stored first.
  std::string big = "PF\n1 2\n1.0\n";
  auto be = [](float f) {
    std::uint32_t bits;
    std::memcpy(&bits, &f, 4);
    std::string s;
    for (int b = 3; b >= 0; --b) s.push_back(static_cast<char>((bits >> (8 * b)) & 0xFF));
    return s;
  };
  big += be(0.5f) + be(1.5f) + be(2.5f);  // bottom
  big += be(4.0f) + be(5.0f) + be(6.0f);  // top
  write_bytes(dir / "big.pfm", big);
  const Image image = read_image((dir / "big.pfm").string());
  ASSERT_EQ(image.width, 1);
  ASSERT_EQ(image.height, 2);
  EXPECT_EQ(image.at(0, 0), Vec3(4.0f, 5.0f, 6.0f));
  EXPECT_EQ(image.at(0, 1), Vec3(0.5f, 1.5f, 2.5f));

  // Grey "Pf", little-endian.
  std::string grey = "Pf\n2 1\n-1\n";
  for (float f : {0.25f, 3.0f}) grey.append(reinterpret_cast<const char*>(&f), 4);
  write_bytes(dir / "grey.pfm", grey);
  const Image g = read_image((dir / "grey.pfm").string());
  EXPECT_EQ(g.at(0, 0), Vec3(0.25f));
  EXPECT_EQ(g.at(1, 0), Vec3(3.0f));
}

// ---- PPM -------------------------------------------------------------------------------------------

TEST(Ppm, RoundTripIsExactForEightBitValues) {
  const Image image = eight_bit_image();
  const fs::path path = test::output_dir() / "round.ppm";
  write_image(path.string(), image, kLinear);
  EXPECT_EQ(read_bytes(path).substr(0, 11), "P6\n4 3\n255\n");
  expect_same_pixels(image, read_image(path.string()));
}

TEST(Ppm, SrgbEncodingIsWhatIsStored) {
  const Image image(1, 1, Vec3(0.5f, 0.0f, 2.0f));
  const fs::path path = test::output_dir() / "srgb.ppm";
  write_image(path.string(), image);  // default: srgb
  const Image back = read_image(path.string());
  EXPECT_EQ(back.at(0, 0).x, static_cast<float>(quantize_8bit(linear_to_srgb(0.5f))) / 255.0f);  // 188
  EXPECT_EQ(back.at(0, 0).y, 0.0f);
  EXPECT_EQ(back.at(0, 0).z, 1.0f);  // 8-bit formats clamp
}

TEST(Ppm, ReadsAsciiSixteenBitAndComments) {
  const fs::path dir = test::output_dir();
  write_bytes(dir / "ascii.ppm", "P3\n# a comment\n2 1 # width height\n15\n0 15 5\n 15 0 3\n");
  const Image ascii = read_image((dir / "ascii.ppm").string());
  ASSERT_EQ(ascii.width, 2);
  EXPECT_EQ(ascii.at(0, 0), Vec3(0.0f, 1.0f, 5.0f / 15.0f));
  EXPECT_EQ(ascii.at(1, 0), Vec3(1.0f, 0.0f, 3.0f / 15.0f));

  std::string sixteen = "P6\n1 1\n65535\n";
  for (int v : {0xFFFF, 0x8000, 0x0001}) {
    sixteen.push_back(static_cast<char>(v >> 8));
    sixteen.push_back(static_cast<char>(v & 0xFF));
  }
  write_bytes(dir / "sixteen.ppm", sixteen);
  const Image wide = read_image((dir / "sixteen.ppm").string());
  EXPECT_EQ(wide.at(0, 0), Vec3(1.0f, 32768.0f / 65535.0f, 1.0f / 65535.0f));
}

// ---- PNG -------------------------------------------------------------------------------------------

TEST(Png, RoundTripIsExactForEightBitValues) {
  const Image image = eight_bit_image();
  const fs::path path = test::output_dir() / "round.png";
  write_image(path.string(), image, kLinear);
  const Image back = read_image(path.string());
  expect_same_pixels(image, back);
  EXPECT_FALSE(back.has_alpha());
}

TEST(Png, KeepsAlpha) {
  Image image = eight_bit_image();
  image.alpha.resize(image.pixels.size());
  for (std::size_t i = 0; i < image.alpha.size(); ++i) image.alpha[i] = static_cast<float>(20 * i) / 255.0f;
  const fs::path path = test::output_dir() / "alpha.png";
  write_image(path.string(), image, kLinear);
  const Image back = read_image(path.string());
  expect_same_pixels(image, back);
  ASSERT_TRUE(back.has_alpha());
  EXPECT_EQ(back.alpha, image.alpha);
}

// Noise in every channel: each byte value appears and no filter can predict it, so the compressed
// stream is larger than one IDAT chunk (1 MiB) and the rows span several parallel work items.
std::vector<std::uint8_t> noise_bytes(std::size_t count) {
  std::vector<std::uint8_t> bytes(count);
  std::uint32_t state = 12345u;
  for (std::uint8_t& b : bytes) {
    state = state * 1664525u + 1013904223u;  // Numerical Recipes' LCG
    b = static_cast<std::uint8_t>(state >> 24);
  }
  return bytes;
}

Image image_of_bytes(int width, int height, int channels, const std::vector<std::uint8_t>& bytes) {
  Image image(width, height);
  if (channels == 4) image.alpha.resize(image.pixels.size());
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const std::uint8_t* px = &bytes[i * static_cast<std::size_t>(channels)];
    image.pixels[i] = Vec3(px[0], px[1], px[2]) / 255.0f;
    if (channels == 4) image.alpha[i] = static_cast<float>(px[3]) / 255.0f;
  }
  return image;
}

// libspng's decode of a PNG file to 8-bit samples (RGB8 or RGBA8), checking every CRC on the way.
std::vector<std::uint8_t> decode_with_spng(const std::string& bytes, int channels, int& width, int& height) {
  spng_ctx* ctx = spng_ctx_new(0);
  EXPECT_EQ(spng_set_png_buffer(ctx, bytes.data(), bytes.size()), 0);
  spng_ihdr ihdr{};
  EXPECT_EQ(spng_get_ihdr(ctx, &ihdr), 0);
  width = static_cast<int>(ihdr.width);
  height = static_cast<int>(ihdr.height);
  const int format = channels == 4 ? SPNG_FMT_RGBA8 : SPNG_FMT_RGB8;
  std::size_t size = 0;
  EXPECT_EQ(spng_decoded_image_size(ctx, format, &size), 0);
  std::vector<std::uint8_t> samples(size);
  const int error = spng_decode_image(ctx, samples.data(), samples.size(), format, 0);
  EXPECT_EQ(error, 0) << spng_strerror(error);
  spng_ctx_free(ctx);
  return samples;
}

TEST(Png, NoiseDecodesExactlyWithStbAndWithLibspng) {
  for (const int channels : {3, 4}) {
    SCOPED_TRACE(channels == 4 ? "RGBA" : "RGB");
    const int width = 701, height = 523;  // odd sizes: rows of odd length, a last partial block of rows
    const std::vector<std::uint8_t> bytes = noise_bytes(static_cast<std::size_t>(width * height * channels));
    const Image image = image_of_bytes(width, height, channels, bytes);
    const fs::path path = test::output_dir() / (channels == 4 ? "noise-rgba.png" : "noise-rgb.png");
    write_image(path.string(), image, kLinear);

    const Image by_stb = read_image(path.string());
    expect_same_pixels(image, by_stb);
    EXPECT_EQ(by_stb.has_alpha(), channels == 4);
    if (channels == 4) {
      EXPECT_EQ(by_stb.alpha, image.alpha);
    }

    int w = 0, h = 0;
    const std::vector<std::uint8_t> by_spng = decode_with_spng(read_bytes(path), channels, w, h);
    EXPECT_EQ(w, width);
    EXPECT_EQ(h, height);
    EXPECT_TRUE(by_spng == bytes) << "libspng decoded other bytes than were written";
  }
}

// The encoder's layout: IHDR, IDAT chunks of at most 1 MiB, IEND; every row Sub-filtered (type 1).
TEST(Png, EveryRowIsSubFilteredAndIdatComesInChunksOfAMebibyte) {
  const int width = 640, height = 600;
  const Image image = image_of_bytes(width, height, 3, noise_bytes(static_cast<std::size_t>(width * height * 3)));
  const fs::path path = test::output_dir() / "layout.png";
  write_image(path.string(), image, kLinear);
  const std::string file = read_bytes(path);
  ASSERT_EQ(file.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  std::vector<std::string> types;
  std::vector<std::size_t> idat_sizes;
  std::string stream;
  for (std::size_t at = 8; at + 12 <= file.size();) {
    const auto* p = reinterpret_cast<const unsigned char*>(file.data() + at);
    const std::size_t length = (std::size_t{p[0]} << 24) | (std::size_t{p[1]} << 16) | (std::size_t{p[2]} << 8) | p[3];
    types.push_back(file.substr(at + 4, 4));
    if (types.back() == "IDAT") {
      idat_sizes.push_back(length);
      stream += file.substr(at + 8, length);
    }
    at += 12 + length;
  }
  ASSERT_GE(types.size(), 4u);
  EXPECT_EQ(types.front(), "IHDR");
  EXPECT_EQ(types.back(), "IEND");
  ASSERT_GE(idat_sizes.size(), 2u);  // the noise does not compress: 1.15 MB of rows
  for (std::size_t i = 0; i + 1 < idat_sizes.size(); ++i) EXPECT_EQ(idat_sizes[i], std::size_t{1} << 20);

  const std::size_t stride = 1 + static_cast<std::size_t>(width) * 3;
  std::vector<unsigned char> rows(stride * static_cast<std::size_t>(height));
  uLongf rows_size = rows.size();
  ASSERT_EQ(uncompress(rows.data(), &rows_size, reinterpret_cast<const Bytef*>(stream.data()), stream.size()), Z_OK);
  ASSERT_EQ(rows_size, rows.size());
  for (int y = 0; y < height; ++y) EXPECT_EQ(rows[static_cast<std::size_t>(y) * stride], 1) << "row " << y;
}

// ---- EXR -------------------------------------------------------------------------------------------

TEST(Exr, RoundTripWithinHalfPrecision) {
  Image image(5, 4);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      image.at(x, y) = Vec3(0.1f * static_cast<float>(x), 3.0f * static_cast<float>(y) + 0.37f, 100.0f / (1.0f + x + y));
  const fs::path path = test::output_dir() / "round.exr";
  write_image(path.string(), image, kLinear);
  const Image back = read_image(path.string());
  ASSERT_EQ(back.width, image.width);
  ASSERT_EQ(back.height, image.height);
  EXPECT_FALSE(back.has_alpha());
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float v = image.pixels[i][c];
      EXPECT_NEAR(back.pixels[i][c], v, std::abs(v) * (1.0f / 1024.0f) + 1e-7f) << i << " " << c;  // half: 11 bits
    }
}

TEST(Exr, KeepsAlpha) {
  Image image(2, 2, Vec3(0.5f, 1.5f, 0.25f));
  image.alpha = {0.0f, 0.25f, 0.5f, 1.0f};
  const fs::path path = test::output_dir() / "alpha.exr";
  write_image(path.string(), image, kLinear);
  const Image back = read_image(path.string());
  expect_same_pixels(image, back);  // all exactly representable in half
  ASSERT_TRUE(back.has_alpha());
  EXPECT_EQ(back.alpha, image.alpha);
}

// ---- atomic writes ---------------------------------------------------------------------------------

TEST(AtomicWrite, MissingFolderThrowsAndLeavesNothing) {
  const fs::path dir = test::output_dir();
  const fs::path missing = dir / "no" / "such" / "folder" / "out.png";
  try {
    write_image(missing.string(), Image(2, 2));
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), missing.string());
    EXPECT_NE(e.message().find("does not exist"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(folder_entries(dir).empty());
}

TEST(AtomicWrite, ReplacesAnExistingFileAndLeavesNoTemporaries) {
  const fs::path dir = test::output_dir();
  const fs::path path = dir / "out.ppm";
  write_bytes(path, "old contents");
  write_image(path.string(), Image(1, 1, Vec3(1.0f)), kLinear);
  EXPECT_EQ(read_bytes(path), std::string("P6\n1 1\n255\n\xFF\xFF\xFF", 14));
  write_file_atomically(path.string(), "new");
  EXPECT_EQ(read_bytes(path), "new");
  EXPECT_EQ(folder_entries(dir), std::vector<std::string>{"out.ppm"});
}

TEST(AtomicWrite, OverADirectoryFailsAndCleansUp) {
  const fs::path dir = test::output_dir();
  fs::create_directory(dir / "taken.png");
  EXPECT_THROW(write_image((dir / "taken.png").string(), Image(1, 1)), InputError);
  EXPECT_EQ(folder_entries(dir), std::vector<std::string>{"taken.png"});
  EXPECT_TRUE(fs::is_directory(dir / "taken.png"));
}

TEST(WriteImage, EmptyImageIsAnInputError) {
  const fs::path dir = test::output_dir();
  EXPECT_THROW(write_image((dir / "empty.png").string(), Image()), InputError);
  EXPECT_TRUE(folder_entries(dir).empty());
}

// ---- malformed files -------------------------------------------------------------------------------

TEST(MalformedFiles, MissingAndEmpty) {
  const fs::path dir = test::output_dir();
  try {
    (void)read_image((dir / "missing.png").string());
    ADD_FAILURE() << "no exception for a missing file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir / "missing.png").string());
  }
  write_bytes(dir / "empty.png", "");
  expect_read_error(dir / "empty.png");
  write_bytes(dir / "garbage.png", "this is not an image at all, just text");
  expect_read_error(dir / "garbage.png");
}

// Every prefix of a valid file (cut anywhere in header or data) must be refused cleanly.
// `harmless_tail` bytes at the end may go missing without harm (a PNG's IEND chunk: stb_image stops at its
// type and never reads the CRC after it, and all pixels are there by then).
void expect_every_truncation_refused(const fs::path& dir, const std::string& name, const Image& image, int step = 1,
                                     std::size_t harmless_tail = 0) {
  const fs::path full = dir / name;
  write_image(full.string(), image, kLinear);
  const std::string bytes = read_bytes(full);
  const fs::path cut = dir / ("cut-" + name);
  for (std::size_t n = 0; n + harmless_tail < bytes.size(); n += static_cast<std::size_t>(step)) {
    write_bytes(cut, bytes.substr(0, n));
    SCOPED_TRACE(name + " cut to " + std::to_string(n) + " of " + std::to_string(bytes.size()) + " bytes");
    expect_read_error(cut);
  }
}

TEST(MalformedFiles, TruncatedPpmPfmPng) {
  const fs::path dir = test::output_dir();
  const Image image = eight_bit_image();
  expect_every_truncation_refused(dir, "t.ppm", image);
  expect_every_truncation_refused(dir, "t.pfm", image);
  expect_every_truncation_refused(dir, "t.png", image, 1, 4);
}

TEST(MalformedFiles, BadHeaders) {
  const fs::path dir = test::output_dir();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"zero-width.ppm", "P6\n0 1\n255\n\x01\x02\x03"},
      {"negative.ppm", "P6\n-1 1\n255\n\x01\x02\x03"},
      {"maxval0.ppm", "P6\n1 1\n0\n\x01\x02\x03"},
      {"maxval-big.ppm", "P6\n1 1\n70000\n\x01\x02\x03"},
      {"not-a-number.ppm", "P6\nabc 1\n255\n\x01\x02\x03"},
      {"huge.ppm", "P6\n100000 100000\n255\n\x01\x02\x03"},
      {"claims-more.ppm", "P6\n1000 1000\n255\n\x01\x02\x03"},
      {"sample-over.ppm", "P3\n1 1\n10\n1 2 11\n"},
      {"ascii-short.ppm", "P3\n2 2\n255\n1 2 3 4 5 6 7 8\n"},
      {"huge.pfm", "PF\n60000 60000\n-1.0\n\x01\x02\x03"},
      {"claims-more.pfm", "PF\n1000 1000\n-1.0\n\x01\x02\x03\x04"},
      {"scale0.pfm", std::string("PF\n1 1\n0.0\n") + std::string(12, '\0')},
      {"scale-nan.pfm", std::string("PF\n1 1\nnan\n") + std::string(12, '\0')},
      {"no-space.pfm", "PF\n1 1\n-1.0"},
      {"garbage.exr", std::string("\x76\x2f\x31\x01", 4) + std::string(64, '\x7f')},
      {"truncated.png", std::string("\x89PNG\r\n\x1a\n", 8) + std::string(30, '\0')},
  };
  for (const auto& [name, bytes] : cases) {
    SCOPED_TRACE(name);
    write_bytes(dir / name, bytes);
    expect_read_error(dir / name);
  }
}

TEST(MalformedFiles, TruncatedExr) {
  const fs::path dir = test::output_dir();
  Image image(8, 4, Vec3(0.5f, 2.0f, 0.25f));
  expect_every_truncation_refused(dir, "t.exr", image, 3);
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

TEST(ImageIo, ANonFinitePixelIsNeverWrittenInAnyFormat) {
  const std::filesystem::path dir = test::output_dir();
  for (const char* name : {"nan.png", "nan.pfm", "nan.exr", "nan.ppm"}) {
    Image image(4, 4, Vec3(0.5f));
    image.pixels[5] = Vec3(std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f);
    image.pixels[6] = Vec3(std::numeric_limits<float>::infinity());
    const std::string path = (dir / name).string();
    try {
      write_image(path, image);
      ADD_FAILURE() << name << " was written";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("2 values are not finite"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(path)) << name;
  }
  // An exposure that takes finite values past the float range is caught the same way.
  EXPECT_THROW(write_image((dir / "bright.pfm").string(), Image(2, 2, Vec3(3e38f)), EncodeSettings{64.0f, {}}), InputError);
}

}  // namespace
}  // namespace shadelab
