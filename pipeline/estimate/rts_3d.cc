#include "pipeline/estimate/rts_3d.h"

#include <Eigen/LU>
#include <cmath>

namespace windbob::estimate {

Smoothed3d rts_smooth_3d(const Ekf3dPass& pass) {
  const std::size_t n = pass.steps.size();
  Smoothed3d s;
  s.x.assign(n, Vector8::Constant(std::nan("")));
  s.P.assign(n, Matrix8::Zero());
  std::size_t first = 0;
  while (first < n && !pass.steps[first].measured) ++first;
  if (first == n) return s;
  s.x[n - 1] = pass.steps[n - 1].x_filt;
  s.P[n - 1] = pass.steps[n - 1].P_filt;
  for (std::size_t k = n - 1; k-- > first;) {
    const Ekf3dStep& now = pass.steps[k];
    const Ekf3dStep& next = pass.steps[k + 1];
    // Gain C = P_k|k Φᵀ P_k+1|k⁻¹, through an LU solve of the symmetric system.
    const Matrix8 C = next.P_pred.fullPivLu().solve(next.phi * now.P_filt).transpose();
    s.x[k] = now.x_filt + C * (s.x[k + 1] - next.x_pred);
    s.P[k] = now.P_filt + C * (s.P[k + 1] - next.P_pred) * C.transpose();
  }
  return s;
}

WindVectorSeries smoothed_wind_3d(const PositionHistory& history, const Ekf3dPass& pass) {
  const Smoothed3d s = rts_smooth_3d(pass);
  return wind_vector_of(history, s.x, s.P, "ekf_3d_smoothed");
}

}  // namespace windbob::estimate
