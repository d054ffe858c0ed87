#pragma once
// The grey frames of a calibration input: a video (every `every`-th frame,
// decoded by pipeline/video; the luma plane is the grey image) or a folder of
// images (.png, .jpg, .jpeg, .bmp, .tif, .tiff, in name order).

#include <functional>
#include <string>

#include <opencv2/core.hpp>

namespace windbob::calibrate {

// Calls `on_frame(name, grey)` for each frame (name: the frame index or the
// file name); returns how many were read. Throws windbob::InputError naming the
// path when it is neither a readable video nor a folder with images, or when
// the frames change size.
long for_each_board_frame(const std::string& path, int every,
                          const std::function<void(const std::string&, const cv::Mat&)>& on_frame);

}  // namespace windbob::calibrate
