#include "pipeline/core/version.h"

#ifndef WINDBOB_GIT_VERSION
#define WINDBOB_GIT_VERSION "unknown"
#endif

namespace windbob {
const std::string& code_version() {
  static const std::string v = WINDBOB_GIT_VERSION;
  return v;
}
}  // namespace windbob
