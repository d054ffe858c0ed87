#pragma once
// Physical parameters of the ball-on-a-string pendulum (docs/physics.md), templated on
// the scalar so Ceres Jets can flow through any of them during a fit.

#include <cmath>
#include <numbers>

namespace windbob::model {

// Physical terms beyond the base model (docs/physics.md). All zero (and buoyancy off)
// is the base model. The synthetic generator switches them on as hidden effects;
// the discrepancy workflow fits them as candidates. Identifiers in comments are
// the effect names shared by specs, truth files and `windbob-diagnose`.
template <typename T>
struct ExtraTerms {
  T added_mass_coeff{0};         // added_mass: C_a, inertia m + C_a ρ V
  bool buoyancy = false;         // added_mass: weight (m − ρ V) g
  T linear_damping_kg_s{0};      // linear_damping: F = −b ṗ
  T coulomb_torque_n_m{0};       // coulomb_friction: pivot torque opposing rotation
  T pivot_stiffness_n_m_rad{0};  // pivot_stiffness: torque −k θ towards the vertical
  T reynolds_cd_exponent{0};     // reynolds_cd: C_d(Re) = C_d (Re/Re_ref)^β
  T wind_shear_per_m{0};         // wind_shear: w(z) = w (1 + s (z + L))
  T wake_asymmetry{0};           // wake_asymmetry: drag × (1 − a tanh(ṗ·ŵ / v_ref))
  T jet_curvature_per_m2{0};     // jet_profile: w(h) = w exp(−κ h²), κ = 1 / (2 σ_jet²)

  template <typename U>
  ExtraTerms<U> cast() const {
    ExtraTerms<U> o;
    o.added_mass_coeff = U(added_mass_coeff);
    o.buoyancy = buoyancy;
    o.linear_damping_kg_s = U(linear_damping_kg_s);
    o.coulomb_torque_n_m = U(coulomb_torque_n_m);
    o.pivot_stiffness_n_m_rad = U(pivot_stiffness_n_m_rad);
    o.reynolds_cd_exponent = U(reynolds_cd_exponent);
    o.wind_shear_per_m = U(wind_shear_per_m);
    o.wake_asymmetry = U(wake_asymmetry);
    o.jet_curvature_per_m2 = U(jet_curvature_per_m2);
    return o;
  }
};

// Smoothing scales of the non-smooth terms: small enough to be physically
// invisible, large enough to keep RK4 and automatic differentiation well behaved.
inline constexpr double kSpeedGuard_m_s = 1e-6;     // |u| = sqrt(u·u + ε²)
inline constexpr double kCoulombSpeed_m_s = 5e-3;   // sign(v) ≈ v / sqrt(v² + v_c²)
inline constexpr double kWakeSpeed_m_s = 0.05;      // sign(v·ŵ) ≈ tanh(v·ŵ / v_ref)
inline constexpr double kReynoldsRef = 1.35e4;      // Re of a 40 mm ball at 5 m/s

template <typename T>
struct Params {
  T ball_mass_kg{0.0027};
  T ball_diameter_m{0.040};
  T length_m{0.60};  // pivot to ball centre: string length + D/2
  T air_density_kg_m3{1.225};
  T air_viscosity_pa_s{1.81e-5};
  T gravity_m_s2{9.81};
  T drag_coefficient{0.45};
  ExtraTerms<T> terms;

  T radius_m() const { return ball_diameter_m / T(2); }
  T area_m2() const { return T(std::numbers::pi) * radius_m() * radius_m(); }
  T volume_m3() const {
    return T(4.0 / 3.0 * std::numbers::pi) * radius_m() * radius_m() * radius_m();
  }
  // c = ½ ρ C_d A, so that F_D = −c |u| u.
  T drag_constant_kg_m() const {
    return T(0.5) * air_density_kg_m3 * drag_coefficient * area_m2();
  }
  // Mass that accelerates: the ball plus the air it drags along.
  T inertial_mass_kg() const {
    return ball_mass_kg + terms.added_mass_coeff * air_density_kg_m3 * volume_m3();
  }
  // Mass that gravity pulls on, less buoyancy when that term is on.
  T gravitational_mass_kg() const {
    return terms.buoyancy ? ball_mass_kg - air_density_kg_m3 * volume_m3() : ball_mass_kg;
  }

  template <typename U>
  Params<U> cast() const {
    Params<U> o;
    o.ball_mass_kg = U(ball_mass_kg);
    o.ball_diameter_m = U(ball_diameter_m);
    o.length_m = U(length_m);
    o.air_density_kg_m3 = U(air_density_kg_m3);
    o.air_viscosity_pa_s = U(air_viscosity_pa_s);
    o.gravity_m_s2 = U(gravity_m_s2);
    o.drag_coefficient = U(drag_coefficient);
    o.terms = terms.template cast<U>();
    return o;
  }
};

using ParamsD = Params<double>;

}  // namespace windbob::model
