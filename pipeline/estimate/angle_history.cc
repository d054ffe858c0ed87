#include "pipeline/estimate/angle_history.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace windbob::estimate {

bool AngleHistory::has_theta(std::size_t k) const { return std::isfinite(theta_rad[k]); }

double AngleHistory::sigma_theta(std::size_t k) const {
  return k < sigma_theta_rad.size() ? sigma_theta_rad[k] : std::numeric_limits<double>::quiet_NaN();
}

void AngleHistory::validate(bool need_rates) const {
  const std::size_t n = t_s.size();
  auto check = [&](const std::vector<double>& v, const char* name) {
    if (v.size() != n)
      throw std::invalid_argument(std::string("angle history: ") + name + " has " +
                                  std::to_string(v.size()) + " entries, t_s has " +
                                  std::to_string(n));
  };
  if (frame.size() != n)
    throw std::invalid_argument("angle history: frame and t_s differ in length");
  check(theta_rad, "theta_rad");
  if (!sigma_theta_rad.empty()) check(sigma_theta_rad, "sigma_theta_rad");
  if (need_rates) {
    check(theta_dot_rad_s, "theta_dot_rad_s");
    check(theta_ddot_rad_s2, "theta_ddot_rad_s2");
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(t_s[k]))
      throw std::invalid_argument("angle history: t_s is not finite at frame " +
                                  std::to_string(frame[k]));
    if (k > 0 && !(t_s[k] > t_s[k - 1]))
      throw std::invalid_argument("angle history: t_s does not increase at frame " +
                                  std::to_string(frame[k]));
  }
}

WindSeries WindSeries::empty_like(const AngleHistory& h, std::string method) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  WindSeries s;
  s.method = std::move(method);
  s.frame = h.frame;
  s.t_s = h.t_s;
  s.wind_m_s.assign(h.size(), nan);
  s.sigma_m_s.assign(h.size(), nan);
  s.residual.assign(h.size(), nan);
  s.outlier.assign(h.size(), 0);
  return s;
}

}  // namespace windbob::estimate
