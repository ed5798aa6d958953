// image/io.cpp — owns reading and writing image files (.png .ppm .pfm .exr, plus what stb reads).
//
// Writing: encode (encode.cpp), serialise into memory, then write_file_atomically, so a failure
// never leaves a half-written file. Reading: the format is recognised by the file's first bytes,
// not its name, and every header field is checked against the file's length before anything is
// allocated, so a malformed or hostile file is an InputError, never a crash or a huge allocation.
#include "shadelab/image/io.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cassert>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <string_view>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <libdeflate.h>
#include <stb_image.h>
#include <tinyexr.h>

#include "shadelab/core/error.hpp"
#include "shadelab/core/input.hpp"
#include "shadelab/core/parallel.hpp"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

// Sizes beyond these are refused before allocating: 32768 on a side, 2^28 pixels (3 GiB as floats).
constexpr long long kMaxSide = 32768;
constexpr long long kMaxPixels = 1LL << 28;

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw InputError(path, "", what); }

// Checked on the header's size, before anything is decoded: a small file can declare a huge image.
void check_dimensions(const std::string& path, long long width, long long height) {
  if (width < 1 || height < 1)
    fail(path, "image size " + std::to_string(width) + "x" + std::to_string(height) + " is empty");
  if (width > kMaxSide || height > kMaxSide || width * height > kMaxPixels)
    fail(path, "image size " + std::to_string(width) + "x" + std::to_string(height) + " is too large (at most " +
                   std::to_string(kMaxSide) + " on a side and " + std::to_string(kMaxPixels) + " pixels)");
  check_budget(path, "image size " + std::to_string(width) + "x" + std::to_string(height) + " (in pixels)",
               static_cast<std::uint64_t>(width * height), input_limits().texture_pixels, "--max-texture-pixels");
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool alpha_usable(const Image& image) { return image.has_alpha() && image.alpha.size() == image.pixels.size(); }

// ---- little-endian floats (PFM) --------------------------------------------------------------

void append_float_le(std::string& out, float value) {
  auto bits = std::bit_cast<std::uint32_t>(value);
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((bits >> (8 * i)) & 0xFFu));
}

float read_float(const unsigned char* p, bool little_endian) {
  std::uint32_t bits = 0;
  for (int i = 0; i < 4; ++i) {
    const int shift = little_endian ? 8 * i : 8 * (3 - i);
    bits |= static_cast<std::uint32_t>(p[i]) << shift;
  }
  return std::bit_cast<float>(bits);
}

// ---- encoders: an encoded float image → the bytes of a file -------------------------------------

// PNG: 8-bit RGB or RGBA, every row with the Sub filter, one zlib stream from libdeflate at level
// kPngLevel. Sub (each byte minus the same channel of the pixel to its left) is the cheapest filter
// and, on rendered pictures, as small as libpng's per-row choice among all five (docs/performance.md,
// "The whole command"); level 4 is where libdeflate stops buying much size for its time.
// Rows are quantised and filtered in parallel: each row depends only on itself.
constexpr int kPngLevel = 4;

void append_be32(std::string& out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((value >> shift) & 0xFFu));
}

// A chunk: length, type, data, then the CRC-32 of type and data.
void append_png_chunk(std::string& out, const char type[4], const std::uint8_t* data, std::size_t size) {
  append_be32(out, static_cast<std::uint32_t>(size));
  const std::size_t type_at = out.size();
  out.append(type, 4);
  if (size > 0) out.append(reinterpret_cast<const char*>(data), size);
  const auto* crc_from = reinterpret_cast<const std::uint8_t*>(out.data() + type_at);
  append_be32(out, libdeflate_crc32(0, crc_from, 4 + size));
}

