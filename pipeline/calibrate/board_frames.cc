#include "pipeline/calibrate/board_frames.h"

#include <algorithm>
#include <filesystem>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "pipeline/core/error.h"
#include "pipeline/video/frame_source.h"

namespace windbob::calibrate {

namespace fs = std::filesystem;

long for_each_board_frame(const std::string& path, int every,
                          const std::function<void(const std::string&, const cv::Mat&)>& on_frame) {
  if (every < 1) every = 1;
  long read = 0;
  cv::Size size;
  const auto check_size = [&](const cv::Mat& m, const std::string& name) {
    if (size.empty()) size = m.size();
    if (m.size() != size)
      throw InputError(path, name,
                       "frame size " + std::to_string(m.cols) + "×" + std::to_string(m.rows) +
                           " differs from the first (" + std::to_string(size.width) + "×" +
                           std::to_string(size.height) +
                           "): a calibration holds for one resolution");
  };
  if (fs::is_directory(path)) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(path)) {
      std::string ext = e.path().extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
      if (e.is_regular_file() && (ext == ".png" || ext == ".jpg" || ext == ".jpeg" ||
                                  ext == ".bmp" || ext == ".tif" || ext == ".tiff"))
        files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    if (files.empty())
      throw InputError(path, "", "no images (.png, .jpg, .bmp, .tif) in the folder");
    for (size_t i = 0; i < files.size(); i += every) {
      const cv::Mat grey = cv::imread(files[i].string(), cv::IMREAD_GRAYSCALE);
      const std::string name = files[i].filename().string();
      if (grey.empty()) throw InputError(files[i].string(), "", "cannot read the image");
      check_size(grey, name);
      on_frame(name, grey);
      ++read;
    }
    return read;
  }
  if (!fs::exists(path))
    throw InputError(path, "", "not found (expected a board video or a folder of images)");
  const auto source = video::open_frame_source(path);
  video::YuvFrame frame;
  for (long k = 0; source->next(frame); ++k) {
    if (k % every) continue;
    check_size(frame.y, "frame " + std::to_string(k));
    on_frame(std::to_string(k), frame.y);
    ++read;
  }
  if (read == 0) throw InputError(path, "", "no frames");
  return read;
}

}  // namespace windbob::calibrate
