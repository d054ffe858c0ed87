#pragma once
// The Rauch–Tung–Striebel smoother over a 3-D EKF pass (ekf_3d.h): each
// frame's state and covariance given every frame, before and after it, from
// the pass's predictions, filtered states and transition matrices. Method name
// "ekf_3d_smoothed".

#include <vector>

#include "pipeline/estimate/ekf_3d.h"

namespace windbob::estimate {

struct Smoothed3d {
  std::vector<Vector8> x;  // NaN before the filter's first measured frame
  std::vector<Matrix8> P;
};

Smoothed3d rts_smooth_3d(const Ekf3dPass& pass);
WindVectorSeries smoothed_wind_3d(const PositionHistory& history, const Ekf3dPass& pass);

}  // namespace windbob::estimate
