#include "pipeline/core/text_file.h"

#include <fstream>
#include <sstream>

namespace windbob {

std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace windbob
