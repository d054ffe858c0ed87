#pragma once
// Rauch–Tung–Striebel smoothing of an EKF pass, for offline runs: every frame's
// estimate then uses the whole run, before and after it. With the pass's
// linearisation (transition Φ_k, predicted P_k|k−1):
//   C_k = P_k|k Φ_{k+1}ᵀ P_{k+1|k}⁻¹
//   x_k|N = x_k|k + C_k (x_{k+1|N} − x_{k+1|k})
//   P_k|N = P_k|k + C_k (P_{k+1|N} − P_{k+1|k}) C_kᵀ

#include <vector>

#include "pipeline/estimate/ekf.h"

namespace windbob::estimate {

struct SmoothedState {
  Vector3 x;
  Matrix3 P;
};

std::vector<SmoothedState> rts_smooth(const EkfPass& pass);

// Smoothed W and σ at every frame. Method name "ekf_smoothed".
WindSeries smoothed_wind(const AngleHistory& history, const std::vector<SmoothedState>& states);

}  // namespace windbob::estimate
