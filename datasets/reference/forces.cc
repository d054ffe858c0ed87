#include "datasets/reference/forces.h"

#include <Eigen/Geometry>
#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <numbers>

namespace windbob::reference::detail {

namespace {

Eigen::Vector3d horizontal(const Eigen::Vector2d& w) { return {w.x(), w.y(), 0.0}; }

// 0 below 0, 1 above 1, C¹ in between.
double smooth_step(double x) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  return x * x * (3 - 2 * x);
}

// Air-relative velocity of the ball, with the wake: moving downwind the ball
// sits in the air its own wake drags along, so the wind it feels drops by up to
// wake_deficit; moving upwind it meets undisturbed air.
Eigen::Vector3d ball_relative_velocity(const Physics& P, const Eigen::Vector3d& v,
                                       const Eigen::Vector3d& w) {
  Eigen::Vector3d felt = w;
  const double w_norm = w.norm();
  if (P.wake_deficit != 0 && w_norm > 1e-12) {
    const double v_down = v.dot(w) / w_norm;
    felt *= 1.0 - P.wake_deficit * smooth_step(v_down / P.wake_speed_m_s);
  }
  return v - felt;
}

// String drag, taken to the bob: the element at fraction s of the string moves
// at s·v and feels the profile's wind at its own height; only the flow across
// the string drags it. The force at the bob with the same moment about the
// pivot is L ∫ s f(s) ds.
Eigen::Vector3d string_drag_at_bob_n(const Physics& P, const Eigen::Vector3d& p,
                                     const Eigen::Vector3d& v, const Eigen::Vector2d& wind) {
  using Gauss = boost::math::quadrature::gauss<double, 12>;
  const double L = p.norm();
  const Eigen::Vector3d n = p / L;
  const double c = 0.5 * P.air_density_kg_m3 * P.string_drag_coefficient * P.string_diameter_m;
  const auto per_length = [&](double s) -> Eigen::Vector3d {
    const double height = s * p.z() + P.length_m;
    const Eigen::Vector3d u = s * v - profile_factor(P.wind_profile, height) * horizontal(wind);
    const Eigen::Vector3d across = u - n * n.dot(u);
    const double speed = std::sqrt(across.squaredNorm() + kSpeedGuard_m_s * kSpeedGuard_m_s);
    return -c * speed * across;
  };
  Eigen::Vector3d moment_integral = Eigen::Vector3d::Zero();
  // Gauss–Legendre on [0, 1]: the stored abscissae are the non-negative half of [−1, 1].
  const auto& x = Gauss::abscissa();
  const auto& wt = Gauss::weights();
  for (size_t i = 0; i < x.size(); ++i) {
    for (const double sign : {1.0, -1.0}) {
      if (sign < 0 && x[i] == 0) continue;
      const double s = 0.5 * (1 + sign * x[i]);
      moment_integral += 0.5 * wt[i] * s * per_length(s);
    }
  }
  return L * moment_integral;
}

// Coulomb friction at the pivot: a torque of size τ against the angular velocity
// ω = p × v / L², passed to the bob as the force F with p × F equal to it.
Eigen::Vector3d pivot_friction_at_bob_n(const Physics& P, const Eigen::Vector3d& p,
                                        const Eigen::Vector3d& v) {
  const double L2 = p.squaredNorm();
  const Eigen::Vector3d omega = p.cross(v) / L2;
  const double w = omega.norm();
  const double x = w / kFrictionOmega_rad_s;
  // tanh(x)/x → 1 as x → 0: the torque fades in linearly at rest.
  const double ratio = x < 1e-8 ? 1.0 : std::tanh(x) / x;
  const Eigen::Vector3d torque =
      -P.pivot_friction_torque_n_m * ratio * omega / kFrictionOmega_rad_s;
  return torque.cross(p) / L2;
}

}  // namespace

double ball_volume_m3(const Physics& P) {
  const double r = P.diameter_m / 2;
  return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

double ball_area_m2(const Physics& P) {
  const double r = P.diameter_m / 2;
  return std::numbers::pi * r * r;
}

double inertial_mass_kg(const Physics& P) {
  return P.mass_kg + P.added_mass_coeff * P.air_density_kg_m3 * ball_volume_m3(P);
}

bool needs_wind_rate(const Physics& P) { return P.buoyancy || P.added_mass_coeff != 0; }

Eigen::Vector3d external_force_n(const Physics& P, const Eigen::Vector3d& p,
                                 const Eigen::Vector3d& v, const Eigen::Vector2d& wind,
                                 const Eigen::Vector2d& dwind_dt) {
  const double rho_v = P.air_density_kg_m3 * ball_volume_m3(P);
  const double factor = profile_factor(P.wind_profile, p.z() + P.length_m);
  const Eigen::Vector3d w = factor * horizontal(wind);

  // Buoyancy is the pressure gradient of air at rest, ρV(−g); the air's own
  // acceleration adds ρV dw/dt, and the air carried along (C_a ρV) is pushed
  // by it too.
  Eigen::Vector3d F(0, 0, -(P.buoyancy ? P.mass_kg - rho_v : P.mass_kg) * P.gravity_m_s2);
  const double fk_volume = (P.buoyancy ? 1.0 : 0.0) + P.added_mass_coeff;
  if (fk_volume != 0) F += fk_volume * rho_v * factor * horizontal(dwind_dt);

  const Eigen::Vector3d u = ball_relative_velocity(P, v, w);
  const double speed = std::sqrt(u.squaredNorm() + kSpeedGuard_m_s * kSpeedGuard_m_s);
  const double cd = drag_coefficient_at(P, reynolds_number(P, speed));
  F -= 0.5 * P.air_density_kg_m3 * cd * ball_area_m2(P) * speed * u;

  F -= P.linear_damping_kg_s * v;
  if (P.pivot_friction_torque_n_m != 0) F += pivot_friction_at_bob_n(P, p, v);
  if (P.string_diameter_m > 0) F += string_drag_at_bob_n(P, p, v, wind);
  return F;
}

}  // namespace windbob::reference::detail
