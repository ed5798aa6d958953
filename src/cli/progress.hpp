// cli/progress.hpp — progress of long work on stderr: a bar on a terminal, one line per stage elsewhere.
//
// On a terminal (isatty(stderr)) a stage redraws one line in place — a bar, the count, the rate and the
// time left — at most ten times a second, and ends it with a newline. Elsewhere (a pipe, a log file,
// CI) each stage prints one line when it ends, with its count, time and rate, and `note` lines stand
// for the steps a log should keep (a sheet's tiles). With --quiet nothing is printed. Fed by callbacks
// (the path tracer's PathProgress, a sheet's TileProgress); owns no threads.
#pragma once

#include <chrono>
#include <string>

namespace shadelab::cli {

class Progress {
 public:
  enum class Mode { quiet, lines, live };
  // quiet when asked; live when stderr is a terminal; lines otherwise.
  static Mode mode_for(bool quiet);
  explicit Progress(Mode mode) : mode_(mode) {}
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // A stage of `total` units ("tiles", "samples per pixel").
  void begin(std::string stage, long total, std::string unit);
  // `done` units of the stage so far (live: redraws the bar).
  void update(long done);
  // A line kept in the log (lines mode only).
  void note(const std::string& line);
  // Ends the stage: live, the bar's last state and a newline; lines, "shadelab: STAGE: N UNIT in S s (R/s)"
  // (N the units done: "16 of 64" for a stage stopped early).
  void end();
  Mode mode() const { return mode_; }

 private:
  void draw(bool final);
  Mode mode_;
  bool open_ = false;
  std::string stage_, unit_;
  long total_ = 0, done_ = 0;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace shadelab::cli
