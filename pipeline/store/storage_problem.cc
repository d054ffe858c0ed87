#include "pipeline/store/storage_problem.h"

#include <sys/statvfs.h>

#include <filesystem>

namespace windbob::store {

std::string storage_problem(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path folder = fs::is_directory(path, ec) ? fs::path(path) : fs::path(path).parent_path();
  if (folder.empty()) folder = ".";
  struct statvfs st {};
  if (::statvfs(folder.c_str(), &st) != 0) return "";
  if (st.f_flag & ST_RDONLY) return " (its file system is read-only)";
  const unsigned long long free_bytes = static_cast<unsigned long long>(st.f_bavail) * st.f_frsize;
  if (free_bytes < kFullDiskBytes)
    return " (the disk holding it is full: " + std::to_string(free_bytes / 1024) + " kB free)";
  return "";
}

}  // namespace windbob::store
