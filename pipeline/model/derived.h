#pragma once
// Closed-form and numerically solved quantities of the model: equilibrium,
// small oscillations about it, Reynolds number and a sphere drag correlation.

#include "pipeline/model/parameters.h"

namespace windbob::model {

// Base model (docs/physics.md): tan θ_eq = c W² / (m g); sign follows W (θ > 0 downwind).
double equilibrium_theta_base_rad(const ParamsD& params, double wind_m_s);

// Equilibrium of the full planar model (every extra term), solved by bisection
// on θ̈(θ, 0, W) = 0 over (−π/2, π/2). Equals the base form when terms are off.
double equilibrium_theta_rad(const ParamsD& params, double wind_m_s);

// The equilibrium estimator: W = sign(θ) sqrt(m g |tan θ| / c).
double wind_from_equilibrium_m_s(const ParamsD& params, double theta_rad);

// Linearised motion about equilibrium, δθ̈ + 2σ δθ̇ + ω0² δθ = 0 (base model).
struct SmallOscillation {
  double theta_eq_rad = 0;
  double omega0_rad_s = 0;   // sqrt(g / (L cos θ_eq))
  double sigma_1_s = 0;      // (c / 2m) W (1 + cos² θ_eq)
  double omega_d_rad_s = 0;  // sqrt(ω0² − σ²), 0 when overdamped
};
SmallOscillation small_oscillation(const ParamsD& params, double wind_m_s);

// Period of an undamped swing of amplitude θ0: 4 sqrt(L/g) K(sin(θ0/2)).
double large_amplitude_period_s(const ParamsD& params, double amplitude_rad);

// Re = ρ |u| D / μ.
double reynolds_number(const ParamsD& params, double speed_m_s);

// Smooth sphere drag correlation over 0.1 < Re < 1e6 (Morrison 2013, "An
// Introduction to Fluid Mechanics", eq. 14.16): ≈ 0.39 at Re = 1.35e4.
double sphere_cd_correlation(double reynolds);

}  // namespace windbob::model
