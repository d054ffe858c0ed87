#pragma once
// A whole file read into a string, bytes as they are.

#include <filesystem>
#include <string>

namespace windbob {

// Empty when the file is missing or cannot be read: callers that must tell
// those apart check the file first.
std::string read_text_file(const std::filesystem::path& path);

}  // namespace windbob
