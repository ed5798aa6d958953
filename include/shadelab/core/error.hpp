// shadelab/core/error.hpp — the one error type for mistakes a user can make.
//
// Bad input (a malformed file, a wrong value, an absurd size) throws InputError carrying where the
// mistake is (file, then a line number or a JSON path) and what was expected. It is caught once, at
// the CLI or HTTP boundary, and printed as one line. Broken invariants are asserts, never this.
#pragma once

#include <stdexcept>
#include <string>

namespace shadelab {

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
    if (!file.empty()) s += file + ": ";
    if (!where.empty()) s += where + ": ";
    return s + what;
  }
  std::string file_, where_, what_;
};

}  // namespace shadelab
