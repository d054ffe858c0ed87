// Image-sequence folders and printf patterns from arbitrary names.

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

#include "pipeline/core/error.h"
#include "pipeline/video/image_sequence.h"
#include "tests/fuzz/targets/fuzz_targets.h"

namespace windbob::fuzz {

namespace fs = std::filesystem;

namespace {

// This process's scratch folder (the pid keeps parallel fuzzers apart).
fs::path scratch() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("windbob-fuzz-seq-" + std::to_string(getpid()));
    fs::create_directories(d / "frames");
    for (int n = 3; n <= 7; ++n) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05d.png", n);
      std::ofstream(d / "frames" / name) << "x";
    }
    return d;
  }();
  return dir;
}

bool is_image_name(const std::string& name) {
  std::string ext = fs::path(name).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tif" ||
         ext == ".tiff";
}

FuzzOutcome list_folder(std::string_view names) {
  const fs::path dir = scratch() / "dir";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::set<std::string> made;
  size_t start = 0;
  while (start <= names.size() && made.size() < 64) {
    size_t end = names.find('\n', start);
    if (end == std::string_view::npos) end = names.size();
    const std::string name(names.substr(start, end - start));
    start = end + 1;
    // Only names a folder can hold as one file.
    if (name.empty() || name.size() > 200 || name == "." || name == ".." ||
        name.find_first_of(std::string("/\0", 2)) != std::string::npos)
      continue;
    std::ofstream(dir / name) << "x";
    if (is_image_name(name)) made.insert((dir / name).string());
  }
  try {
    const std::vector<std::string> files = video::list_image_sequence(dir.string());
    if (std::set<std::string>(files.begin(), files.end()) != made || files.size() != made.size())
      throw std::logic_error("the listing is not the folder's image files");
    return {true, ""};
  } catch (const InputError& e) {
    if (!made.empty())
      throw std::logic_error(std::string("refused a folder with images: ") + e.what());
    return {false, e.what()};
  }
}

FuzzOutcome resolve_pattern(std::string_view pattern) {
  const std::string path = (scratch() / "frames" / std::string(pattern)).string();
  try {
    if (!video::is_image_sequence(path)) return {false, path + ": not an image sequence"};
    const std::vector<std::string> files = video::list_image_sequence(path);
    for (const std::string& f : files)
      if (!fs::exists(f)) throw std::logic_error("listed a file that does not exist: " + f);
    return {true, ""};
  } catch (const InputError& e) {
    return {false, e.what()};
  }
}

}  // namespace

FuzzOutcome fuzz_image_sequence(std::string_view input) {
  const size_t eol = input.find('\n');
  const std::string_view mode = input.substr(0, eol);
  const std::string_view rest =
      eol == std::string_view::npos ? std::string_view() : input.substr(eol + 1);
  if (mode == "dir") return list_folder(rest);
  if (mode == "pattern") return resolve_pattern(rest);
  return {false, "fuzz input: the first line is neither 'dir' nor 'pattern'"};
}

}  // namespace windbob::fuzz
