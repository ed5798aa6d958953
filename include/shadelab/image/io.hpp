// shadelab/image/io.hpp — reading and writing image files.
//
// The format follows the file's extension: .png (8-bit, RGBA when the image has alpha), .ppm (binary
// P6, 8-bit), .pfm (32-bit float RGB, so tests read exact radiance), .exr (half float RGB(A)).
// Writing never leaves a half-written file: the bytes go to a temporary file beside the target,
// which is renamed over it only when complete. Failures throw InputError with the path.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "shadelab/image/encode.hpp"
#include "shadelab/image/image.hpp"

namespace shadelab {

enum class ImageFormat { png, ppm, pfm, exr };

// The format of a path by its extension (case-insensitive); throws InputError for anything else.
ImageFormat image_format_for(const std::string& path);

// The encoding a file of `format` is written with: `requested` where given, else the format's own —
// srgb for the 8-bit formats (.png, .ppm), linear for the float formats (.pfm, .exr).
OutputEncoding encoding_for(ImageFormat format, std::optional<OutputEncoding> requested);
bool is_float_format(ImageFormat format);

// Encodes `linear` (exposure, then sRGB or linear as `settings` and the format say) and writes it
// atomically; returns the encoding written. Float formats (.pfm, .exr) keep values above 1; 8-bit
// formats clamp.
OutputEncoding write_image(const std::string& path, const Image& linear, const EncodeSettings& settings = {});

// Reads a .png/.jpg (8- or 16-bit, values as stored, divided to [0,1], no transfer curve undone),
// .ppm, or .pfm file. Throws InputError on failure.
Image read_image(const std::string& path);

// The bytes of `linear` as a PNG file, encoded as write_image encodes a .png.
std::string png_bytes(const Image& linear, const EncodeSettings& settings = {});
// An animated PNG (APNG 1.0: browsers and most viewers play it, others show the first frame): PNG files of
// one size and colour type (png_bytes), each shown `delay_ms`, looping forever; written atomically.
// Throws InputError for no frames or frames of different sizes.
void write_animated_png(const std::string& path, const std::vector<std::string>& png_frames, int delay_ms);

// The width and height an encoded image (PNG, JPEG, ...) declares in its header, read without decoding
// anything; false where the bytes are not an image stb_image knows.
bool encoded_image_size(const unsigned char* bytes, std::size_t size, int& width, int& height);

// Writes `bytes` to `path` atomically: into an unnamed file in the same folder (O_TMPFILE; a short named
// temporary file where the file system has none), renamed over `path` only when complete, so that a
// reader never sees half a file and a killed writer leaves nothing. Throws InputError on failure (a full
// disk, EFBIG under `ulimit -f` once SIGXFSZ is ignored, a missing folder) and when `path` exists but is
// not a regular file (a device, a FIFO, a directory: never replaced).
void write_file_atomically(const std::string& path, const std::string& bytes);

// Throws InputError when `path` exists and is not a regular file (after following links).
void require_replaceable_file(const std::string& path);

// Removes the named temporary files being written at this moment (async-signal-safe: for a SIGTERM or
// SIGINT handler that then ends the process).
void remove_temporary_files_from_signal_handler();

}  // namespace shadelab
