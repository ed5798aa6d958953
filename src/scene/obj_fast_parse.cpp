// src/scene/obj_fast_parse.cpp — the parallel reader of plain .obj files (obj_fast_parse.hpp).
//
// The text is cut at line ends into pieces, one work item each. A piece's lines need nothing from
// the lines before them except for relative (negative) indices, which count back from the last
// element read: those are kept relative to the piece and shifted once every piece's counts are known.
#include "scene/obj_fast_parse.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

#include "shadelab/core/parallel.hpp"

namespace shadelab::detail {
namespace {

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// What one piece of the text holds, with indices resolved as far as the piece can.
struct Piece {
  std::vector<tinyobj::real_t> positions, uvs, normals;
  std::vector<tinyobj::index_t> corners;
  // Corners whose index counted back from the piece's own count: the earlier pieces' counts are added.
  std::vector<std::size_t> relative_position, relative_uv, relative_normal;
  bool plain = true;
};

class LineReader {
 public:
  LineReader(const char* at, const char* end) : at_(at), end_(end) {}

  void skip_blanks() {
    while (at_ < end_ && blank(*at_)) ++at_;
  }
  bool at_end() const { return at_ == end_; }
  char peek() const { return at_ < end_ ? *at_ : '\0'; }
  void advance() { ++at_; }

  // A finite number ending at a blank or the line's end.
  bool number(tinyobj::real_t& value) {
    skip_blanks();
    const auto [next, ec] = std::from_chars(at_, end_, value);
    if (ec != std::errc() || next == at_ || (next < end_ && !blank(*next)) || !std::isfinite(value)) return false;
    at_ = next;
    return true;
  }
  bool integer(int& value) {
    const auto [next, ec] = std::from_chars(at_, end_, value);
    if (ec != std::errc() || next == at_) return false;
    at_ = next;
    return true;
  }

