// libFuzzer harness: every input through fuzz_image_sequence (tests/fuzz/targets).

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "tests/fuzz/targets/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  windbob::fuzz::fuzz_image_sequence(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
