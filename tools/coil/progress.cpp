#include "progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <utility>

namespace coil_tool {

Progress::Progress(std::string label, std::uint64_t total, bool enabled, std::string unit)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      on_(enabled && isatty(STDERR_FILENO) == 1) {}

Progress::~Progress() {
  if (on_) std::fputs("\r\033[K", stderr);  // erase the bar's line
}

void Progress::update(std::uint64_t done) {
  if (!on_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_ < std::chrono::milliseconds(50)) return;
  last_ = now;
  draw(done);
}

void Progress::draw(std::uint64_t done) {
  constexpr int kWidth = 40;
  const double share = total_ ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  const int filled = static_cast<int>(share * kWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar += std::string(static_cast<std::size_t>(kWidth - filled), '.');
  std::fprintf(stderr, "\r%s [%s] %3d%% (%llu/%llu %s)", label_.c_str(), bar.c_str(),
               static_cast<int>(share * 100.0), static_cast<unsigned long long>(done),
               static_cast<unsigned long long>(total_), unit_.c_str());
  std::fflush(stderr);
}

}  // namespace coil_tool
