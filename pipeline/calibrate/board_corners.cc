#include "pipeline/calibrate/board_corners.h"

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace windbob::calibrate {

std::vector<cv::Point3f> BoardGeometry::object_points_m() const {
  std::vector<cv::Point3f> out;
  for (int j = 0; j < inner_rows; ++j)
    for (int i = 0; i < inner_cols; ++i)
      out.emplace_back(static_cast<float>(i * square_m), static_cast<float>(j * square_m), 0.f);
  return out;
}

std::optional<std::vector<cv::Point2f>> find_board_corners(const cv::Mat& grey,
                                                           const BoardGeometry& board) {
  std::vector<cv::Point2f> corners;
  const cv::Size pattern(board.inner_cols, board.inner_rows);
  if (!cv::findChessboardCorners(grey, pattern, corners,
                                 cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
    return std::nullopt;
  // The refinement window: about a third of the smallest square seen, so it
  // never reaches a neighbouring corner.
  double min_side = 1e9;
  for (int j = 0; j < board.inner_rows; ++j)
    for (int i = 0; i + 1 < board.inner_cols; ++i) {
      const cv::Point2f d =
          corners[j * board.inner_cols + i + 1] - corners[j * board.inner_cols + i];
      min_side = std::min(min_side, std::hypot(static_cast<double>(d.x), static_cast<double>(d.y)));
    }
  const int half = std::clamp(static_cast<int>(min_side / 3), 2, 11);
  cv::cornerSubPix(grey, corners, {half, half}, {-1, -1},
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4));
  return corners;
}

}  // namespace windbob::calibrate
