#pragma once
// What the 3-D estimators read (one run's ball positions in the pivot frame, a
// row per frame, and where the camera saw them from) and what they return (the
// horizontal wind's speed and direction, a row per input frame).
//
// Direction ψ: the angle of the horizontal wind from x (the image's downwind
// side of the swing plane) towards y (away from the camera), in degrees;
// ψ = 0 is the planar case.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace windbob::estimate {

struct PositionHistory {
  std::vector<std::int64_t> frame;
  std::vector<double> t_s;
  std::vector<Eigen::Vector3d> p_m;  // NaN: no ball (or its ray missed the sphere)
  Eigen::Vector3d camera_centre_m = Eigen::Vector3d::Zero();  // pivot frame

  std::size_t size() const { return t_s.size(); }
  bool has_position(std::size_t k) const { return p_m[k].allFinite(); }
  // Throws std::invalid_argument naming the problem (sizes, time order, a
  // camera at the pivot).
  void validate() const;
};

struct WindVectorSeries {
  std::string method;  // equilibrium_3d | ekf_3d | ekf_3d_smoothed
  std::vector<std::int64_t> frame;
  std::vector<double> t_s;
  std::vector<double> speed_m_s, speed_sigma_m_s;  // |w| and its 1σ
  std::vector<double> dir_deg, dir_sigma_deg;      // ψ and its 1σ
  std::vector<double> residual_m;  // ekf_3d: the innovation at the ball's distance; NaN: none

  std::size_t size() const { return t_s.size(); }
  static WindVectorSeries empty_like(const PositionHistory& h, std::string method);
};

// ψ in degrees from the wind's components (atan2(w_y, w_x)).
double wind_direction_deg(double wx_m_s, double wy_m_s);

}  // namespace windbob::estimate
