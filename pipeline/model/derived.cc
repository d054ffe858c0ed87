#include "pipeline/model/derived.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "pipeline/model/pendulum.h"

namespace windbob::model {

double equilibrium_theta_base_rad(const ParamsD& P, double W) {
  const double c = P.drag_constant_kg_m();
  return std::atan(c * W * std::abs(W) / (P.ball_mass_kg * P.gravity_m_s2));
}

double equilibrium_theta_rad(const ParamsD& P, double W) {
  const double eps = 1e-9;
  double lo = -std::numbers::pi / 2 + eps, hi = std::numbers::pi / 2 - eps;
  auto f = [&](double th) { return planar_theta_ddot<double>(P, th, 0.0, W); };
  double flo = f(lo);
  // θ̈ falls from positive to negative across the equilibrium.
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double fm = f(mid);
    if ((fm > 0) == (flo > 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

double wind_from_equilibrium_m_s(const ParamsD& P, double theta_rad) {
  const double c = P.drag_constant_kg_m();
  const double w = std::sqrt(P.ball_mass_kg * P.gravity_m_s2 * std::abs(std::tan(theta_rad)) / c);
  return theta_rad < 0 ? -w : w;
}

SmallOscillation small_oscillation(const ParamsD& P, double W) {
  SmallOscillation s;
  s.theta_eq_rad = equilibrium_theta_base_rad(P, W);
  const double ct = std::cos(s.theta_eq_rad);
  s.omega0_rad_s = std::sqrt(P.gravity_m_s2 / (P.length_m * ct));
  s.sigma_1_s = P.drag_constant_kg_m() / (2 * P.ball_mass_kg) * std::abs(W) * (1 + ct * ct);
  const double d = s.omega0_rad_s * s.omega0_rad_s - s.sigma_1_s * s.sigma_1_s;
  s.omega_d_rad_s = d > 0 ? std::sqrt(d) : 0.0;
  return s;
}

double large_amplitude_period_s(const ParamsD& P, double amplitude_rad) {
  if (!(amplitude_rad > 0 && amplitude_rad < std::numbers::pi))
    throw std::invalid_argument("amplitude must lie in (0, π)");
  return 4 * std::sqrt(P.length_m / P.gravity_m_s2) *
         std::comp_ellint_1(std::sin(amplitude_rad / 2));
}

double reynolds_number(const ParamsD& P, double speed_m_s) {
  return P.air_density_kg_m3 * std::abs(speed_m_s) * P.ball_diameter_m / P.air_viscosity_pa_s;
}

double sphere_cd_correlation(double re) {
  if (!(re > 0)) throw std::invalid_argument("Reynolds number must be > 0");
  const double a = re / 5.0;
  const double b = re / 2.63e5;
  const double d = re / 1e6;
  return 24.0 / re + 2.6 * a / (1 + std::pow(a, 1.52)) +
         0.411 * std::pow(b, -7.94) / (1 + std::pow(b, -8.0)) + 0.25 * d / (1 + d);
}

}  // namespace windbob::model
