// Files made to hurt: each is refused with one clear InputError before the work or allocation it
// asks for (or, where legal, loaded), and quickly — never a crash, a hang or gigabytes.
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "scene/model_writers.hpp"
#include "scene/scene_test_helpers.hpp"
#include "shadelab/core/input.hpp"
#include "shadelab/image/io.hpp"
#include "shadelab/scene/load.hpp"
#include "shadelab/shading/texture.hpp"
#include "support/support.hpp"

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The InputError message `load` throws ("" for none), and that it came within `seconds`.
template <class F>
std::string refused_quickly(F&& load, double seconds = 3.0) {
  const auto start = Clock::now();
  std::string message;
  try {
    load();
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), seconds) << message;
  return message;
}

// Sets the process's budgets for one test and puts the defaults back after it.
struct LimitsForTest {
  explicit LimitsForTest(const InputLimits& limits) { set_input_limits(limits); }
  ~LimitsForTest() { set_input_limits(InputLimits{}); }
};

const std::string kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

TEST(HostileObj, AMaterialFileNameThatReadsLikeAnIndexWarningStillLoads) {
  // 50,000 characters naming the words tinyobj uses for bad indices: once a crash (a regular expression
  // over the warning recursed per character), then a false "vertex that does not exist".
  std::string name;
  while (name.size() < 50'000) name += "Vertex_indices_out_of_bounds_(line_3.)_";
  const fs::path obj = test::output_dir() / "m.obj";
  test::write_file(obj, "mtllib " + name + "\n" + kTriangleObj);
  const ModelData model = load_model(obj.string());
  ASSERT_EQ(model.meshes.size(), 1u);
  EXPECT_EQ(model.meshes[0].triangle_count(), 1u);
  ASSERT_FALSE(model.warnings.empty());
  EXPECT_NE(model.warnings[0].find("not found"), std::string::npos);
}

TEST(HostileObj, AFaceWithTooManyCornersIsRefusedBeforeTriangulation) {
  std::string text;
  const int n = 100'000;
  for (int i = 0; i < n; ++i) text += fmt::format("v {} {} 0\n", std::cos(i * 1e-4), std::sin(i * 1e-4));
  text += "f";
  for (int i = 1; i <= n; ++i) text += fmt::format(" {}", i);
  text += "\n";
  const fs::path obj = test::output_dir() / "ngon.obj";
  test::write_file(obj, text);
  const std::string error = refused_quickly([&] { load_model(obj.string()); });
  EXPECT_NE(error.find(fmt::format("line {}: a face with 100000 corners, over the limit of 8192", n + 1)), std::string::npos)
      << error;
}

TEST(HostileObj, AFifoNamedAsTheMaterialFileIsRefusedNotWaitedOn) {
  const fs::path dir = test::output_dir();
  ASSERT_EQ(::mkfifo((dir / "m.mtl").c_str(), 0600), 0);
  test::write_file(dir / "m.obj", "mtllib m.mtl\nusemtl a\n" + kTriangleObj);
  const std::string error = refused_quickly([&] { load_model((dir / "m.obj").string()); });
  EXPECT_NE(error.find("m.mtl: expected a regular file, but this is a FIFO"), std::string::npos) << error;
}

// A glTF whose node i lists node i + 1 twice: `levels` levels instance the last node's mesh 2^levels times.
std::string write_dag_gltf(const fs::path& dir, int levels) {
  std::string bin;
  for (float f : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) test::append(bin, f);
  test::write_file(dir / "dag.bin", bin);
  std::string nodes;
  for (int i = 0; i < levels; ++i) nodes += fmt::format(R"({{"children": [{}, {}]}}, )", i + 1, i + 1);
  nodes += R"({"mesh": 0})";
  const std::string json = fmt::format(
      R"({{"asset": {{"version": "2.0"}}, "scene": 0, "scenes": [{{"nodes": [0]}}], "nodes": [{}],
          "meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0}}}}]}}],
          "buffers": [{{"uri": "dag.bin", "byteLength": 36}}],
          "bufferViews": [{{"buffer": 0, "byteLength": 36}}],
          "accessors": [{{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                          "min": [0, 0, 0], "max": [1, 1, 0]}}]}})",
      nodes);
  test::write_file(dir / "dag.gltf", json);
  return (dir / "dag.gltf").string();
}