std::string encode_png(const std::string& path, const Image& encoded) {
  const std::size_t channels = alpha_usable(encoded) ? 4 : 3;
  const auto width = static_cast<std::size_t>(encoded.width), height = static_cast<std::size_t>(encoded.height);
  const std::size_t stride = 1 + width * channels;  // the filter-type byte, then the row
  std::vector<std::uint8_t> rows(stride * height);
  constexpr std::size_t kRowsPerItem = 16;
  parallel_for((height + kRowsPerItem - 1) / kRowsPerItem, 0, [&](std::size_t item) {
    for (std::size_t y = item * kRowsPerItem; y < std::min(height, (item + 1) * kRowsPerItem); ++y) {
      std::uint8_t* row = &rows[y * stride];
      std::uint8_t* bytes = row + 1;
      for (std::size_t x = 0; x < width; ++x) {
        const std::size_t i = y * width + x;
        std::uint8_t* px = bytes + x * channels;
        for (int c = 0; c < 3; ++c) px[c] = quantize_8bit(encoded.pixels[i][c]);
        if (channels == 4) px[3] = quantize_8bit(encoded.alpha[i]);
      }
      // Sub: Filt(x) = Orig(x) − Orig(x − bpp) mod 256, right to left so Orig(x − bpp) is still there.
      for (std::size_t k = width * channels; k-- > channels;) bytes[k] = static_cast<std::uint8_t>(bytes[k] - bytes[k - channels]);
      row[0] = 1;
    }
  });

  const std::unique_ptr<libdeflate_compressor, void (*)(libdeflate_compressor*)> compressor(
      libdeflate_alloc_compressor(kPngLevel), libdeflate_free_compressor);
  if (!compressor) fail(path, "PNG encoding failed: out of memory");
  std::vector<std::uint8_t> idat(libdeflate_zlib_compress_bound(compressor.get(), rows.size()));
  const std::size_t idat_size = libdeflate_zlib_compress(compressor.get(), rows.data(), rows.size(), idat.data(), idat.size());
  if (idat_size == 0) fail(path, "PNG encoding failed");

  std::string out("\x89PNG\r\n\x1a\n", 8);
  out.reserve(8 + 25 + idat_size + 12 * (idat_size / (1 << 20) + 1) + 12);
  std::uint8_t header[13] = {};
  for (int i = 0; i < 4; ++i) {
    header[i] = static_cast<std::uint8_t>(width >> (24 - 8 * i));
    header[4 + i] = static_cast<std::uint8_t>(height >> (24 - 8 * i));
  }
  header[8] = 8;                       // bits per sample
  header[9] = channels == 4 ? 6 : 2;   // colour type: RGBA or RGB; compression, filter, interlace 0
  append_png_chunk(out, "IHDR", header, sizeof header);
  constexpr std::size_t kIdatChunk = 1 << 20;  // any split is valid; 1 MiB keeps each length small
  for (std::size_t at = 0; at < idat_size; at += kIdatChunk)
    append_png_chunk(out, "IDAT", idat.data() + at, std::min(kIdatChunk, idat_size - at));
  append_png_chunk(out, "IEND", nullptr, 0);
  return out;
}

std::string encode_ppm(const Image& encoded) {
  std::string out = "P6\n" + std::to_string(encoded.width) + " " + std::to_string(encoded.height) + "\n255\n";
  out.reserve(out.size() + 3 * encoded.pixels.size());
  for (const Vec3& p : encoded.pixels)
    for (int c = 0; c < 3; ++c) out.push_back(static_cast<char>(quantize_8bit(p[c])));
  return out;
}

// PFM: a negative scale says little-endian; rows are stored from the bottom of the picture up.
std::string encode_pfm(const Image& encoded) {
  std::string out = "PF\n" + std::to_string(encoded.width) + " " + std::to_string(encoded.height) + "\n-1.0\n";
  out.reserve(out.size() + 12 * encoded.pixels.size());
  for (int y = encoded.height - 1; y >= 0; --y)
    for (int x = 0; x < encoded.width; ++x)
      for (int c = 0; c < 3; ++c) append_float_le(out, encoded.at(x, y)[c]);
  return out;
}

