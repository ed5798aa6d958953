// Debian's assimp-testmodels corpus: every OBJ, glTF/GLB, STL and PLY file in it either renders to a
// non-empty image or fails with one clear line (exit 2) — never a crash, a hang, an internal error or a
// silent black picture. Each file runs in its own process (the real binary) under `timeout`, a few at
// once; the test prints a table of every file's result and the counts per format, and fails on any BAD.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "shadelab/image/io.hpp"
#include "support/support.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = "/usr/share/assimp/models";
constexpr int kTimeoutSeconds = 20;

enum class Outcome { rendered, blank_with_warning, clear_error, bad };

struct Result {
  std::string file, format;
  Outcome outcome = Outcome::bad;
  std::string message;
};

std::string format_of(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".glb") return "gltf";
  return ext.empty() ? ext : ext.substr(1);
}

int line_count(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n + (!s.empty() && s.back() != '\n');
}

std::string last_line(std::string s) {
  while (!s.empty() && s.back() == '\n') s.pop_back();
  const std::size_t at = s.rfind('\n');
  return at == std::string::npos ? s : s.substr(at + 1);
}

Result run_one(const fs::path& file, const fs::path& out_dir, std::size_t index) {
  Result r{fs::relative(file, kCorpus).string(), format_of(file), Outcome::bad, {}};
  const fs::path png = out_dir / fmt::format("{:03}.png", index);
  const std::string command = fmt::format("timeout -k 5 {} {} render {} -o {} --width 96 --height 72 --threads 1 2>&1 </dev/null",
                                          kTimeoutSeconds, shadelab::test::quote(SHADELAB_BINARY),
                                          shadelab::test::quote(file.string()), shadelab::test::quote(png.string()));
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {r.file, r.format, Outcome::bad, "cannot start the process"};
  std::array<char, 4096> buffer{};
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);

  if (code == 124 || code == 137) return {r.file, r.format, Outcome::bad, fmt::format("HANG: no result after {} s", kTimeoutSeconds)};
  if (code > 128) return {r.file, r.format, Outcome::bad, fmt::format("CRASH: signal {}", code - 128)};
  if (code == 2) {
    if (line_count(output) == 1) return {r.file, r.format, Outcome::clear_error, last_line(output)};
    return {r.file, r.format, Outcome::bad, "UNCLEAR: exit 2 with " + std::to_string(line_count(output)) + " lines"};
  }
  if (code != 0) return {r.file, r.format, Outcome::bad, fmt::format("exit {}: {}", code, last_line(output))};
  try {
    const shadelab::Image image = shadelab::read_image(png.string());
    const bool lit = std::any_of(image.pixels.begin(), image.pixels.end(),
                                 [](const shadelab::Vec3& p) { return shadelab::max_component(p) > 1.5f / 255.0f; });
    if (lit) return {r.file, r.format, Outcome::rendered, fmt::format("{} warnings", line_count(output) - 1)};
    if (output.find("warning") != std::string::npos) return {r.file, r.format, Outcome::blank_with_warning, last_line(output)};
    return {r.file, r.format, Outcome::bad, "BLACK: an empty picture and no warning"};
  } catch (const std::exception& e) {
    return {r.file, r.format, Outcome::bad, std::string("no readable image: ") + e.what()};
  }
}

TEST(Corpus, EveryModelRendersOrFailsClearly) {
  if (!fs::is_directory(kCorpus)) GTEST_SKIP() << kCorpus << " is absent (apt install assimp-testmodels)";
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(kCorpus)) {
    if (!entry.is_regular_file()) continue;
    const std::string f = format_of(entry.path());
    if (f == "obj" || f == "gltf" || f == "stl" || f == "ply") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());

  const fs::path out_dir = shadelab::test::output_dir();
  std::vector<Result> results(files.size());
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> workers;
  for (int w = 0; w < 3; ++w)
    workers.emplace_back([&] {
      for (std::size_t i; (i = next++) < files.size();) results[i] = run_one(files[i], out_dir, i);
    });
  for (std::thread& t : workers) t.join();

  const char* names[] = {"rendered", "blank+warning", "clear error", "BAD"};
  std::map<std::string, std::array<int, 4>> counts;
  std::string table = fmt::format("{:<78} {:<13} {}\n", "file", "result", "message");
  for (const Result& r : results) {
    table += fmt::format("{:<78} {:<13} {}\n", r.file, names[static_cast<int>(r.outcome)], r.message);
    ++counts[r.format][static_cast<std::size_t>(r.outcome)];
    ++counts["all"][static_cast<std::size_t>(r.outcome)];
  }
  table += fmt::format("\n{:<6} {:>9} {:>14} {:>12} {:>5}\n", "format", "rendered", "blank+warning", "clear error", "BAD");
  for (const auto& [format, c] : counts) table += fmt::format("{:<6} {:>9} {:>14} {:>12} {:>5}\n", format, c[0], c[1], c[2], c[3]);
  std::fputs(table.c_str(), stdout);
  std::ofstream(out_dir / "corpus_results.txt") << table;

  for (const Result& r : results) EXPECT_NE(r.outcome, Outcome::bad) << r.file << ": " << r.message;
}

}  // namespace
