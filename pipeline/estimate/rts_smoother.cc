#include "pipeline/estimate/rts_smoother.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace windbob::estimate {

std::vector<SmoothedState> rts_smooth(const EkfPass& pass) {
  const auto& s = pass.steps;
  std::vector<SmoothedState> out(s.size());
  if (s.empty()) return out;
  out.back() = {s.back().x_filt, s.back().P_filt};
  for (std::size_t k = s.size() - 1; k-- > 0;) {
    const EkfStep& next = s[k + 1];
    // C = P_k|k Φᵀ P_pred⁻¹, via a solve with the (symmetric) predicted P.
    const Matrix3 C = next.P_pred.ldlt().solve(next.phi * s[k].P_filt).transpose();
    out[k].x = s[k].x_filt + C * (out[k + 1].x - next.x_pred);
    Matrix3 P = s[k].P_filt + C * (out[k + 1].P - next.P_pred) * C.transpose();
    out[k].P = 0.5 * (P + P.transpose());
  }
  return out;
}

WindSeries smoothed_wind(const AngleHistory& h, const std::vector<SmoothedState>& states) {
  WindSeries out = WindSeries::empty_like(h, "ekf_smoothed");
  for (std::size_t k = 0; k < states.size(); ++k) {
    out.wind_m_s[k] = states[k].x(2);
    out.sigma_m_s[k] = std::sqrt(std::max(states[k].P(2, 2), 0.0));
  }
  return out;
}

}  // namespace windbob::estimate