// EXR: half-float channels, ZIP-compressed, named in the alphabetical order readers expect.
std::string encode_exr(const std::string& path, const Image& encoded) {
  const bool alpha = alpha_usable(encoded);
  const std::vector<std::string> names = alpha ? std::vector<std::string>{"A", "B", "G", "R"}
                                               : std::vector<std::string>{"B", "G", "R"};
  const int channel_count = static_cast<int>(names.size());
  std::vector<std::vector<float>> planes(names.size(), std::vector<float>(encoded.pixels.size()));
  for (std::size_t i = 0; i < encoded.pixels.size(); ++i) {
    const Vec3& p = encoded.pixels[i];
    const std::size_t first = alpha ? 1 : 0;
    if (alpha) planes[0][i] = encoded.alpha[i];
    planes[first + 0][i] = p.b;
    planes[first + 1][i] = p.g;
    planes[first + 2][i] = p.r;
  }
  std::vector<unsigned char*> plane_pointers;
  for (auto& plane : planes) plane_pointers.push_back(reinterpret_cast<unsigned char*>(plane.data()));

  std::vector<EXRChannelInfo> channel_info(names.size());
  std::vector<int> pixel_types(names.size(), TINYEXR_PIXELTYPE_FLOAT);
  std::vector<int> requested_types(names.size(), TINYEXR_PIXELTYPE_HALF);
  for (std::size_t c = 0; c < names.size(); ++c) {
    std::memset(&channel_info[c], 0, sizeof(EXRChannelInfo));
    std::strncpy(channel_info[c].name, names[c].c_str(), sizeof(channel_info[c].name) - 1);
  }

  EXRHeader header;
  InitEXRHeader(&header);
  header.num_channels = channel_count;
  header.channels = channel_info.data();
  header.pixel_types = pixel_types.data();
  header.requested_pixel_types = requested_types.data();
  header.compression_type = TINYEXR_COMPRESSIONTYPE_ZIP;

  EXRImage image;
  InitEXRImage(&image);
  image.num_channels = channel_count;
  image.images = plane_pointers.data();
  image.width = encoded.width;
  image.height = encoded.height;

  // The header's arrays are ours (vectors), so FreeEXRHeader must not be called on it.
  unsigned char* memory = nullptr;
  const char* error = nullptr;
  const std::size_t size = SaveEXRImageToMemory(&image, &header, &memory, &error);
  if (size == 0 || !memory) {
    const std::string reason = error ? error : "unknown error";
    if (error) FreeEXRErrorMessage(error);
    std::free(memory);
    fail(path, "EXR encoding failed: " + reason);
  }
  std::string out(reinterpret_cast<const char*>(memory), size);
  std::free(memory);
  return out;
}

// ---- decoders: the bytes of a file → a linear float image ---------------------------------------

std::string read_whole_file(const std::string& path) { return read_input_file(path); }

Image decode_with_stb(const std::string& path, const std::string& bytes) {
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) fail(path, "file too large");
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  const int length = static_cast<int>(bytes.size());
  int width = 0, height = 0, components = 0;
  if (!stbi_info_from_memory(data, length, &width, &height, &components))
    fail(path, std::string("not a readable image: ") + stbi_failure_reason());
  check_dimensions(path, width, height);
  const int wanted = components == 2 || components == 4 ? 4 : 3;

  Image image(width, height);
  if (wanted == 4) image.alpha.resize(image.pixels.size());
  // Dividing (not multiplying by 1/max) makes v/255 come back exactly as written.
  auto store = [&](auto* samples, float max_value) {
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
      const auto* px = samples + i * static_cast<std::size_t>(wanted);
      image.pixels[i] = Vec3(static_cast<float>(px[0]), static_cast<float>(px[1]), static_cast<float>(px[2])) / max_value;
      if (wanted == 4) image.alpha[i] = static_cast<float>(px[3]) / max_value;
    }
  };
  int w = 0, h = 0, n = 0;
  if (stbi_is_hdr_from_memory(data, length)) {
    std::unique_ptr<float, void (*)(void*)> samples(stbi_loadf_from_memory(data, length, &w, &h, &n, wanted), stbi_image_free);
    if (!samples) fail(path, std::string("cannot decode the image: ") + stbi_failure_reason());
    store(samples.get(), 1.0f);
  } else if (stbi_is_16_bit_from_memory(data, length)) {
    std::unique_ptr<stbi_us, void (*)(void*)> samples(stbi_load_16_from_memory(data, length, &w, &h, &n, wanted), stbi_image_free);
    if (!samples) fail(path, std::string("cannot decode the image: ") + stbi_failure_reason());
    store(samples.get(), 65535.0f);
  } else {
    std::unique_ptr<stbi_uc, void (*)(void*)> samples(stbi_load_from_memory(data, length, &w, &h, &n, wanted), stbi_image_free);
    if (!samples) fail(path, std::string("cannot decode the image: ") + stbi_failure_reason());
    store(samples.get(), 255.0f);
  }
  if (w != width || h != height) fail(path, "the image size changed between header and decode");
  return image;
}

// A cursor over a Netpbm-style header: whitespace- and comment-separated ASCII tokens.
class HeaderReader {
 public:
  HeaderReader(const std::string& path, const std::string& bytes) : path_(path), bytes_(bytes) {}

  std::size_t position() const { return pos_; }
  void skip(std::size_t n) { pos_ += n; }

