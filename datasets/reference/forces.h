#pragma once
// The forces of the reference simulator, in Cartesian terms at the bob (private
// to datasets/reference: the simulator and the equilibrium solver share them).

#include <Eigen/Core>

#include "datasets/reference/reference_pendulum.h"

namespace windbob::reference::detail {

// Speed added in quadrature so |u| and C_d(Re) stay smooth at u = 0 (Re > 0).
inline constexpr double kSpeedGuard_m_s = 1e-6;
// Angular speed below which Coulomb friction fades in (tanh): physically
// invisible, and keeps the right-hand side smooth for the adaptive integrator.
inline constexpr double kFrictionOmega_rad_s = 1e-3;

double ball_volume_m3(const Physics& physics);
double ball_area_m2(const Physics& physics);
double inertial_mass_kg(const Physics& physics);  // m + C_a ρ V

// Wind-speed factor of the profile at height h above the rest height.
double profile_factor(const WindProfile& profile, double height_above_rest_m);

// Every force on the bob except the string tension and the pivot stiffness
// (which is a torque, handled as a potential): gravity (less buoyancy), the
// flow's own acceleration (Froude–Krylov), drag with the wake, viscous damping,
// pivot friction and string drag taken to the bob. wind_m_s and dwind_dt_m_s2
// are on the jet's axis.
Eigen::Vector3d external_force_n(const Physics& physics, const Eigen::Vector3d& p_m,
                                 const Eigen::Vector3d& v_m_s, const Eigen::Vector2d& wind_m_s,
                                 const Eigen::Vector2d& dwind_dt_m_s2);

// Whether the force needs dw/dt (Froude–Krylov is on).
bool needs_wind_rate(const Physics& physics);

}  // namespace windbob::reference::detail
