#pragma once
// The throttle → wind calibration of a campaign, one per method: an ordinary
// least-squares line through the per-run means, wind = intercept + slope ·
// throttle, with the standard errors of both from the scatter about the line.

#include <cstddef>
#include <optional>
#include <vector>

namespace windbob::estimate {

struct CalibrationLine {
  double slope_m_s_per_pct = 0;
  double intercept_m_s = 0;
  // Standard errors s·sqrt((XᵀX)⁻¹) with s² = RSS/(n − 2); absent for n = 2.
  std::optional<double> slope_sigma_m_s_per_pct, intercept_sigma_m_s;
  std::optional<double> slope_intercept_correlation;
  double residual_rms_m_s = 0;  // sqrt(RSS / n)
  std::size_t n = 0;
};

// Throws std::invalid_argument with a clear message when fewer than two
// distinct throttles are given or the sizes differ.
CalibrationLine fit_calibration_line(const std::vector<double>& throttle_pct,
                                     const std::vector<double>& wind_m_s);

}  // namespace windbob::estimate