  // The next whitespace-separated token; '#' starts a comment to the end of the line.
  std::string_view token(const char* what) {
    for (;;) {
      while (pos_ < bytes_.size() && is_space(bytes_[pos_])) ++pos_;
      if (pos_ < bytes_.size() && bytes_[pos_] == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r') ++pos_;
        continue;
      }
      break;
    }
    const std::size_t start = pos_;
    while (pos_ < bytes_.size() && !is_space(bytes_[pos_]) && bytes_[pos_] != '#') ++pos_;
    if (pos_ == start) fail(path_, std::string("unexpected end of the file: expected the ") + what);
    return std::string_view(bytes_).substr(start, pos_ - start);
  }

  long long integer(const char* what, long long min, long long max) {
    const std::string_view t = token(what);
    long long value = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (ec != std::errc() || end != t.data() + t.size())
      fail(path_, std::string("bad ") + what + " '" + std::string(t) + "'; expected a whole number");
    if (value < min || value > max)
      fail(path_, std::string(what) + " " + std::to_string(value) + " is out of range; expected " + std::to_string(min) +
                      ".." + std::to_string(max));
    return value;
  }

  double real(const char* what) {
    const std::string_view t = token(what);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(value))
      fail(path_, std::string("bad ") + what + " '" + std::string(t) + "'; expected a number");
    return value;
  }

  // Binary data starts after exactly one whitespace character following the last header field.
  void end_of_header() {
    if (pos_ >= bytes_.size() || !is_space(bytes_[pos_])) fail(path_, "truncated header: no pixel data follows it");
    ++pos_;
  }

  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

 private:
  const std::string& path_;
  const std::string& bytes_;
  std::size_t pos_ = 0;
};

void require_bytes(const std::string& path, std::size_t available, std::size_t needed) {
  if (available < needed)
    fail(path, "truncated pixel data: expected " + std::to_string(needed) + " bytes, found " + std::to_string(available));
}

// P6/P5 binary and P3/P2 ASCII, colour and grey, maxval up to 65535 (two bytes, big-endian, above 255).
Image decode_ppm(const std::string& path, const std::string& bytes) {
  const char kind = bytes[1];
  const bool ascii = kind == '3' || kind == '2';
  const int channels = kind == '6' || kind == '3' ? 3 : 1;
  HeaderReader header(path, bytes);
  header.skip(2);
  const long long width = header.integer("width", 1, kMaxSide);
  const long long height = header.integer("height", 1, kMaxSide);
  check_dimensions(path, width, height);
  const long long maxval = header.integer("maxval", 1, 65535);
  const std::size_t samples = static_cast<std::size_t>(width * height) * static_cast<std::size_t>(channels);
  if (ascii) {
    // Each ASCII sample takes at least two bytes ("0 "), which bounds the size before allocating.
    require_bytes(path, bytes.size() - header.position(), samples);
  } else {
    header.end_of_header();
    require_bytes(path, bytes.size() - header.position(), samples * (maxval > 255 ? 2 : 1));
  }

  Image image(static_cast<int>(width), static_cast<int>(height));
  const float max_value = static_cast<float>(maxval);
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data()) + header.position();
  for (std::size_t s = 0; s < samples; ++s) {
    long long value = 0;
    if (ascii) {
      value = header.integer("sample", 0, maxval);
    } else if (maxval > 255) {
      value = (static_cast<long long>(data[2 * s]) << 8) | data[2 * s + 1];
    } else {
      value = data[s];
    }
    if (value > maxval)
      fail(path, "sample " + std::to_string(value) + " exceeds maxval " + std::to_string(maxval));
    const float v = static_cast<float>(value) / max_value;
    const std::size_t pixel = s / static_cast<std::size_t>(channels);
    if (channels == 3) image.pixels[pixel][static_cast<int>(s % 3)] = v;
    else image.pixels[pixel] = Vec3(v);
  }
  return image;
}

// PF (RGB) and Pf (grey); a negative scale means little-endian; rows stored bottom to top.
Image decode_pfm(const std::string& path, const std::string& bytes) {
  const int channels = bytes[1] == 'F' ? 3 : 1;
  HeaderReader header(path, bytes);
  header.skip(2);
  const long long width = header.integer("width", 1, kMaxSide);
  const long long height = header.integer("height", 1, kMaxSide);
  check_dimensions(path, width, height);
  const double scale = header.real("scale");
  if (scale == 0.0) fail(path, "bad scale 0; expected a negative (little-endian) or positive (big-endian) number");
  header.end_of_header();
  const bool little_endian = scale < 0.0;
  const std::size_t samples = static_cast<std::size_t>(width * height) * static_cast<std::size_t>(channels);
  require_bytes(path, bytes.size() - header.position(), 4 * samples);

  Image image(static_cast<int>(width), static_cast<int>(height));
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data()) + header.position();
  for (int row = 0; row < image.height; ++row) {
    const int y = image.height - 1 - row;  // the first stored row is the bottom of the picture
    for (int x = 0; x < image.width; ++x) {
      const std::size_t first = (static_cast<std::size_t>(row) * image.width + x) * static_cast<std::size_t>(channels);
      if (channels == 3) {
        image.at(x, y) = Vec3(read_float(data + 4 * first, little_endian), read_float(data + 4 * (first + 1), little_endian),
                              read_float(data + 4 * (first + 2), little_endian));
      } else {
        image.at(x, y) = Vec3(read_float(data + 4 * first, little_endian));
      }
    }
  }
  return image;
}

