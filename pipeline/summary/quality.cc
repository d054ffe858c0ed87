#include "pipeline/summary/quality.h"

#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>

#include <fmt/format.h>

namespace windbob::estimate {

std::optional<std::pair<double, double>> nis_band(std::int64_t n) {
  if (n < 1) return std::nullopt;
  const boost::math::chi_squared chi2(static_cast<double>(n));
  const double tail = 0.5 * (1 - kNisBandProbability);
  const double lo = boost::math::quantile(chi2, tail) / n;
  const double hi = boost::math::quantile(boost::math::complement(chi2, tail)) / n;
  return std::pair{lo, hi};
}

std::vector<std::string> suspect_reasons(const store::SummaryRecord& r) {
  std::vector<std::string> why;
  if (!r.coverage)
    why.push_back("no frames in the window");
  else if (*r.coverage < kSuspectCoverage)
    // Rounded down, so that 79.6 % does not read "80 % < 80 %".
    why.push_back(fmt::format("coverage {:.0f} % < {:.0f} %", std::floor(100 * *r.coverage),
                              100 * kSuspectCoverage));
  if (r.corrupt_frames >= kSuspectCorruptFrames)
    why.push_back(fmt::format("{} damaged frame{} in the window", r.corrupt_frames,
                              r.corrupt_frames == 1 ? "" : "s"));
  if (r.ekf_mean_nis && r.ekf_nis_low && r.ekf_nis_high) {
    const double lo = *r.ekf_nis_low / kNisSuspectFactor, hi = *r.ekf_nis_high * kNisSuspectFactor;
    if (!(*r.ekf_mean_nis >= lo && *r.ekf_mean_nis <= hi))
      why.push_back(fmt::format("EKF NIS {:.2f} outside [{:.2f}, {:.2f}] ({:g}x its 95 % band)",
                                *r.ekf_mean_nis, lo, hi, kNisSuspectFactor));
  }
  if (r.outlier_share && *r.outlier_share > kSuspectOutlierShare)
    why.push_back(fmt::format("{:.0f} % of the dynamic estimates are outliers (> {:.0f} %)",
                              100 * *r.outlier_share, 100 * kSuspectOutlierShare));
  return why;
}

bool rests_on_damaged_frames(const store::SummaryRecord& r) {
  return r.corrupt_frames >= kSuspectCorruptFrames;
}

}  // namespace windbob::estimate