TEST(HostileGltf, ANodeGraphThatInstancesTwoToTheFortyIsRefusedBeforeTheWalk) {
  const std::string path = write_dag_gltf(test::output_dir(), 40);
  const std::string error = refused_quickly([&] { load_model(path); });
  EXPECT_NE(error.find("the node graph (node instances) needs 2199023255551, over the limit of 1048576 (raise it with "
                       "--max-instances)"),
            std::string::npos)
      << error;
}

TEST(HostileGltf, AShallowSharedGraphStillLoadsEveryInstance) {
  const std::string path = write_dag_gltf(test::output_dir(), 4);
  EXPECT_EQ(load_model(path).meshes.size(), 16u);
}

TEST(HostileGltf, AnAccessorOfManyZerosWithNoBufferViewIsCountedAgainstTheBudget) {
  const fs::path dir = test::output_dir();
  test::write_file(dir / "zeros.gltf", R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
      "accessors": [{"componentType": 5126, "count": 67108866, "type": "VEC3", "min": [0, 0, 0], "max": [0, 0, 0]}]})");
  const std::string error = refused_quickly([&] { load_model((dir / "zeros.gltf").string()); });
  EXPECT_NE(error.find("needs 67108866, over the limit of 67108864"), std::string::npos) << error;
}

TEST(HostileGltf, AFifoAsTheBufferIsRefused) {
  const fs::path dir = test::output_dir();
  write_dag_gltf(dir, 1);
  fs::remove(dir / "dag.bin");
  ASSERT_EQ(::mkfifo((dir / "dag.bin").c_str(), 0600), 0);
  const std::string error = refused_quickly([&] { load_model((dir / "dag.gltf").string()); });
  EXPECT_NE(error.find("FIFO"), std::string::npos) << error;
}