 private:
  const char* at_;
  const char* end_;
};

// tinyobj's rule: i > 0 is 1-based, i < 0 counts back from the `count` elements read so far, 0 is invalid.
bool resolve(int written, std::size_t count, int& index, bool& relative) {
  if (written == 0) return false;
  relative = written < 0;
  index = written > 0 ? written - 1 : static_cast<int>(count) + written;
  return true;
}

// One corner: v, v/vt, v//vn or v/vt/vn.
bool read_corner(LineReader& line, Piece& piece) {
  tinyobj::index_t corner{-1, -1, -1};
  int written = 0;
  bool relative = false;
  if (!line.integer(written) || !resolve(written, piece.positions.size() / 3, corner.vertex_index, relative)) return false;
  if (relative) piece.relative_position.push_back(piece.corners.size());
  if (line.peek() == '/') {
    line.advance();
    if (line.peek() != '/') {
      if (!line.integer(written) || !resolve(written, piece.uvs.size() / 2, corner.texcoord_index, relative)) return false;
      if (relative) piece.relative_uv.push_back(piece.corners.size());
    }
    if (line.peek() == '/') {
      line.advance();
      if (!line.integer(written) || !resolve(written, piece.normals.size() / 3, corner.normal_index, relative)) return false;
      if (relative) piece.relative_normal.push_back(piece.corners.size());
    }
  }
  if (!line.at_end() && !blank(line.peek())) return false;
  piece.corners.push_back(corner);
  return true;
}

// One line; false when it is not of the plain kind.
bool read_line(const char* begin, const char* end, Piece& piece) {
  LineReader line(begin, end);
  line.skip_blanks();
  if (line.at_end() || line.peek() == '#') return true;
  const char* word = begin;
  while (word < end && blank(*word)) ++word;
  const char* word_end = word;
  while (word_end < end && !blank(*word_end)) ++word_end;
  const std::string_view keyword(word, static_cast<std::size_t>(word_end - word));
  LineReader rest(word_end, end);
  auto numbers = [&](std::vector<tinyobj::real_t>& out, int count) {
    for (int i = 0; i < count; ++i) {
      tinyobj::real_t value = 0;
      if (!rest.number(value)) return false;
      out.push_back(value);
    }
    return true;
  };
  if (keyword == "v") {
    if (!numbers(piece.positions, 3)) return false;
  } else if (keyword == "vn") {
    if (!numbers(piece.normals, 3)) return false;
  } else if (keyword == "vt") {
    if (!numbers(piece.uvs, 2)) return false;
    rest.skip_blanks();
    tinyobj::real_t w = 0;
    if (!rest.at_end() && !rest.number(w)) return false;  // a third coordinate, which tinyobj drops too
  } else if (keyword == "f") {
    for (int k = 0; k < 3; ++k) {
      rest.skip_blanks();
      if (!read_corner(rest, piece)) return false;
    }
  } else if (keyword == "s") {
    return true;  // smoothing groups: tinyobj keeps them, the loader does not use them
  } else {
    return false;  // groups, materials, lines, points, n-gons' other keywords...: tinyobj's job
  }
  rest.skip_blanks();
  return rest.at_end();  // anything more (a fourth corner, vertex colours, w) is not plain
}

void read_piece(const char* begin, const char* end, Piece& piece) {
  // Room for as many elements as the piece could hold ("v 1 2 3" is 8 bytes for 3 numbers), so the
  // vectors never regrow: only the pages that are filled are ever touched.
  const auto most = static_cast<std::size_t>(end - begin) * 3 / 8 + 3;
  piece.positions.reserve(most);
  piece.normals.reserve(most);
  piece.uvs.reserve(most);
  piece.corners.reserve(most);
  while (begin < end) {
    const char* line_end = begin;
    while (line_end < end && *line_end != '\n') ++line_end;
    if (!read_line(begin, line_end, piece)) {
      piece.plain = false;
      return;
    }
    begin = line_end + (line_end < end ? 1 : 0);
  }
}

}  // namespace

bool parse_plain_obj(std::string_view text, int threads, tinyobj::attrib_t& attrib, tinyobj::shape_t& shape,
                     std::size_t min_piece) {
  // A few pieces per core, so that an uneven piece does not hold the others up.
  const std::size_t workers = static_cast<std::size_t>(resolve_threads(threads));
  const std::size_t piece_count = std::max<std::size_t>(1, std::min(4 * workers, text.size() / std::max<std::size_t>(1, min_piece)));
  std::vector<std::size_t> starts{0};
  for (std::size_t p = 1; p < piece_count; ++p) {
    const std::size_t line_end = text.find('\n', std::max(starts.back(), text.size() * p / piece_count));
    if (line_end == std::string_view::npos) break;
    if (line_end + 1 > starts.back()) starts.push_back(line_end + 1);
  }
  starts.push_back(text.size());
  std::vector<Piece> pieces(starts.size() - 1);
  parallel_for(pieces.size(), threads,
               [&](std::size_t p) { read_piece(text.data() + starts[p], text.data() + starts[p + 1], pieces[p]); });

  std::size_t positions = 0, uvs = 0, normals = 0, corners = 0;
  for (Piece& piece : pieces) {
    if (!piece.plain) return false;
    // Counting back past the file's first element is out of range (tinyobj then reports it).
    auto shift = [&](const std::vector<std::size_t>& which, int tinyobj::index_t::*index, std::size_t before) {
      for (std::size_t c : which)
        if ((piece.corners[c].*index += static_cast<int>(before)) < 0) return false;
      return true;
    };
    if (!shift(piece.relative_position, &tinyobj::index_t::vertex_index, positions) ||
        !shift(piece.relative_uv, &tinyobj::index_t::texcoord_index, uvs) ||
        !shift(piece.relative_normal, &tinyobj::index_t::normal_index, normals))
      return false;
    positions += piece.positions.size() / 3;
    uvs += piece.uvs.size() / 2;
    normals += piece.normals.size() / 3;
    corners += piece.corners.size();
  }
  if (corners == 0) return false;  // no faces: tinyobj says what the file has instead

  attrib = tinyobj::attrib_t();
  shape = tinyobj::shape_t();
  attrib.vertices.reserve(3 * positions);
  attrib.texcoords.reserve(2 * uvs);
  attrib.normals.reserve(3 * normals);
  shape.mesh.indices.reserve(corners);
  for (const Piece& piece : pieces) {
    attrib.vertices.insert(attrib.vertices.end(), piece.positions.begin(), piece.positions.end());
    attrib.texcoords.insert(attrib.texcoords.end(), piece.uvs.begin(), piece.uvs.end());
    attrib.normals.insert(attrib.normals.end(), piece.normals.begin(), piece.normals.end());
    shape.mesh.indices.insert(shape.mesh.indices.end(), piece.corners.begin(), piece.corners.end());
  }
  // An index out of range: tinyobj reads the file, so that its messages and rules apply.
  for (const tinyobj::index_t& c : shape.mesh.indices)
    if (c.vertex_index < 0 || static_cast<std::size_t>(c.vertex_index) >= positions || c.texcoord_index < -1 ||
        (c.texcoord_index >= 0 && static_cast<std::size_t>(c.texcoord_index) >= uvs) || c.normal_index < -1 ||
        (c.normal_index >= 0 && static_cast<std::size_t>(c.normal_index) >= normals))
      return false;
  shape.mesh.num_face_vertices.assign(corners / 3, 3);
  shape.mesh.material_ids.assign(corners / 3, -1);
  shape.mesh.smoothing_group_ids.assign(corners / 3, 0);
  return true;
}

}  // namespace shadelab::detail
