#pragma once
// The synthetic camera's lens: Brown–Conrady distortion in OpenCV's convention,
// so that cv::projectPoints with the same coefficients images a point where the
// generator draws it. For a point (x, y) = (X/Z, Y/Z) on the normalised image
// plane, r² = x² + y²:
//   x_d = x (1 + k1 r² + k2 r⁴ + k3 r⁶) + 2 p1 x y + p2 (r² + 2 x²)
//   y_d = y (1 + k1 r² + k2 r⁴ + k3 r⁶) + p1 (r² + 2 y²) + 2 p2 x y
// and the pixel is c + f·(x_d, y_d). Written out here rather than taken from
// OpenCV, so that OpenCV is an independent check of the truth.

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "pipeline/core/json_reader.h"

namespace windbob::synth {

struct LensDistortion {
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;

  bool is_zero() const { return k1 == 0 && k2 == 0 && p1 == 0 && p2 == 0 && k3 == 0; }
  // Normalised ideal → normalised distorted coordinates.
  Eigen::Vector2d distort(const Eigen::Vector2d& xy) const;
  // d(distorted)/d(ideal) at xy: the local magnification of the lens.
  Eigen::Matrix2d jacobian(const Eigen::Vector2d& xy) const;
  // Normalised distorted → ideal, by Newton's method on distort() (converges to
  // 1e-15 within the field of any lens whose map is monotonic there).
  Eigen::Vector2d undistort(const Eigen::Vector2d& xy_d) const;
};

// Keys k1, k2, p1, p2, k3 (each optional, default 0); errors name file and path.
LensDistortion lens_distortion_from_json(const JsonReader& in);
nlohmann::json lens_distortion_to_json(const LensDistortion& d);

}  // namespace windbob::synth