// Every chunk the offset table names must lie inside the file. tinyexr 1.0.1 leaks its decode
// buffers when a chunk runs past the end (a truncated file), so that is refused here first.
void check_exr_chunks(const std::string& path, const std::string& bytes, const EXRHeader& header, long long height) {
  auto u32 = [&bytes](std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
    return v;
  };
  long long lines_per_chunk = 1;
  switch (header.compression_type) {
    case TINYEXR_COMPRESSIONTYPE_ZIP: lines_per_chunk = 16; break;
    case TINYEXR_COMPRESSIONTYPE_PIZ: lines_per_chunk = 32; break;
    case TINYEXR_COMPRESSIONTYPE_ZFP: lines_per_chunk = 16; break;
    default: break;
  }
  const long long chunks = header.chunk_count > 0 ? header.chunk_count : (height + lines_per_chunk - 1) / lines_per_chunk;
  const std::size_t table = 8 + static_cast<std::size_t>(header.header_len);  // after magic and version
  if (table + 8 * static_cast<std::size_t>(chunks) > bytes.size()) fail(path, "truncated EXR file: no complete offset table");
  for (long long k = 0; k < chunks; ++k) {
    const std::size_t at = table + 8 * static_cast<std::size_t>(k);
    const std::uint64_t offset = u32(at) | (static_cast<std::uint64_t>(u32(at + 4)) << 32);
    if (offset > bytes.size() || bytes.size() - offset < 8)
      fail(path, "truncated EXR file: chunk " + std::to_string(k) + " lies outside the file");
    const std::uint32_t size = u32(static_cast<std::size_t>(offset) + 4);
    if (size > bytes.size() - offset - 8)
      fail(path, "truncated EXR file: chunk " + std::to_string(k) + " runs past the end of the file");
  }
}

// Scanline EXR through the low-level API, not LoadEXRFromMemory: that one leaks its header on every
// malformed file (tinyexr 1.0.1), and here both header and image are always freed.
Image decode_exr(const std::string& path, const std::string& bytes) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  EXRVersion version;
  if (ParseEXRVersionFromMemory(&version, data, bytes.size()) != TINYEXR_SUCCESS) fail(path, "not a valid EXR file");
  if (version.multipart || version.non_image) fail(path, "multi-part and deep EXR files are not supported");
  if (version.tiled) fail(path, "tiled EXR files are not supported; expected a scanline image");

  struct Owned {  // frees whatever tinyexr allocated, on every path out
    EXRHeader header;
    EXRImage image;
    const char* error = nullptr;
    Owned() { InitEXRHeader(&header); InitEXRImage(&image); }
    ~Owned() { FreeEXRImage(&image); FreeEXRHeader(&header); if (error) FreeEXRErrorMessage(error); }
    std::string error_text() const { return error ? error : "unknown error"; }
  } exr;
  if (ParseEXRHeaderFromMemory(&exr.header, &version, data, bytes.size(), &exr.error) != TINYEXR_SUCCESS)
    fail(path, "bad EXR header: " + exr.error_text());
  if (exr.header.tiled) fail(path, "tiled EXR files are not supported; expected a scanline image");
  const long long width = static_cast<long long>(exr.header.data_window.max_x) - exr.header.data_window.min_x + 1;
  const long long height = static_cast<long long>(exr.header.data_window.max_y) - exr.header.data_window.min_y + 1;
  check_dimensions(path, width, height);

  check_exr_chunks(path, bytes, exr.header, height);

  int red = -1, green = -1, blue = -1, alpha = -1, luminance = -1;
  for (int c = 0; c < exr.header.num_channels; ++c) {
    const std::string_view name = exr.header.channels[c].name;
    if (name == "R") red = c;
    else if (name == "G") green = c;
    else if (name == "B") blue = c;
    else if (name == "A") alpha = c;
    else if (name == "Y") luminance = c;
    if (exr.header.pixel_types[c] == TINYEXR_PIXELTYPE_HALF) exr.header.requested_pixel_types[c] = TINYEXR_PIXELTYPE_FLOAT;
  }
  if (red < 0 && green < 0 && blue < 0 && luminance < 0) fail(path, "the EXR file has no R, G, B or Y channel");
  if (LoadEXRImageFromMemory(&exr.image, &exr.header, data, bytes.size(), &exr.error) != TINYEXR_SUCCESS) {
    InitEXRImage(&exr.image);  // on failure tinyexr has freed the image itself, leaving its pointers dangling
    fail(path, "cannot decode the EXR image: " + exr.error_text());
  }
  if (exr.image.width != width || exr.image.height != height || !exr.image.images)
    fail(path, "the EXR image size changed between header and decode");

  auto sample = [&exr](int channel, std::size_t i) -> float {
    if (channel < 0) return 0.0f;
    const unsigned char* plane = exr.image.images[channel];
    if (exr.header.requested_pixel_types[channel] == TINYEXR_PIXELTYPE_UINT)
      return static_cast<float>(reinterpret_cast<const unsigned int*>(plane)[i]);
    return reinterpret_cast<const float*>(plane)[i];
  };
  Image image(static_cast<int>(width), static_cast<int>(height));
  if (alpha >= 0) image.alpha.resize(image.pixels.size());
  const bool grey = red < 0 && green < 0 && blue < 0;
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    image.pixels[i] = grey ? Vec3(sample(luminance, i)) : Vec3(sample(red, i), sample(green, i), sample(blue, i));
    if (alpha >= 0) image.alpha[i] = sample(alpha, i);
  }
  return image;
}

