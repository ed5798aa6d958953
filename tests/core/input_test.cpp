// Opening what a user names: regular files only, with a bound; messages that stay one short line.
#include "shadelab/core/input.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "shadelab/core/error.hpp"
#include "support/support.hpp"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

// The InputError message `read` throws, or "" when it throws none.
template <class F>
std::string error_of(F&& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

TEST(InputFile, ReadsARegularFileWhole) {
  const fs::path file = test::output_dir() / "a.txt";
  std::ofstream(file) << "hello\n";
  EXPECT_EQ(read_input_file(file.string()), "hello\n");
  EXPECT_EQ(check_input_file(file.string()), 6u);
}

TEST(InputFile, RefusesAFifoAtOnceInsteadOfWaitingForAWriter) {
  const fs::path fifo = test::output_dir() / "scene.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto start = std::chrono::steady_clock::now();
  const std::string error = error_of([&] { read_input_file(fifo.string()); });
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  EXPECT_NE(error.find("expected a regular file, but this is a FIFO"), std::string::npos) << error;
  EXPECT_NE(error_of([&] { check_input_file(fifo.string()); }).find("FIFO"), std::string::npos);
}

TEST(InputFile, RefusesADirectoryAndALinkToADevice) {
  const fs::path dir = test::output_dir();
  EXPECT_NE(error_of([&] { read_input_file(dir.string()); }).find("this is a directory"), std::string::npos);
  const fs::path link = dir / "zero.obj";
  fs::create_symlink("/dev/zero", link);
  const std::string error = error_of([&] { read_input_file(link.string()); });
  EXPECT_NE(error.find("a character device"), std::string::npos) << error;
}

TEST(InputFile, NamesAMissingFileAndRefusesOneOverTheLimit) {
  const fs::path dir = test::output_dir();
  EXPECT_NE(error_of([&] { read_input_file((dir / "none.json").string()); }).find("no such file"), std::string::npos);
  const fs::path file = dir / "big.bin";
  std::ofstream(file) << std::string(1000, 'x');
  const std::string error = error_of([&] { read_input_file(file.string(), 999); });
  EXPECT_NE(error.find("1000 bytes, over the limit of 999 bytes (raise it with --max-file-bytes)"), std::string::npos) << error;
  EXPECT_EQ(read_input_file(file.string(), 1000).size(), 1000u);
}

TEST(InputBudget, NamesWhatWasAskedTheLimitAndTheFlag) {
  EXPECT_NO_THROW(check_budget("f.gltf", "triangles", 10, 10, "--max-triangles"));
  const std::string error = error_of([] { check_budget("f.gltf", "triangles", 11, 10, "--max-triangles"); });
  EXPECT_EQ(error, "f.gltf: triangles needs 11, over the limit of 10 (raise it with --max-triangles)");
}

TEST(Printable, EscapesControlCharactersAndKeepsUtf8) {
  EXPECT_EQ(printable("a\nb\tc\x1b[31m"), "a\\nb\\tc\\x1b[31m");
  EXPECT_EQ(printable("caf\xc3\xa9 \xe2\x80\x94 ok"), "caf\xc3\xa9 \xe2\x80\x94 ok");  // é and an em dash stay
  EXPECT_EQ(printable("bad \xff byte"), "bad \\xff byte");
  EXPECT_EQ(printable("c1 \xc2\x9b csi"), "c1 \\xc2\\x9b csi");  // U+009B, a one-byte CSI to some terminals
}

TEST(Printable, CutsLongTextWithAnEllipsis) {
  EXPECT_EQ(printable(std::string(10, 'x'), 4), "xxxx…");
  EXPECT_EQ(printable(std::string(4, 'x'), 4), "xxxx");
}

TEST(Printable, KeepsAnInputErrorToOneShortLineWhateverItQuotes) {
  const std::string huge(50'000'000, 'k');
  const InputError e("scene\n\x1b]0;owned\x07.json", "settings." + huge, "unknown lighting '" + huge + "'");
  const std::string line = e.what();
  EXPECT_LT(line.size(), 400u);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_EQ(line.find('\x1b'), std::string::npos);
  EXPECT_EQ(line.rfind("scene\\n\\x1b]0;owned\\x07.json: settings.kkk", 0), 0u) << line;
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

TEST(Printable, APathTooLongIsCutInTheMiddleSoItsFileNameStays) {
  const std::string path = "/very/long/" + std::string(200, 'd') + "/models/wheel.png";
  const std::string cut = printable_path(path, 40);
  EXPECT_EQ(cut.rfind("/very/long", 0), 0u) << cut;
  EXPECT_NE(cut.find("…"), std::string::npos) << cut;
  EXPECT_EQ(cut.substr(cut.size() - 17), "/models/wheel.png") << cut;
  EXPECT_EQ(printable_path("short/a.png", 40), "short/a.png");
  const InputError e(path, "", "no such file");
  EXPECT_NE(std::string(e.what()).find("wheel.png: no such file"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace shadelab
