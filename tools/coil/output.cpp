#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "commands.hpp"
#include "errors.hpp"

namespace coil_tool {

void print_stdout(const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0)
    throw ToolError(kExitIo, "standard output: a write failed");
}

void write_file(const std::string& path, const std::string& text) {
  // Whole or not at all: a failed write leaves an existing file as it was.
  const std::string tmp = path + ".tmp-" + std::to_string(static_cast<long>(getpid()));
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw ToolError(kExitIo, path + ": cannot be written (" + std::strerror(errno) + ")");
  const bool wrote = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int saved = errno;
  if (std::fclose(f) != 0 || !wrote) {
    std::remove(tmp.c_str());
    throw ToolError(kExitIo,
                    path + ": a write failed (" + std::strerror(wrote ? errno : saved) + ")");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    throw ToolError(kExitIo, path + ": cannot be written (" + std::strerror(e) + ")");
  }
}

}  // namespace coil_tool