TEST(HostileScene, PrimitivesAreCountedAgainstTheTriangleBudgetBeforeTheyAreMade) {
  // 2 · 64 · 64 = 8192 triangles a sphere: the third is refused before it is made, naming its JSON path.
  LimitsForTest limits(InputLimits{.triangles = 20'000});
  const std::string sphere = R"({"primitive": "sphere", "segments": [64, 64]})";
  const std::string error =
      refused_quickly([&] { parse_scene_json(R"({"objects": [)" + sphere + ", " + sphere + ", " + sphere + "]}", "bomb.json"); });
  EXPECT_NE(error.find("bomb.json: objects[2]: the scene's objects need 24576 triangles so far, over the limit of 20000 (raise "
                       "it with --max-triangles)"),
            std::string::npos)
      << error;
  EXPECT_NO_THROW(parse_scene_json(R"({"objects": [)" + sphere + ", " + sphere + "]}", "two.json"));
}

TEST(HostileScene, AFifoOrADirectoryAsTheSceneIsOneClearError) {
  const fs::path dir = test::output_dir();
  ASSERT_EQ(::mkfifo((dir / "s.json").c_str(), 0600), 0);
  EXPECT_NE(refused_quickly([&] { load_any((dir / "s.json").string()); }).find("FIFO"), std::string::npos);
  EXPECT_NE(refused_quickly([&] { load_any(dir.string()); }).find("this is a directory"), std::string::npos);
  fs::create_symlink("/dev/zero", dir / "zero.ply");
  EXPECT_NE(refused_quickly([&] { load_any((dir / "zero.ply").string()); }).find("a character device"), std::string::npos);
}

TEST(HostilePly, TenThousandAndOneCommentLinesAreLegal) {
  std::string header = "ply\nformat ascii 1.0\n";
  for (int i = 0; i < 10'001; ++i) header += "comment scanned by a very chatty tool\n";
  header += "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
            "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const fs::path ply = test::output_dir() / "chatty.ply";
  test::write_file(ply, header);
  EXPECT_EQ(load_model(ply.string()).meshes.at(0).triangle_count(), 1u);
}

// A 4 × 4 PNG whose header is patched to claim 16384 × 16384 (stb_image does not check the CRC).
std::string write_lying_png(const fs::path& path) {
  Image small(4, 4);
  write_image(path.string(), small);
  std::string bytes = read_input_file(path.string());
  for (int k : {16, 20}) bytes.replace(static_cast<std::size_t>(k), 4, std::string("\x00\x00\x40\x00", 4));  // IHDR width, height
  test::write_file(path, bytes);
  return path.string();
}

TEST(HostileImage, AHeaderClaimingAHugeImageIsRefusedBeforeDecoding) {
  const std::string png = write_lying_png(test::output_dir() / "bomb.png");
  const std::string error = refused_quickly([&] { read_image(png); });
  EXPECT_NE(error.find("image size 16384x16384 (in pixels) needs 268435456, over the limit of 67108864 (raise it with "
                       "--max-texture-pixels)"),
            std::string::npos)
      << error;
}

TEST(HostileImage, OneTextureNamedThroughManyLinksIsDecodedOnce) {
  const fs::path dir = test::output_dir();
  write_image((dir / "t.png").string(), Image(8, 8));
  Scene scene;
  for (int i = 0; i < 8; ++i) {
    const fs::path link = dir / fmt::format("link{}.png", i);
    fs::create_symlink(dir / "t.png", link);
    Material m;
    m.name = fmt::format("m{}", i);
    m.front.diffuse_map = i % 2 ? link.string() : (dir / "." / "t.png").string();
    scene.materials.push_back(m);
  }
  EXPECT_EQ(load_textures(scene).textures.size(), 1u);
}

TEST(HostileImage, TheScenesTexturesAreHeldToOneTotal) {
  const fs::path dir = test::output_dir();
  Scene scene;
  for (int i = 0; i < 3; ++i) {
    const fs::path file = dir / fmt::format("t{}.png", i);
    write_image(file.string(), Image(10, 10));
    Material m;
    m.front.diffuse_map = file.string();
    scene.materials.push_back(m);
  }
  LimitsForTest limits(InputLimits{.texture_bytes = 2 * 100 * 12});
  const std::string error = refused_quickly([&] { load_textures(scene); });
  EXPECT_NE(error.find("t2.png: the scene's textures (decoded, in bytes) needs 3600, over the limit of 2400"), std::string::npos)
      << error;
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

TEST(HostileImage, NonFiniteTexelsAreReadAsZeroWithAWarning) {
  const std::filesystem::path dir = test::output_dir();
  // A PFM by hand (write_image refuses to write NaN): 2 × 1, little-endian (scale −1), one NaN, one +inf.
  std::string pfm = "PF\n2 1\n-1\n";
  for (float f : {std::nanf(""), 0.5f, 0.5f, 0.25f, std::numeric_limits<float>::infinity(), 0.25f}) test::append(pfm, f);
  test::write_file(dir / "bad.pfm", pfm);
  Scene scene;
  Material m;
  m.front.diffuse_map = (dir / "bad.pfm").string();
  scene.materials.push_back(m);
  const TextureSet set = load_textures(scene);
  ASSERT_EQ(set.textures.size(), 1u);
  ASSERT_EQ(set.warnings.size(), 1u);
  EXPECT_NE(set.warnings[0].find("2 texel values are not finite"), std::string::npos) << set.warnings[0];
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

TEST(HostileObj, AnIndexPastThirtyTwoBitsIsAnErrorNotAWrappedVertex) {
  const std::filesystem::path obj = test::output_dir() / "wrap.obj";
  // 4294967299 = 2^32 + 3: read into 32 bits it would be vertex 3. A quad makes the file tinyobj's to read.
  test::write_file(obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 4294967299 3\n");
  EXPECT_TRUE(test::throws_input_error([&] { load_model(obj.string()); }, "line 5", "does not fit 32 bits"));
  test::write_file(obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 4 3\n");
  EXPECT_EQ(load_model(obj.string()).meshes.at(0).triangle_count(), 2u);
}

}  // namespace
}  // namespace shadelab
