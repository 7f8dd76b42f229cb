#include "progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace arena {

Progress::Progress(int enabled, int total)
    : on_(enabled > 0 || (enabled < 0 && isatty(STDERR_FILENO))), total_(total) {}

void Progress::tick(const std::string& what) {
  ++count_;
  if (!on_) return;
  const int width = 30;
  const int filled = total_ > 0 ? count_ * width / total_ : width;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(width, '.');
  std::fprintf(stderr, "\r[%s] %d/%d %-24s", bar.c_str(), count_, total_, what.c_str());
  std::fflush(stderr);
}

void Progress::done() {
  if (!on_) return;
  std::fprintf(stderr, "\r%*s\r", 70, "");
  std::fflush(stderr);
}

}  // namespace arena
