// cli/progress.cpp — owns the progress bar and the per-stage log lines (progress.hpp).
#include "cli/progress.hpp"

#include <algorithm>
#include <cstdio>

#include <unistd.h>

#include <fmt/format.h>

namespace shadelab::cli {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::string clock_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  return s >= 3600 ? fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60) : fmt::format("{:02}:{:02}", s / 60, s % 60);
}

}  // namespace

Progress::Mode Progress::mode_for(bool quiet) {
  if (quiet) return Mode::quiet;
  return isatty(STDERR_FILENO) ? Mode::live : Mode::lines;
}

Progress::~Progress() {
  if (open_ && mode_ == Mode::live) std::fputs("\n", stderr);  // leave the shell's prompt on a line of its own
}

void Progress::begin(std::string stage, long total, std::string unit) {
  if (open_) end();
  stage_ = std::move(stage);
  unit_ = std::move(unit);
  total_ = std::max(total, 0L);
  done_ = 0;
  start_ = last_draw_ = std::chrono::steady_clock::now();
  open_ = true;
  if (mode_ == Mode::live) draw(false);
}

void Progress::update(long done) {
  if (!open_) return;
  done_ = std::clamp(done, 0L, total_);
  if (mode_ == Mode::live && seconds_since(last_draw_) >= 0.1) draw(false);
}

void Progress::note(const std::string& line) {
  if (mode_ == Mode::lines) std::fprintf(stderr, "shadelab: %s\n", line.c_str());
}

void Progress::end() {
  if (!open_) return;
  const double s = seconds_since(start_);
  if (mode_ == Mode::live) {
    draw(true);
    std::fputs("\n", stderr);
  } else if (mode_ == Mode::lines) {
    const std::string count = done_ == total_ ? std::to_string(total_) : fmt::format("{} of {}", done_, total_);
    std::fprintf(stderr, "shadelab: %s: %s %s in %.2f s (%.3g/s)\n", stage_.c_str(), count.c_str(), unit_.c_str(), s,
                 static_cast<double>(done_) / std::max(s, 1e-9));
  }
  std::fflush(stderr);
  open_ = false;
}

// "\rshadelab: path tracing [#########-----------]  45%  29/64 samples per pixel  12.3/s  00:03 left"
void Progress::draw(bool final) {
  constexpr int kBar = 24;
  const double s = seconds_since(start_);
  const double fraction = total_ > 0 ? static_cast<double>(done_) / static_cast<double>(total_) : 1.0;
  const int filled = static_cast<int>(fraction * kBar);
  const double rate = static_cast<double>(done_) / std::max(s, 1e-9);
  const std::string tail = final || done_ == 0 ? clock_text(s) + (final ? "" : " elapsed")
                                                : clock_text(static_cast<double>(total_ - done_) / rate) + " left";
  std::fprintf(stderr, "\r\033[Kshadelab: %s [%s%s] %3d%%  %ld/%ld %s  %.3g/s  %s", stage_.c_str(),
               std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(kBar - filled), '-').c_str(), static_cast<int>(fraction * 100), done_,
               total_, unit_.c_str(), rate, tail.c_str());
  std::fflush(stderr);
  last_draw_ = std::chrono::steady_clock::now();
}

}  // namespace shadelab::cli
