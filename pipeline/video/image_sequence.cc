#include "pipeline/video/image_sequence.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <string_view>

#include "pipeline/core/error.h"

namespace windbob::video {

namespace fs = std::filesystem;

namespace {

bool has_image_extension(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tif" ||
         ext == ".tiff";
}

// Natural order: runs of digits compare by value.
bool natural_less(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) &&
        std::isdigit(static_cast<unsigned char>(b[j]))) {
      size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) ++je;
      const std::string na = a.substr(i, ie - i), nb = b.substr(j, je - j);
      const auto strip = [](const std::string& s) {
        const size_t k = s.find_first_not_of('0');
        return k == std::string::npos ? std::string("0") : s.substr(k);
      };
      const std::string sa = strip(na), sb = strip(nb);
      if (sa.size() != sb.size()) return sa.size() < sb.size();
      if (sa != sb) return sa < sb;
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

// True when `pattern` holds exactly one frame-number field (%d, %05d, %.3i, %u;
// width and precision of at most two digits) and otherwise only literal %%:
// anything else would have snprintf read an argument it was not given.
bool has_one_number_field(const std::string& pattern) {
  int fields = 0;
  const auto digits = [&](size_t& i) {
    const size_t start = i;
    while (i < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[i]))) ++i;
    return i - start <= 2;
  };
  for (size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') continue;
    if (++i < pattern.size() && pattern[i] == '%') continue;
    while (i < pattern.size() &&
           std::string_view("-+ #0").find(pattern[i]) != std::string_view::npos)
      ++i;
    if (!digits(i)) return false;
    if (i < pattern.size() && pattern[i] == '.' && !digits(++i)) return false;
    if (i >= pattern.size() || std::string_view("diu").find(pattern[i]) == std::string_view::npos)
      return false;
    ++fields;
  }
  return fields == 1;
}

std::string format_pattern(const std::string& pattern, int n) {
  std::vector<char> buf(pattern.size() + 256);  // a field is at most 99 characters wide
  std::snprintf(buf.data(), buf.size(), pattern.c_str(), n);
  return buf.data();
}

}  // namespace

bool is_image_sequence(const std::string& path) {
  if (fs::is_directory(path)) return true;
  return path.find('%') != std::string::npos && has_image_extension(fs::path(path));
}

std::vector<std::string> list_image_sequence(const std::string& path) {
  std::vector<std::string> files;
  if (fs::is_directory(path)) {
    for (const auto& e : fs::directory_iterator(path))
      if (e.is_regular_file() && has_image_extension(e.path())) files.push_back(e.path().string());
    std::sort(files.begin(), files.end(), natural_less);
    if (files.empty())
      throw InputError(path, "", "directory holds no image files (png, jpg, bmp, tif)");
    return files;
  }
  if (path.find('%') == std::string::npos)
    throw InputError(path, "",
                     "not an image sequence (a directory or a printf pattern like img_%05d.png)");
  if (!has_one_number_field(path))
    throw InputError(
        path, "",
        "a pattern needs exactly one frame-number field such as %05d (and %% for a literal %)");
  int first = -1;
  for (int n = 0; n <= 9 && first < 0; ++n)
    if (fs::exists(format_pattern(path, n))) first = n;
  if (first < 0) throw InputError(path, "", "no file matches the pattern (tried indices 0 to 9)");
  for (int n = first;; ++n) {
    std::string f = format_pattern(path, n);
    if (!fs::exists(f)) break;
    files.push_back(std::move(f));
  }
  return files;
}

}  // namespace windbob::video