bool starts_with(const std::string& bytes, std::string_view prefix) {
  return bytes.size() >= prefix.size() && std::string_view(bytes).substr(0, prefix.size()) == prefix;
}

std::atomic<unsigned long> temporary_counter{0};

}  // namespace

ImageFormat image_format_for(const std::string& path) {
  const std::string extension = lower(fs::path(path).extension().string());
  if (extension == ".png") return ImageFormat::png;
  if (extension == ".ppm") return ImageFormat::ppm;
  if (extension == ".pfm") return ImageFormat::pfm;
  if (extension == ".exr") return ImageFormat::exr;
  if (extension.empty()) fail(path, "no file extension to tell the image format; expected .png, .ppm, .pfm or .exr");
  fail(path, "unsupported image format '" + fs::path(path).extension().string() + "'; expected .png, .ppm, .pfm or .exr");
}

bool is_float_format(ImageFormat format) { return format == ImageFormat::pfm || format == ImageFormat::exr; }

OutputEncoding encoding_for(ImageFormat format, std::optional<OutputEncoding> requested) {
  if (requested) return *requested;
  return is_float_format(format) ? OutputEncoding::linear : OutputEncoding::srgb;
}

OutputEncoding write_image(const std::string& path, const Image& linear, const EncodeSettings& settings) {
  const ImageFormat format = image_format_for(path);
  EncodeSettings resolved = settings;
  resolved.encoding = encoding_for(format, settings.encoding);
  assert(linear.pixels.size() == static_cast<std::size_t>(linear.width) * static_cast<std::size_t>(linear.height));
  if (linear.width < 1 || linear.height < 1) fail(path, "cannot write an empty image");
  // Float formats keep values above 1 (and the extended sRGB curve there); 8-bit formats clamp in
  // quantize_8bit.
  const Image encoded = apply_encoding(linear, resolved);
  // The last check before any byte is written: a NaN or an infinity (numbers that overflow single precision,
  // an exposure too large for them) is never written as if it were a picture.
  std::size_t not_finite = 0;
  for (const Vec3& p : encoded.pixels) not_finite += !is_finite(p);
  for (float a : encoded.alpha) not_finite += !std::isfinite(a);
  if (not_finite > 0)
    fail(path, std::to_string(not_finite) +
                   " values are not finite (NaN or infinity): the scene's numbers, or the exposure, overflow single "
                   "precision; nothing was written");
  std::string bytes;
  switch (format) {
    case ImageFormat::png: bytes = encode_png(path, encoded); break;
    case ImageFormat::ppm: bytes = encode_ppm(encoded); break;
    case ImageFormat::pfm: bytes = encode_pfm(encoded); break;
    case ImageFormat::exr: bytes = encode_exr(path, encoded); break;
  }
  write_file_atomically(path, bytes);
  return *resolved.encoding;
}

