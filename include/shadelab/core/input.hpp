// shadelab/core/input.hpp — what a run may read: regular files only, and budgets checked before work.
//
// Every loader opens what a user names through read_input_file() (or check_input_file() where a
// library opens the file itself), so a FIFO, a device, a socket, a directory or a link to /dev/zero is
// one clear InputError line — never a hang, and never a read without end.
//
// The budgets are estimated from the counts a file declares (header fields, accessor counts,
// segment counts, instancing) and checked *before* the allocation or the loop they would cost. Their
// defaults keep a run within a 24 GiB machine; a user raises them with the command's --max-* flags.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace shadelab {

struct InputLimits {
  std::uint64_t file_bytes = std::uint64_t{2} << 30;          // one input file: 2 GiB
  std::uint64_t triangles = std::uint64_t{1} << 26;           // a scene's triangles after instancing: 67 million
  std::uint64_t vertices = std::uint64_t{1} << 26;            // a scene's vertices after instancing
  std::uint64_t instances = std::uint64_t{1} << 20;           // mesh instances a glTF node graph makes
  std::uint64_t texture_pixels = std::uint64_t{1} << 26;      // one texture: 8192 × 8192
  std::uint64_t texture_bytes = std::uint64_t{4} << 30;       // all textures decoded (12 bytes a pixel): 4 GiB
  std::uint64_t polygon_corners = 8192;  // corners of one OBJ face (tinyobj triangulates in O(n²): 0.3 s at 8192)
};

// The limits every loader checks. Set once at start (the CLI does it from its flags), read anywhere.
InputLimits input_limits();
void set_input_limits(const InputLimits& limits);

// Throws InputError "<file>: <what> needs N <unit>, over the limit of M (raise it with <flag>)" when
// `needed` exceeds `limit`.
void check_budget(const std::string& file, std::string_view what, std::uint64_t needed, std::uint64_t limit,
                  std::string_view flag);

// The size of `path` after following links. Throws InputError naming the file when it does not exist,
// cannot be read, is not a regular file (a directory, FIFO, device or socket, each named) or is larger
// than `max_bytes`.
std::uint64_t check_input_file(const std::string& path, std::uint64_t max_bytes);
inline std::uint64_t check_input_file(const std::string& path) { return check_input_file(path, input_limits().file_bytes); }

// The whole of a regular file, checked as check_input_file() does on the descriptor it reads from (opened
// without blocking, so that a FIFO put at the path is refused instead of waited on).
std::string read_input_file(const std::string& path, std::uint64_t max_bytes);
inline std::string read_input_file(const std::string& path) { return read_input_file(path, input_limits().file_bytes); }

}  // namespace shadelab
