// Tests of the parallel reader of plain .obj files: on every file it accepts it must give what
// tinyobjloader gives, cut into pieces or not; everything beyond the plain kind it must refuse.
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tiny_obj_loader.h>

#include "scene/obj_fast_parse.hpp"
#include "shadelab/scene/load.hpp"
#include "support/support.hpp"

namespace shadelab::detail {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

struct TinyobjResult {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
};

TinyobjResult with_tinyobj(const std::string& text) {
  TinyobjResult r;
  std::vector<tinyobj::material_t> materials;
  std::string warning, error;
  std::istringstream in(text);
  EXPECT_TRUE(tinyobj::LoadObj(&r.attrib, &r.shapes, &materials, &warning, &error, &in, nullptr, true));
  return r;
}

bool same_index(const tinyobj::index_t& a, const tinyobj::index_t& b) {
  return a.vertex_index == b.vertex_index && a.texcoord_index == b.texcoord_index && a.normal_index == b.normal_index;
}

// Reads `text` with pieces of `min_piece` bytes and holds the result to tinyobj's, number for number.
void expect_agreement(const std::string& text, std::size_t min_piece) {
  tinyobj::attrib_t attrib;
  tinyobj::shape_t shape;
  ASSERT_TRUE(parse_plain_obj(text, 2, attrib, shape, min_piece));
  const TinyobjResult expected = with_tinyobj(text);
  EXPECT_EQ(attrib.vertices, expected.attrib.vertices);
  EXPECT_EQ(attrib.texcoords, expected.attrib.texcoords);
  EXPECT_EQ(attrib.normals, expected.attrib.normals);
  ASSERT_EQ(expected.shapes.size(), 1u);
  const tinyobj::mesh_t& mesh = expected.shapes.front().mesh;
  EXPECT_EQ(shape.name, expected.shapes.front().name);
  EXPECT_EQ(shape.mesh.num_face_vertices, mesh.num_face_vertices);
  EXPECT_EQ(shape.mesh.material_ids, mesh.material_ids);
  ASSERT_EQ(shape.mesh.indices.size(), mesh.indices.size());
  for (std::size_t i = 0; i < mesh.indices.size(); ++i)
    EXPECT_TRUE(same_index(shape.mesh.indices[i], mesh.indices[i])) << "corner " << i;
}

// A small torus in the layout of scripts/torus_obj.py: v, vt, vn lines and f a/a/a triangles.
std::string torus_text(int nu, int nv, bool relative) {
  std::ostringstream out;
  out.precision(7);
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j <= nv; ++j) {
      const double u = 6.283185307179586 * (i % nu) / nu, v = 6.283185307179586 * (j % nv) / nv;
      const double ring = 1.0 + 0.4 * std::cos(v);
      out << "v " << ring * std::cos(u) << ' ' << 0.4 * std::sin(v) << ' ' << ring * std::sin(u) << "\r\n";
      out << "vt " << double(i) / nu << ' ' << double(j) / nv << "\nvn " << std::cos(v) * std::cos(u) << ' '
          << std::sin(v) << "  " << std::cos(v) * std::sin(u) << '\n';
    }
  const int count = (nu + 1) * (nv + 1);
  out << "s 1\n# faces\n";
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const int a = i * (nv + 1) + j + 1, b = (i + 1) * (nv + 1) + j + 1, c = b + 1, d = a + 1;
      const std::array<std::array<int, 3>, 2> triangles{{{a, d, c}, {a, c, b}}};
      for (const std::array<int, 3>& t : triangles) {
        out << "f";
        for (int k = 0; k < 3; ++k) {
          const int n = relative ? t[k] - count - 1 : t[k];  // -1 is the last vertex written
          out << ' ' << n << '/' << n << '/' << n;
        }
        out << '\n';
      }
    }
  return out.str();
}

TEST(PlainObj, TorusAgreesWithTinyobjInOnePieceAndInMany) {
  const std::string text = torus_text(24, 12, false);
  expect_agreement(text, 256 * 1024);  // one piece
  expect_agreement(text, 200);         // about a hundred pieces, on two threads
}

TEST(PlainObj, RelativeIndicesCountBackAcrossPieces) {
  const std::string text = torus_text(24, 12, true);
  expect_agreement(text, 150);
  // And they name the same corners as the absolute file does.
  tinyobj::attrib_t a, b;
  tinyobj::shape_t relative, absolute;
  ASSERT_TRUE(parse_plain_obj(text, 2, a, relative, 150));
  ASSERT_TRUE(parse_plain_obj(torus_text(24, 12, false), 2, b, absolute, 150));
  ASSERT_EQ(relative.mesh.indices.size(), absolute.mesh.indices.size());
  for (std::size_t i = 0; i < absolute.mesh.indices.size(); ++i)
    EXPECT_TRUE(same_index(relative.mesh.indices[i], absolute.mesh.indices[i])) << "corner " << i;
}

TEST(PlainObj, CornerFormsAndNoTrailingNewline) {
  expect_agreement("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0 0\nvn 0 0 1\n"
                   "f 1 2 3\nf 1/1 2/2 3/1\nf 1//1 2//1 3//1\nf 1/2/1 2/1/1 3/2/1",
                   1);
}

TEST(PlainObj, RefusesWhatOnlyTinyobjReads) {
  const std::string vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";
  for (const std::string& extra : {
           std::string("f 1 2 3 4\n"),              // a quad: tinyobj's triangulation
           std::string("g part\nf 1 2 3\n"),        // groups
           std::string("o thing\nf 1 2 3\n"),       // objects
           std::string("usemtl red\nf 1 2 3\n"),    // materials
           std::string("mtllib a.mtl\nf 1 2 3\n"),  // material libraries
           std::string("v 0 0 1 1 0 0\nf 1 2 3\n"), // vertex colours
           std::string("f 0 1 2\n"),                // index 0: tinyobj's error
           std::string("f 1 2 9\n"),                // out of range: tinyobj's message
           std::string("f -9 -2 -1\n"),             // counting back past the first vertex
           std::string("f 1/ 2/ 3/\n"),             // a slash with nothing after it
           std::string("v 1e999 0 0\nf 1 2 3\n"),   // a number out of range
           std::string("v nan 0 0\nf 1 2 3\n"),     // not finite
           std::string("l 1 2\n"),                  // lines (and no faces)
           std::string("f 1 2\n"),                  // two corners
       }) {
    tinyobj::attrib_t attrib;
    tinyobj::shape_t shape;
    EXPECT_FALSE(parse_plain_obj(vertices + extra, 2, attrib, shape, 1)) << extra;
  }
}

// Every .obj in the test data and in Debian's assimp corpus: where the plain reader accepts a file,
// it reads what tinyobj reads; and it accepts the plain ones.
TEST(PlainObj, AgreesWithTinyobjOnEveryModelFileItAccepts) {
  std::vector<fs::path> files;
  for (const fs::path& folder : {fs::path(SHADELAB_TEST_DATA_DIR) / "models", fs::path("/usr/share/assimp/models/OBJ")}) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec))
      if (entry.path().extension() == ".obj") files.push_back(entry.path());
  }
  int accepted = 0;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const std::string text = read_text(file);
    tinyobj::attrib_t attrib;
    tinyobj::shape_t shape;
    if (!parse_plain_obj(text, 2, attrib, shape, 64)) continue;
    ++accepted;
    expect_agreement(text, 64);
  }
  EXPECT_GE(accepted, 2) << "of " << files.size() << " files";
}

}  // namespace
}  // namespace shadelab::detail
