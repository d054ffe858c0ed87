#include "pipeline/core/params_hash.h"

#include <cstdint>

#include <fmt/format.h>

namespace windbob {

std::string params_hash(const nlohmann::json& params) {
  const std::string text = params.dump();
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", static_cast<unsigned long long>(h));
}

}  // namespace windbob
