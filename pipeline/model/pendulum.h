#pragma once
// The equations of motion (docs/physics.md), written once and templated on the scalar:
// the simulator, the fits (Ceres autodiff) and the EKF all instantiate these.
//
// Frame: pivot at the origin, x along the primary wind, z up. Bob at p = L n.

#include <Eigen/Core>
#include <cmath>

#include "pipeline/model/parameters.h"
#include "pipeline/model/scalar.h"

namespace windbob::model {

template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Vec2 = Eigen::Matrix<T, 2, 1>;

// The wind profile: the wind at height h above the rest position over the wind
// at rest (where the anemometer is held): linear shear, times a Gaussian jet
// whose axis is at the rest height.
template <typename T>
T wind_profile_factor(const ExtraTerms<T>& X, const T& height_above_rest_m) {
  using std::exp;
  const T& h = height_above_rest_m;
  T f = T(1) + X.wind_shear_per_m * h;
  if (value_of(X.jet_curvature_per_m2) != 0.0) f = f * exp(-X.jet_curvature_per_m2 * h * h);
  return f;
}

// Wind felt by the ball: the wind at the rest height, scaled by the profile at
// the ball's height above rest (z + L).
template <typename T>
Vec3<T> wind_at_ball(const Params<T>& P, const Vec3<T>& p, const Vec2<T>& wind) {
  const T scale = wind_profile_factor(P.terms, T(p.z() + P.length_m));
  return Vec3<T>(wind.x() * scale, wind.y() * scale, T(0));
}

// Total external force on the bob except string tension: gravity (less
// buoyancy), aerodynamic drag on the air-relative velocity u = ṗ − w, and the
// extra terms. `wind` is the horizontal wind at the rest height.
template <typename T>
Vec3<T> external_force(const Params<T>& P, const Vec3<T>& p, const Vec3<T>& v,
                       const Vec2<T>& wind) {
  using std::pow;
  using std::sqrt;
  using std::tanh;
  const ExtraTerms<T>& X = P.terms;
  Vec3<T> F(T(0), T(0), -P.gravitational_mass_kg() * P.gravity_m_s2);

  const Vec3<T> w = wind_at_ball(P, p, wind);
  const Vec3<T> u = v - w;
  // Guarded |u|: the free swing starts from rest in still air, where |u| has no
  // derivative; ε keeps autodiff finite and is invisible physically.
  const T speed = sqrt(u.squaredNorm() + T(kSpeedGuard_m_s * kSpeedGuard_m_s));
  T cd = P.drag_coefficient;
  if (value_of(X.reynolds_cd_exponent) != 0.0) {
    const T reynolds = P.air_density_kg_m3 * speed * P.ball_diameter_m / P.air_viscosity_pa_s;
    cd = cd * pow(reynolds / T(kReynoldsRef), X.reynolds_cd_exponent);
  }
  if (value_of(X.wake_asymmetry) != 0.0) {
    // Swinging downwind the ball runs into its own wake and feels less drag.
    const T wind_speed = sqrt(w.squaredNorm() + T(kSpeedGuard_m_s * kSpeedGuard_m_s));
    const T along = v.dot(w) / wind_speed;
    cd = cd * (T(1) - X.wake_asymmetry * tanh(along / T(kWakeSpeed_m_s)));
  }
  const T c = T(0.5) * P.air_density_kg_m3 * cd * P.area_m2();
  F -= c * speed * u;

  F -= X.linear_damping_kg_s * v;

  if (value_of(X.coulomb_torque_n_m) != 0.0) {
    const T vs = sqrt(v.squaredNorm() + T(kCoulombSpeed_m_s * kCoulombSpeed_m_s));
    F -= (X.coulomb_torque_n_m / P.length_m) * v / vs;
  }

  if (value_of(X.pivot_stiffness_n_m_rad) != 0.0) {
    // Torque −kθ about the pivot is a force kθ/L along the tangent towards the
    // downward vertical; that tangent, (I − n nᵀ)(−ẑ), has length sin θ.
    const T len = p.norm();
    const Vec3<T> n = p / len;
    const T horiz = sqrt(n.x() * n.x() + n.y() * n.y() + T(1e-24));
    const T theta = atan2(horiz, -n.z());
    const T theta_over_sin = value_of(horiz) < 1e-6 ? T(1) : theta / horiz;
    const Vec3<T> down(T(0), T(0), T(-1));
    const Vec3<T> tangent_down = down - n * n.dot(down);
    F += (X.pivot_stiffness_n_m_rad * theta_over_sin / P.length_m) * tangent_down;
  }
  return F;
}

// Cartesian, singularity-free form: p̈ = (I − n nᵀ) F / m − (|ṗ|²/L) n.
// Uses the current |p| for n so that small drift does not bias the direction.
template <typename T>
Vec3<T> cartesian_acceleration(const Params<T>& P, const Vec3<T>& p, const Vec3<T>& v,
                               const Vec2<T>& wind) {
  const Vec3<T> F = external_force(P, p, v, wind);
  const T len = p.norm();
  const Vec3<T> n = p / len;
  const Vec3<T> tangential = F - n * n.dot(F);
  return tangential / P.inertial_mass_kg() - (v.squaredNorm() / len) * n;
}

// String tension T = n·F + m|ṗ|²/L; negative means the string went slack.
template <typename T>
T string_tension_n(const Params<T>& P, const Vec3<T>& p, const Vec3<T>& v,
                   const Vec2<T>& wind) {
  const Vec3<T> F = external_force(P, p, v, wind);
  const Vec3<T> n = p / p.norm();
  return n.dot(F) + P.inertial_mass_kg() * v.squaredNorm() / p.norm();
}

// Spherical (textbook) form. Singular at θ = 0 where φ is undefined; use the
// Cartesian form to simulate, this one to check it.
template <typename T>
void spherical_acceleration(const Params<T>& P, const T& theta, const T& phi,
                            const T& theta_dot, const T& phi_dot, const Vec2<T>& wind,
                            T* theta_ddot, T* phi_ddot) {
  using std::cos;
  using std::sin;
  const T st = sin(theta), ct = cos(theta), sp = sin(phi), cp = cos(phi);
  const T L = P.length_m;
  const Vec3<T> n(st * cp, st * sp, -ct);
  const Vec3<T> e_theta(ct * cp, ct * sp, st);
  const Vec3<T> e_phi(-sp, cp, T(0));
  const Vec3<T> p = L * n;
  const Vec3<T> v = L * theta_dot * e_theta + L * st * phi_dot * e_phi;
  const Vec3<T> F = external_force(P, p, v, wind);
  const T mL = P.inertial_mass_kg() * L;
  *theta_ddot = st * ct * phi_dot * phi_dot + F.dot(e_theta) / mL;
  *phi_ddot = (T(-2) * ct * theta_dot * phi_dot + F.dot(e_phi) / mL) / st;
}

// Planar reduction (φ = 0, w_y = 0, W = w_x): what one side-on camera sees.
// θ̈ from θ, θ̇ and the wind W at the rest height, with every extra term.
template <typename T>
T planar_theta_ddot(const Params<T>& P, const T& theta, const T& theta_dot, const T& W) {
  using std::cos;
  using std::pow;
  using std::sin;
  using std::sqrt;
  using std::tanh;
  const ExtraTerms<T>& X = P.terms;
  const T st = sin(theta), ct = cos(theta);
  const T L = P.length_m;
  const T Wb = W * wind_profile_factor(X, T(L * (T(1) - ct)));
  const T s = L * theta_dot - Wb * ct;  // u·e_θ
  const T speed = sqrt(s * s + Wb * Wb * st * st + T(kSpeedGuard_m_s * kSpeedGuard_m_s));
  T cd = P.drag_coefficient;
  if (value_of(X.reynolds_cd_exponent) != 0.0) {
    const T reynolds = P.air_density_kg_m3 * speed * P.ball_diameter_m / P.air_viscosity_pa_s;
    cd = cd * pow(reynolds / T(kReynoldsRef), X.reynolds_cd_exponent);
  }
  if (value_of(X.wake_asymmetry) != 0.0) {
    const T along = L * theta_dot * ct * Wb / sqrt(Wb * Wb + T(kSpeedGuard_m_s * kSpeedGuard_m_s));
    cd = cd * (T(1) - X.wake_asymmetry * tanh(along / T(kWakeSpeed_m_s)));
  }
  const T c = T(0.5) * P.air_density_kg_m3 * cd * P.area_m2();
  T force = -P.gravitational_mass_kg() * P.gravity_m_s2 * st - c * speed * s;
  force -= X.linear_damping_kg_s * L * theta_dot;
  if (value_of(X.coulomb_torque_n_m) != 0.0) {
    const T v = L * theta_dot;
    force -= (X.coulomb_torque_n_m / L) * v / sqrt(v * v + T(kCoulombSpeed_m_s * kCoulombSpeed_m_s));
  }
  force -= X.pivot_stiffness_n_m_rad * theta / L;
  return force / (P.inertial_mass_kg() * L);
}

// One classical RK4 step of the planar model with constant wind over the step.
// Templated so Ceres can differentiate a simulated θ(t) through the integrator.
template <typename T>
void planar_rk4_step(const Params<T>& P, const T& W, const T& h, T* theta, T* theta_dot) {
  const T th = *theta, om = *theta_dot;
  const T k1t = om, k1o = planar_theta_ddot(P, th, om, W);
  const T k2t = om + T(0.5) * h * k1o;
  const T k2o = planar_theta_ddot(P, th + T(0.5) * h * k1t, k2t, W);
  const T k3t = om + T(0.5) * h * k2o;
  const T k3o = planar_theta_ddot(P, th + T(0.5) * h * k2t, k3t, W);
  const T k4t = om + h * k3o;
  const T k4o = planar_theta_ddot(P, th + h * k3t, k4t, W);
  *theta = th + h / T(6) * (k1t + T(2) * k2t + T(2) * k3t + k4t);
  *theta_dot = om + h / T(6) * (k1o + T(2) * k2o + T(2) * k3o + k4o);
}

}  // namespace windbob::model
