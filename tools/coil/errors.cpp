#include "errors.hpp"

namespace coil_tool {

int exit_code_for(coil_status status) {
  switch (status) {
    case COIL_OK:
      return kExitOk;
    case COIL_ERR_IO:
      return kExitIo;
    case COIL_ERR_BAD_MODEL:
    case COIL_ERR_MODEL_VERSION:
    case COIL_ERR_MODEL_SCHEMA:
      return kExitBadFile;
    case COIL_ERR_INVALID_ARGUMENT:
    case COIL_ERR_BAD_VALUE:
    case COIL_ERR_UNKNOWN_CHANNEL:
      return kExitUsage;
    default:
      return kExitFailed;
  }
}

void fail_with(coil_status status, const coil_t* coil, const std::string& what, int exit_code) {
  std::string sentence = coil_error_get(coil);
  if (sentence.empty()) sentence = coil_status_get_string(status);
  throw ToolError(exit_code >= 0 ? exit_code : exit_code_for(status), what + ": " + sentence);
}

}  // namespace coil_tool