bool encoded_image_size(const unsigned char* bytes, std::size_t size, int& width, int& height) {
  if (size > static_cast<std::size_t>(std::numeric_limits<int>::max())) return false;
  int components = 0;
  return stbi_info_from_memory(bytes, static_cast<int>(size), &width, &height, &components) != 0;
}

std::string png_bytes(const Image& linear, const EncodeSettings& settings) {
  EncodeSettings resolved = settings;
  resolved.encoding = encoding_for(ImageFormat::png, settings.encoding);
  if (linear.width < 1 || linear.height < 1) fail("", "cannot encode an empty image");
  return encode_png("", apply_encoding(linear, resolved));
}

namespace {

struct PngChunk {
  std::string type;
  std::string data;
};

// The chunks of a PNG file png_bytes wrote (so well formed: a broken one is a bug).
std::vector<PngChunk> png_chunks(const std::string& png) {
  std::vector<PngChunk> chunks;
  std::size_t at = 8;
  while (at + 12 <= png.size()) {
    std::uint32_t length = 0;
    for (int i = 0; i < 4; ++i) length = (length << 8) | static_cast<std::uint8_t>(png[at + static_cast<std::size_t>(i)]);
    chunks.push_back(PngChunk{png.substr(at + 4, 4), png.substr(at + 8, length)});
    at += 12 + length;
  }
  return chunks;
}

void append_be16(std::string& out, std::uint16_t value) {
  out.push_back(static_cast<char>(value >> 8));
  out.push_back(static_cast<char>(value & 0xFFu));
}

void append_chunk(std::string& out, const char type[4], const std::string& data) {
  append_png_chunk(out, type, reinterpret_cast<const std::uint8_t*>(data.data()), data.size());
}

}  // namespace

// APNG 1.0: IHDR, acTL (frames, plays = 0: forever), then per frame an fcTL (sequence number, the whole
// canvas, delay delay_ms/1000 s, dispose none, blend source) and its image data — IDAT for the first frame,
// fdAT (sequence number + the same zlib stream) for the others — and IEND.
void write_animated_png(const std::string& path, const std::vector<std::string>& png_frames, int delay_ms) {
  if (png_frames.empty()) fail(path, "an animation needs at least one frame");
  std::string header;
  std::string out("\x89PNG\r\n\x1a\n", 8);
  std::uint32_t sequence = 0;
  for (std::size_t f = 0; f < png_frames.size(); ++f) {
    std::string image_data, frame_header;
    for (const PngChunk& chunk : png_chunks(png_frames[f])) {
      if (chunk.type == "IHDR") frame_header = chunk.data;
      if (chunk.type == "IDAT") image_data += chunk.data;
    }
    if (f == 0) {
      header = frame_header;
      append_chunk(out, "IHDR", header);
      std::string actl;
      append_be32(actl, static_cast<std::uint32_t>(png_frames.size()));
      append_be32(actl, 0);
      append_chunk(out, "acTL", actl);
    } else if (frame_header != header) {
      fail(path, "the frames of an animation must have one size");
    }
    std::string fctl;
    append_be32(fctl, sequence++);
    fctl += header.substr(0, 8);  // width, height
    append_be32(fctl, 0);         // x offset
    append_be32(fctl, 0);         // y offset
    append_be16(fctl, static_cast<std::uint16_t>(std::clamp(delay_ms, 1, 65535)));
    append_be16(fctl, 1000);
    fctl.push_back(0);  // dispose: none
    fctl.push_back(0);  // blend: source
    append_chunk(out, "fcTL", fctl);
    if (f == 0) {
      append_chunk(out, "IDAT", image_data);
    } else {
      std::string fdat;
      append_be32(fdat, sequence++);
      append_chunk(out, "fdAT", fdat + image_data);
    }
  }
  append_png_chunk(out, "IEND", nullptr, 0);
  write_file_atomically(path, out);
}

Image read_image(const std::string& path) {
  const std::string bytes = read_whole_file(path);
  if (bytes.empty()) fail(path, "the file is empty");
  if (starts_with(bytes, "P6") || starts_with(bytes, "P3") || starts_with(bytes, "P5") || starts_with(bytes, "P2"))
    return decode_ppm(path, bytes);
  if (starts_with(bytes, "PF") || starts_with(bytes, "Pf")) return decode_pfm(path, bytes);
  if (starts_with(bytes, std::string_view("\x76\x2f\x31\x01", 4))) return decode_exr(path, bytes);
  // PNG, JPEG and whatever else stb_image knows (BMP, TGA, HDR, ...).
  return decode_with_stb(path, bytes);
}

