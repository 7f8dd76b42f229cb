// How the coil command fails: an exit code (documented in `coil --help` and
// docs/TOOL.md) and one sentence for stderr.  Subcommands throw ToolError;
// main() prints it and exits with its code.
#pragma once

#include <coil/coil.h>

#include <stdexcept>
#include <string>

namespace coil_tool {

enum ExitCode : int {
  kExitOk = 0,
  kExitFailed = 1,   // the library failed otherwise (out of memory, internal)
  kExitUsage = 2,    // a bad command line: option, --set, STATE, a refused setting
  kExitIo = 3,       // a file could not be opened, read or written
  kExitBadFile = 4,  // not a model or recording, or a truncated, corrupted or newer one
};

class ToolError : public std::runtime_error {
 public:
  ToolError(int exit_code, const std::string& message)
      : std::runtime_error(message), exit_code_(exit_code) {}
  int exit_code() const { return exit_code_; }

 private:
  int exit_code_;
};

// The exit code that fits a library status of a call about a file.
int exit_code_for(coil_status status);

// Throws ToolError "<what>: <sentence>" for a failed library call; the
// sentence is coil_error_get(coil) (NULL: the thread's, for calls without
// an instance).  The exit code is exit_code_for(status) unless given.
[[noreturn]] void fail_with(coil_status status, const coil_t* coil, const std::string& what,
                            int exit_code = -1);

}  // namespace coil_tool
