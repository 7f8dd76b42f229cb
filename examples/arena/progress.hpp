// A progress bar on stderr for long runs.
#pragma once

#include <string>

namespace arena {

class Progress {
 public:
  // enabled: -1 when stderr is a terminal, 0 never, 1 always.
  Progress(int enabled, int total);
  void tick(const std::string& what);
  void done();

 private:
  bool on_ = false;
  int total_ = 0, count_ = 0;
};

}  // namespace arena
