#pragma once
// The reference simulator: a second, deliberately separate implementation of the
// ball on a string in wind, used only to make test truth. It shares no code with
// pipeline/model (it must not include it): the motion is written in another
// formulation (Lagrange's equations in the bob's horizontal coordinates q = (x, y),
// z = −sqrt(L² − |q|²), valid while the bob is below the pivot), integrated by an
// adaptive library integrator (Boost.Odeint, Dormand–Prince 5(4) with dense output),
// and every effect is defined by its physics (a drag curve, a jet profile, a
// friction law), not by the pipeline's fitted terms.
//
// Frame: pivot at the origin, x along the primary wind, z up.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <vector>

namespace windbob::reference {

// Horizontal wind on the jet's axis (the ball's rest height) at time t.
using WindFn = std::function<Eigen::Vector2d(double t_s)>;

// How C_d depends on the Reynolds number Re = ρ |u| D / μ of the air-relative speed.
struct DragLaw {
  enum class Kind {
    kConstant,     // C_d = drag_coefficient
    kPowerLaw,     // C_d = drag_coefficient (Re / reference_re)^exponent
    kSphereCurve,  // C_d = scale · standard sphere drag curve (Clift & Gauvin 1970)
  };
  Kind kind = Kind::kConstant;
  double exponent = 0;
  double reference_re = 0;  // kPowerLaw: Re at which C_d = drag_coefficient; 0: Re at 5 m/s
  double scale = 1;         // kSphereCurve
};

// The wind across the jet: how the speed the ball feels depends on its height
// above the rest position, h = z + L.
struct WindProfile {
  enum class Kind {
    kUniform,   // the same everywhere
    kLinear,    // w (1 + shear_per_m · h)
    kGaussian,  // w exp(−h² / (2 half_width_m²)): a jet whose axis is at the rest height
  };
  Kind kind = Kind::kUniform;
  double shear_per_m = 0;
  double half_width_m = 0;
};

// Physics of one set-up. Every effect defaults to off; all-off is the base model.
struct Physics {
  double mass_kg = 0.0027;
  double diameter_m = 0.040;
  double length_m = 0.60;  // pivot to ball centre
  double air_density_kg_m3 = 1.225;
  double air_viscosity_pa_s = 1.81e-5;
  double gravity_m_s2 = 9.81;
  double drag_coefficient = 0.45;
  DragLaw drag_law;
  WindProfile wind_profile;

  // Added mass: the air the ball carries, C_a ρ V, accelerates with it; with it the
  // flow's own acceleration pushes the ball ((1 + C_a) ρ V dw/dt, Froude–Krylov).
  double added_mass_coeff = 0;
  bool buoyancy = false;                 // weight (m − ρ V) g
  double linear_damping_kg_s = 0;        // viscous force −b ṗ
  double pivot_friction_torque_n_m = 0;  // Coulomb friction at the pivot
  double pivot_stiffness_n_m_rad = 0;    // restoring torque −k θ (potential ½ k θ²)
  // Wake: swinging downwind the ball runs into its own wake, which carries a share
  // wake_deficit of the wind with it, so the drag falls; swinging upwind it does not.
  double wake_deficit = 0;
  double wake_speed_m_s = 0.2;  // speed over which the wake builds up
  // String drag: a string of this diameter and drag coefficient, each element
  // dragged by the air at its own speed (the force taken to the bob by its moment).
  double string_diameter_m = 0;
  double string_drag_coefficient = 1.2;
};

struct State {
  Eigen::Vector3d p_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_m_s = Eigen::Vector3d::Zero();
};

// State from spherical coordinates (θ from the downward vertical, φ from x).
State state_from_angles(double length_m, double theta_rad, double phi_rad, double theta_dot_rad_s,
                        double phi_dot_rad_s);

struct Sample {
  double t_s = 0;
  Eigen::Vector3d p_m, v_m_s, a_m_s2;
  Eigen::Vector2d wind_m_s;  // on the jet's axis
  double tension_n = 0;      // < 0: the string went slack
};

struct Tolerances {
  double absolute = 1e-11;
  double relative = 1e-11;
  double max_step_s = 0.01;
};

class Simulator {
 public:
  Simulator(Physics physics, WindFn wind, State initial, double t0_s = 0, Tolerances tol = {});
  // Integrates forward to t_s (≥ the current time).
  void advance_to(double t_s);
  Sample sample() const;
  double time_s() const;
  long slack_samples() const;      // samples whose tension was < 0
  double first_slack_t_s() const;  // −1: never slack
  double min_tension_n() const;    // over the samples (the state at each advance_to)
  const Physics& physics() const;

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

// Samples at t0 + k·dt for k = 0..floor(duration/dt).
std::vector<Sample> simulate(const Physics& physics, const WindFn& wind, const State& initial,
                             double duration_s, double sample_dt_s, Tolerances tol = {});

// C_d at Reynolds number `reynolds` under physics.drag_law.
double drag_coefficient_at(const Physics& physics, double reynolds);
// The standard sphere drag curve alone (Clift & Gauvin 1970), valid for Re < 3e5.
double sphere_drag_curve(double reynolds);
// Re of the ball at an air-relative speed.
double reynolds_number(const Physics& physics, double speed_m_s);
// The polar angle at which the ball hangs still in a steady wind W along x, solved
// from this simulator's own forces (root of the tangential force).
double equilibrium_theta_rad(const Physics& physics, double wind_m_s);

// Wind constant in time; still air until start_s then a smooth ramp over ramp_s.
WindFn steady_wind(const Eigen::Vector2d& wind_m_s);
WindFn ramped_wind(const Eigen::Vector2d& wind_m_s, double start_s, double ramp_s);

}  // namespace windbob::reference
