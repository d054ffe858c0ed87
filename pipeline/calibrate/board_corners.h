#pragma once
// A chessboard's inner corners in one grey image: cv::findChessboardCorners,
// then cv::cornerSubPix to a hundredth of a pixel. Only a board found whole is
// returned (a partial one has no known corner numbering).

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

namespace windbob::calibrate {

struct BoardGeometry {
  int inner_cols = 9, inner_rows = 6;  // inner corners along the rows and columns
  double square_m = 0.03;
  std::vector<cv::Point3f> object_points_m() const;  // z = 0, row by row, as detected
};

// The corners in the order of object_points_m(), or nothing.
std::optional<std::vector<cv::Point2f>> find_board_corners(const cv::Mat& grey,
                                                           const BoardGeometry& board);

}  // namespace windbob::calibrate
