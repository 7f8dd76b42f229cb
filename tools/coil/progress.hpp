// A progress bar on stderr for long learns and replays: drawn only when
// stderr is a terminal (never into a file or a pipe, so never into --json
// output or a CI log), at most ~20 times a second, and erased when done.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace coil_tool {

class Progress {
 public:
  // enabled: the caller's wish (false for --json or --no-progress); the bar
  // is drawn only if stderr is also a terminal.
  // unit: what `total` counts ("ticks", "bytes").
  Progress(std::string label, std::uint64_t total, bool enabled, std::string unit = "ticks");
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void update(std::uint64_t done);

 private:
  void draw(std::uint64_t done);
  std::string label_, unit_;
  std::uint64_t total_;
  bool on_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace coil_tool