namespace {

// The named temporary files being written right now (where O_TMPFILE is not available), so that a
// signal handler can remove them: fixed slots of fixed size, read without locks or allocation.
constexpr int kTemporarySlots = 16;
constexpr std::size_t kTemporaryPathMax = 4096;
std::atomic<bool> temporary_used[kTemporarySlots];
char temporary_paths[kTemporarySlots][kTemporaryPathMax];

int claim_temporary_slot(const std::string& path) {
  if (path.size() >= kTemporaryPathMax) return -1;
  for (int i = 0; i < kTemporarySlots; ++i) {
    bool expected = false;
    if (temporary_used[i].compare_exchange_strong(expected, true)) {
      std::memcpy(temporary_paths[i], path.c_str(), path.size() + 1);
      return i;
    }
  }
  return -1;
}
void release_temporary_slot(int slot) {
  if (slot >= 0) temporary_used[slot].store(false);
}

[[noreturn]] void write_failed(const std::string& path, int error) {
  if (error == EFBIG) fail(path, "cannot write: the file would exceed the size limit (ulimit -f) or the file system's");
  if (error == ENOSPC) fail(path, "cannot write: no space left on the device");
  fail(path, std::string("cannot write: ") + std::strerror(error));
}

// Writes all of `bytes` to `fd`; 0 or the errno of the failure.
int write_all(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    done += static_cast<std::size_t>(n);
  }
  return 0;
}

// A short name beside the target (the target's own name may already be as long as a name can be).
std::string short_temporary_name() {
  return ".shadelab-" + std::to_string(::getpid()) + "-" + std::to_string(temporary_counter.fetch_add(1)) + ".tmp";
}

}  // namespace

void remove_temporary_files_from_signal_handler() {
  for (int i = 0; i < kTemporarySlots; ++i)
    if (temporary_used[i].load()) ::unlink(temporary_paths[i]);
}

void require_replaceable_file(const std::string& path) {
  struct stat status {};
  if (::stat(path.c_str(), &status) == 0 && !S_ISREG(status.st_mode))
    fail(path, std::string("cannot write: the path exists and is not a regular file (") +
                   (S_ISDIR(status.st_mode) ? "a directory" : S_ISCHR(status.st_mode) || S_ISBLK(status.st_mode) ? "a device"
                                                           : S_ISFIFO(status.st_mode) ? "a FIFO" : "a special file") +
                   "); refusing to replace it");
}

void write_file_atomically(const std::string& path, const std::string& bytes) {
  const fs::path target(path);
  if (path.empty() || !target.has_filename()) fail(path, "cannot write: not a file name");
  require_replaceable_file(path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) fail(path, "cannot write: the folder '" + folder.string() + "' does not exist");

  // First choice: an unnamed file in the target's folder (O_TMPFILE), given a name only once complete, so
  // that nothing is left behind even by SIGKILL. It is linked under a short temporary name and renamed
  // over the target (linkat cannot replace a name): a kill in that instant leaves the short name only.
  int fd = ::open(folder.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);  // the umask applies, as to O_CREAT
  const fs::path temporary = folder / short_temporary_name();
  int slot = -1;
  if (fd >= 0) {
    if (const int error = write_all(fd, bytes)) {
      ::close(fd);
      write_failed(path, error);
    }
    const std::string self = "/proc/self/fd/" + std::to_string(fd);
    slot = claim_temporary_slot(temporary.string());
    const bool linked = ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, temporary.c_str(), AT_SYMLINK_FOLLOW) == 0;
    const int link_error = errno;
    ::close(fd);
    if (!linked) {
      release_temporary_slot(slot);
      write_failed(path, link_error);
    }
  } else {
    // File systems without O_TMPFILE: a named temporary file, removed on failure and by the CLI's
    // SIGTERM/SIGINT handler (remove_temporary_files_from_signal_handler).
    slot = claim_temporary_slot(temporary.string());
    fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
      const int error = errno;
      release_temporary_slot(slot);
      write_failed(path, error);
    }
    const int error = write_all(fd, bytes);
    const bool closed = ::close(fd) == 0;
    if (error != 0 || !closed) {
      const int cause = error != 0 ? error : errno;
      ::unlink(temporary.c_str());
      release_temporary_slot(slot);
      write_failed(path, cause);
    }
  }
  if (::rename(temporary.c_str(), target.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    release_temporary_slot(slot);
    write_failed(path, error);
  }
  release_temporary_slot(slot);
}

}  // namespace shadelab
