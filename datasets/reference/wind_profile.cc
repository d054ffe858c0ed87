#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "datasets/reference/forces.h"

namespace windbob::reference {

WindFn ramped_wind(const Eigen::Vector2d& wind_m_s, double start_s, double ramp_s) {
  return [=](double t_s) -> Eigen::Vector2d {
    if (t_s <= start_s) return Eigen::Vector2d::Zero();
    if (ramp_s <= 0) return wind_m_s;  // a step
    // Half a cosine over the ramp: the blower's speed and its rate both start
    // and end smoothly (time into the ramp, at most its length).
    const double into_s = std::min(t_s - start_s, ramp_s);
    return (0.5 - 0.5 * std::cos(std::numbers::pi * into_s / ramp_s)) * wind_m_s;
  };
}

// Steady: a step that came before any time.
WindFn steady_wind(const Eigen::Vector2d& wind_m_s) {
  return ramped_wind(wind_m_s, -std::numeric_limits<double>::infinity(), 0);
}

namespace detail {

double profile_factor(const WindProfile& profile, double height_above_rest_m) {
  switch (profile.kind) {
    case WindProfile::Kind::kUniform:
      return 1.0;
    case WindProfile::Kind::kLinear:
      return 1.0 + profile.shear_per_m * height_above_rest_m;
    case WindProfile::Kind::kGaussian: {
      const double s = height_above_rest_m / profile.half_width_m;
      return std::exp(-0.5 * s * s);
    }
  }
  return 1.0;
}

}  // namespace detail
}  // namespace windbob::reference
