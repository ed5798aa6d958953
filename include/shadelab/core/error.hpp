// shadelab/core/error.hpp — the one error type for mistakes a user can make.
//
// Bad input (a malformed file, a wrong value, an absurd size) throws InputError carrying where the
// mistake is (file, then a line number or a JSON path) and what was expected. It is caught once, at
// the CLI or HTTP boundary, and printed as one line. Broken invariants are asserts, never this.
//
// The line stays one short line whatever the input was: each part goes through printable(), which
// escapes control characters (a file name with a newline or a terminal escape code prints as \n or
// \x1b) and cuts what is too long with "…" (a 50 MB value from a file), so a message is at most about
// 300 characters.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace shadelab {

// `text` fit for one line of a message: control characters and invalid UTF-8 bytes escaped (\n, \t,
// \x1b, ...), and cut after about `max_chars` characters with "…" where longer.
std::string printable(std::string_view text, std::size_t max_chars = 120);
// The same for a path, cut in the middle instead ("/home/…/models/wheel.png"): its end, the file's own
// name, is the part a reader needs.
std::string printable_path(std::string_view path, std::size_t max_chars = 120);

// The most characters each part of an InputError keeps.
inline constexpr std::size_t kMaxErrorFileChars = 100, kMaxErrorWhereChars = 60, kMaxErrorWhatChars = 200;

class InputError : public std::runtime_error {
 public:
  // "file: where: what" — `where` is "line 12" or a JSON path like "lights[2].position"; either may be empty.
  InputError(std::string file, std::string where, std::string what)
      : std::runtime_error(compose(file, where, what)),
        file_(std::move(file)), where_(std::move(where)), what_(std::move(what)) {}
  explicit InputError(std::string what) : InputError({}, {}, std::move(what)) {}

  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }
  const std::string& message() const { return what_; }

 private:
  static std::string compose(const std::string& file, const std::string& where, const std::string& what) {
    std::string s;
    if (!file.empty()) s += printable_path(file, kMaxErrorFileChars) + ": ";
    if (!where.empty()) s += printable(where, kMaxErrorWhereChars) + ": ";
    return s + printable(what, kMaxErrorWhatChars);
  }
  std::string file_, where_, what_;
};

}  // namespace shadelab
