// src/core/error.cpp — making any text safe for one line of a message.
#include "shadelab/core/error.hpp"

#include <cstdint>

namespace shadelab {
namespace {

// The length of the valid UTF-8 sequence starting at text[i] (1–4), or 0 where it is not one.
std::size_t utf8_sequence(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<std::uint8_t>(text[k]); };
  const std::uint8_t lead = byte(i);
  std::size_t length = 0;
  if (lead >= 0xC2 && lead <= 0xDF) length = 2;
  else if (lead >= 0xE0 && lead <= 0xEF) length = 3;
  else if (lead >= 0xF0 && lead <= 0xF4) length = 4;
  else return 0;
  if (i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k)
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  return length;
}

}  // namespace

std::string printable(std::string_view text, std::size_t max_chars) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(std::min(text.size(), max_chars) + 8);
  std::size_t chars = 0;
  for (std::size_t i = 0; i < text.size(); ++chars) {
    if (chars == max_chars) {
      out += "…";
      break;
    }
    const auto c = static_cast<std::uint8_t>(text[i]);
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
      ++i;
    } else if (c == '\n') {
      out += "\\n", ++i;
    } else if (c == '\t') {
      out += "\\t", ++i;
    } else if (c == '\r') {
      out += "\\r", ++i;
    } else if (const std::size_t n = c >= 0x80 ? utf8_sequence(text, i) : 0; n > 0 && !(c == 0xC2 && static_cast<std::uint8_t>(text[i + 1]) < 0xA0)) {
      out.append(text.substr(i, n));  // a printable non-ASCII character (C1 controls, U+0080–U+009F, are escaped)
      i += n;
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
      ++i;
    }
  }
  return out;
}

std::string printable_path(std::string_view path, std::size_t max_chars) {
  std::string whole = printable(path, path.size() + 1);
  // Count characters (UTF-8 lead bytes), to cut between them.
  std::size_t chars = 0;
  for (char c : whole) chars += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  if (chars <= max_chars) return whole;
  const std::size_t keep_start = max_chars / 4, keep_end = max_chars - keep_start - 1;
  auto byte_of = [&](std::size_t char_index) {  // the byte where character `char_index` starts
    std::size_t seen = 0;
    for (std::size_t i = 0; i < whole.size(); ++i)
      if ((static_cast<unsigned char>(whole[i]) & 0xC0) != 0x80 && seen++ == char_index) return i;
    return whole.size();
  };
  return whole.substr(0, byte_of(keep_start)) + "…" + whole.substr(byte_of(chars - keep_end));
}

}  // namespace shadelab
