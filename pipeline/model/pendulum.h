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

// The wind profile: the wind at height h above the rest position over the wind
// at rest (where the anemometer is held), from the effects that shape it.
template <typename T>
T wind_profile_factor(const Params<T>& P, const T& height_above_rest_m) {
  return effects_wind_factor(P, height_above_rest_m);
}

// Wind felt by the ball: the wind at the rest height, scaled by the profile at
// the ball's height above rest (z + L).
template <typename T>
Vec3<T> wind_at_ball(const Params<T>& P, const Vec3<T>& p, const Vec2<T>& wind) {
  const T scale = wind_profile_factor(P, T(p.z() + P.length_m));
  return Vec3<T>(wind.x() * scale, wind.y() * scale, T(0));
}

// Total external force on the bob except string tension: gravity (less
// buoyancy), aerodynamic drag on the air-relative velocity u = ṗ − w, and the
// extra terms. `wind` is the horizontal wind at the rest height.
template <typename T>
Vec3<T> external_force(const Params<T>& P, const Vec3<T>& p, const Vec3<T>& v,
                       const Vec2<T>& wind) {
  using std::sqrt;
  Vec3<T> F(T(0), T(0), -P.gravitational_mass_kg() * P.gravity_m_s2);

  const Vec3<T> w = wind_at_ball(P, p, wind);
  const Vec3<T> u = v - w;
  // Guarded |u|: the free swing starts from rest in still air, where |u| has no
  // derivative; ε keeps autodiff finite and is invisible physically.
  const T speed = sqrt(u.squaredNorm() + T(kSpeedGuard_m_s * kSpeedGuard_m_s));
  const auto along = [&] {
    return T(v.dot(w) / sqrt(w.squaredNorm() + T(kSpeedGuard_m_s * kSpeedGuard_m_s)));
  };
  const T cd = effects_drag_coefficient(P, speed, along);
  const T c = T(0.5) * P.air_density_kg_m3 * cd * P.area_m2();
  F -= c * speed * u;
  add_effect_forces(P, p, v, wind, &F);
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
T string_tension_n(const Params<T>& P, const Vec3<T>& p, const Vec3<T>& v, const Vec2<T>& wind) {
  const Vec3<T> F = external_force(P, p, v, wind);
  const Vec3<T> n = p / p.norm();
  return n.dot(F) + P.inertial_mass_kg() * v.squaredNorm() / p.norm();
}

// Spherical (textbook) form. Singular at θ = 0 where φ is undefined; use the
// Cartesian form to simulate, this one to check it.
template <typename T>
void spherical_acceleration(const Params<T>& P, const T& theta, const T& phi, const T& theta_dot,
                            const T& phi_dot, const Vec2<T>& wind, T* theta_ddot, T* phi_ddot) {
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
// θ̈ from θ, θ̇ and the wind W at the rest height, with every effect.
template <typename T>
T planar_theta_ddot(const Params<T>& P, const T& theta, const T& theta_dot, const T& W) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T st = sin(theta), ct = cos(theta);
  const T L = P.length_m;
  const T Wb = W * wind_profile_factor(P, T(L * (T(1) - ct)));
  const T s = L * theta_dot - Wb * ct;  // u·e_θ
  const T speed = sqrt(s * s + Wb * Wb * st * st + T(kSpeedGuard_m_s * kSpeedGuard_m_s));
  const auto along = [&] {
    return T(L * theta_dot * ct * Wb / sqrt(Wb * Wb + T(kSpeedGuard_m_s * kSpeedGuard_m_s)));
  };
  const T cd = effects_drag_coefficient(P, speed, along);
  const T c = T(0.5) * P.air_density_kg_m3 * cd * P.area_m2();
  T force = -P.gravitational_mass_kg() * P.gravity_m_s2 * st - c * speed * s;
  add_effect_planar_forces(P, theta, theta_dot, W, &force);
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
