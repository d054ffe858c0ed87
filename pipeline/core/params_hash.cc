#include "pipeline/core/params_hash.h"

#include <cstdint>
#include <cstdio>

namespace windbob {

std::string params_hash(const nlohmann::json& params) {
  const std::string text = params.dump();
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace windbob
