#include <algorithm>
#include <cmath>
#include <numbers>

#include "datasets/reference/forces.h"

namespace windbob::reference {

WindFn steady_wind(const Eigen::Vector2d& wind_m_s) {
  return [wind_m_s](double) { return wind_m_s; };
}

WindFn ramped_wind(const Eigen::Vector2d& wind_m_s, double start_s, double ramp_s) {
  return [=](double t_s) -> Eigen::Vector2d {
    // Progress through the ramp, 0 before it and 1 after (a zero ramp is a step).
    const double progress =
        ramp_s > 0 ? std::clamp((t_s - start_s) / ramp_s, 0.0, 1.0) : (t_s > start_s ? 1.0 : 0.0);
    // Half a cosine: the blower's speed and its rate both start and end smoothly.
    return (0.5 - 0.5 * std::cos(std::numbers::pi * progress)) * wind_m_s;
  };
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
