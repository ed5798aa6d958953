#include "support/support.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <sys/wait.h>

#include "shadelab/image/encode.hpp"
#include "shadelab/image/io.hpp"

namespace shadelab::test {

namespace fs = std::filesystem;

fs::path output_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "unnamed";
  for (char& c : name)
    if (c == '/') c = '_';
  const fs::path dir = fs::path(SHADELAB_TEST_OUTPUT_DIR) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path data_path(const std::string& relative) { return fs::path(SHADELAB_TEST_DATA_DIR) / relative; }

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

CommandResult run_shadelab(const std::string& arguments) { return run_program(SHADELAB_BINARY, arguments); }

CommandResult run_program(const std::string& binary, const std::string& arguments) {
  const std::string command = quote(binary) + " " + arguments + " 2>&1 </dev/null";
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

void expect_clean_failure(const CommandResult& r, const std::string& needle) {
  int lines = 0;
  for (char c : r.output) lines += c == '\n';
  lines += !r.output.empty() && r.output.back() != '\n';
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(lines, 1) << r.output;
  EXPECT_NE(r.output.find(needle), std::string::npos) << "expected '" << needle << "' in: " << r.output;
}

::testing::AssertionResult matches_golden(const Image& linear_actual, const std::string& golden_name,
                                          GoldenTolerance tolerance) {
  const fs::path golden = data_path("golden/" + golden_name + ".png");
  const char* update = std::getenv("SHADELAB_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    fs::create_directories(golden.parent_path());
    write_image(golden.string(), linear_actual);
    return ::testing::AssertionSuccess() << "golden image rewritten: " << golden;
  }
  if (!fs::exists(golden))
    return ::testing::AssertionFailure() << "no golden image " << golden << " (run with SHADELAB_UPDATE_GOLDEN=1 to create it)";
  // Compare what a file holds: the 8-bit sRGB encoding of both images.
  const fs::path dir = output_dir();
  const fs::path actual_path = dir / (golden_name + ".actual.png");
  write_image(actual_path.string(), linear_actual);
  const Image actual = read_image(actual_path.string());
  const Image expected = read_image(golden.string());
  if (actual.width != expected.width || actual.height != expected.height)
    return ::testing::AssertionFailure() << "size " << actual.width << "x" << actual.height << " differs from golden "
                                         << expected.width << "x" << expected.height;
  const float channel_tolerance = static_cast<float>(tolerance.channel_steps) / 255.0f + 1e-6f;
  const ImageDifference d = compare_images(actual, expected, channel_tolerance);
  if (d.fraction_over <= tolerance.max_failing_fraction) {
    fs::remove(actual_path);
    return ::testing::AssertionSuccess();
  }
  const fs::path diff_path = dir / (golden_name + ".diff.png");
  EncodeSettings raw;
  raw.encoding = OutputEncoding::linear;
  write_image(diff_path.string(), difference_image(actual, expected, 8.0f), raw);
  return ::testing::AssertionFailure() << golden_name << ": " << d.pixels_over << " pixels (" << 100.0 * d.fraction_over
                                       << "%) differ by more than " << tolerance.channel_steps
                                       << "/255 (allowed " << 100.0 * tolerance.max_failing_fraction
                                       << "%), max difference " << d.max_abs * 255.0f << "/255; actual " << actual_path
                                       << ", diff " << diff_path;
}

}  // namespace shadelab::test
