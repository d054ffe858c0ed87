// model::simulate (Cartesian constrained form, fixed-step RK4, projection) and
// reference::simulate (Lagrange's equations in horizontal coordinates,
// adaptive Dormand–Prince) on the same motions. Without effects they must agree
// to integration accuracy; with an effect both describe the same way, closely.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

#include "datasets/reference/reference_pendulum.h"
#include "pipeline/model/simulator.h"

namespace windbob {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDuration_s = 20;
constexpr double kSampleDt_s = 0.01;

reference::Physics physics_of(const model::ParamsD& P) {
  reference::Physics R;
  R.mass_kg = P.ball_mass_kg;
  R.diameter_m = P.ball_diameter_m;
  R.length_m = P.length_m;
  R.air_density_kg_m3 = P.air_density_kg_m3;
  R.air_viscosity_pa_s = P.air_viscosity_pa_s;
  R.gravity_m_s2 = P.gravity_m_s2;
  R.drag_coefficient = P.drag_coefficient;
  return R;
}

struct Motion {
  double theta0_rad = 0, phi0_rad = 0, theta_dot_rad_s = 0, phi_dot_rad_s = 0;
  Eigen::Vector2d wind_m_s = Eigen::Vector2d::Zero();
  bool ramp = true;  // still air for 1 s, then a 1 s ramp; false: steady from t = 0
};

struct Disagreement {
  double theta_rad = 0;      // largest |θ_model − θ_reference|
  double direction_rad = 0;  // largest angle between the two strings
};

Disagreement compare(const model::ParamsD& P, const reference::Physics& R, const Motion& m) {
  const auto model_wind =
      m.ramp ? model::ramped_wind(m.wind_m_s, 1.0, 1.0) : model::constant_wind(m.wind_m_s);
  const auto ref_wind =
      m.ramp ? reference::ramped_wind(m.wind_m_s, 1.0, 1.0) : reference::steady_wind(m.wind_m_s);
  const auto a = model::simulate(P, model_wind,
                                 model::state_from_spherical(P.length_m, m.theta0_rad, m.phi0_rad,
                                                             m.theta_dot_rad_s, m.phi_dot_rad_s),
                                 kDuration_s, kSampleDt_s);
  const auto b =
      reference::simulate(R, ref_wind,
                          reference::state_from_angles(R.length_m, m.theta0_rad, m.phi0_rad,
                                                       m.theta_dot_rad_s, m.phi_dot_rad_s),
                          kDuration_s, kSampleDt_s);
  EXPECT_EQ(a.size(), b.size());
  Disagreement d;
  for (size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    const Eigen::Vector3d na = a[k].p_m.normalized(), nb = b[k].p_m.normalized();
    const double theta_b = std::atan2(nb.head<2>().norm(), -nb.z());
    d.theta_rad = std::max(d.theta_rad, std::abs(a[k].theta_rad - theta_b));
    d.direction_rad = std::max(d.direction_rad, std::atan2(na.cross(nb).norm(), na.dot(nb)));
  }
  return d;
}

const Motion kFreeSwing84{84 * kPi / 180};
const Motion kSmallSwing{0.02};
const Motion kWindRamp5{0, 0, 0, 0, {5, 0}};
// Out of plane: wind with a cross component, started on a cone.
const Motion kConical{0.4, 0.3, 0, 2.5, {3, 1.2}};

TEST(ReferenceAgreement, BaseModelAgreesToIntegrationAccuracy) {
  const model::ParamsD P;
  const reference::Physics R = physics_of(P);
  for (const auto& [name, motion] :
       {std::pair{"free swing from 84 deg", kFreeSwing84}, std::pair{"small swing", kSmallSwing},
        std::pair{"wind ramp to 5 m/s", kWindRamp5},
        std::pair{"conical, out-of-plane wind", kConical}}) {
    const Disagreement d = compare(P, R, motion);
    // Measured: ≤ 2e-9 rad (the model's 1 ms RK4 dominates).
    EXPECT_LT(d.theta_rad, 1e-7) << name;
    EXPECT_LT(d.direction_rad, 1e-7) << name;
    std::printf("base, %s: max |dtheta| = %.2e rad, max angle between strings = %.2e rad\n", name,
                d.theta_rad, d.direction_rad);
  }
}

struct EffectCase {
  const char* name;
  void (*model_side)(model::ParamsD&);
  void (*reference_side)(reference::Physics&);
  double tolerance_rad;
};

const EffectCase kEffects[] = {
    {"added mass + buoyancy (steady wind)",
     [](model::ParamsD& P) { P.terms.of<model::AddedMass>() = 0.5, P.terms.buoyancy = true; },
     [](reference::Physics& R) { R.added_mass_coeff = 0.5, R.buoyancy = true; }, 1e-7},
    {"linear damping", [](model::ParamsD& P) { P.terms.of<model::LinearDamping>() = 5e-5; },
     [](reference::Physics& R) { R.linear_damping_kg_s = 5e-5; }, 1e-7},
    {"pivot stiffness", [](model::ParamsD& P) { P.terms.of<model::PivotStiffness>() = 3e-4; },
     [](reference::Physics& R) { R.pivot_stiffness_n_m_rad = 3e-4; }, 1e-7},
    {"linear wind shear", [](model::ParamsD& P) { P.terms.of<model::WindShear>() = 0.5; },
     [](reference::Physics& R) {
       R.wind_profile.kind = reference::WindProfile::Kind::kLinear;
       R.wind_profile.shear_per_m = 0.5;
     },
     1e-7},
    {"Gaussian jet",
     [](model::ParamsD& P) { P.terms.of<model::JetProfile>() = 1 / (2 * 0.15 * 0.15); },
     [](reference::Physics& R) {
       R.wind_profile.kind = reference::WindProfile::Kind::kGaussian;
       R.wind_profile.half_width_m = 0.15;
     },
     1e-7},
    {"power-law C_d", [](model::ParamsD& P) { P.terms.of<model::ReynoldsCd>() = 0.1; },
     [](reference::Physics& R) {
       R.drag_law.kind = reference::DragLaw::Kind::kPowerLaw;
       R.drag_law.exponent = 0.1;
       R.drag_law.reference_re = model::kReynoldsRef;
     },
     1e-7},
    {"length", [](model::ParamsD& P) { P.length_m = 0.61; },
     [](reference::Physics& R) { R.length_m = 0.61; }, 1e-7},
};

TEST(ReferenceAgreement, SharedEffectsAgreeClosely) {
  for (const EffectCase& e : kEffects) {
    model::ParamsD P;
    e.model_side(P);
    reference::Physics R = physics_of(model::ParamsD{});
    e.reference_side(R);
    Motion wind = kWindRamp5;
    // The reference adds the Froude–Krylov force while the wind changes; the
    // model has no such term, so compare added mass in a steady wind only.
    if (R.added_mass_coeff != 0) wind.ramp = false;
    for (const auto& [name, motion] : {std::pair{"free swing from 84 deg", kFreeSwing84},
                                       std::pair{"wind", wind}, std::pair{"conical", kConical}}) {
      Motion m = motion;
      if (R.added_mass_coeff != 0) m.ramp = false;
      const Disagreement d = compare(P, R, m);
      EXPECT_LT(d.direction_rad, e.tolerance_rad) << e.name << ", " << name;
      std::printf("%s, %s: max |dtheta| = %.2e rad, max angle between strings = %.2e rad\n", e.name,
                  name, d.theta_rad, d.direction_rad);
    }
  }
}

TEST(ReferenceAgreement, CoulombFrictionAgreesToTheRegularisations) {
  // The model fades friction in below 5 mm/s of bob speed, the reference below
  // 1e-3 rad/s of angular speed (0.6 mm/s): they differ only near turning
  // points, by an amount set by those scales.
  model::ParamsD P;
  P.terms.of<model::CoulombFriction>() = 3e-5;
  reference::Physics R = physics_of(model::ParamsD{});
  R.pivot_friction_torque_n_m = 3e-5;
  const Disagreement swing = compare(P, R, kFreeSwing84);
  const Disagreement wind = compare(P, R, kWindRamp5);
  std::printf("coulomb friction: free swing %.2e rad, wind %.2e rad\n", swing.direction_rad,
              wind.direction_rad);
  // Swinging, the turning points are brief: measured 4.6e-6 rad over 20 s.
  EXPECT_LT(swing.direction_rad, 2e-5);
  // Settling in the wind, true Coulomb friction can hold the ball anywhere in a
  // dead band of about ±τ/(m g L) around the equilibrium; where each
  // regularisation lets it creep to inside that band differs (measured 1.3e-3 rad).
  EXPECT_LT(wind.direction_rad,
            P.terms.of<model::CoulombFriction>() / (P.ball_mass_kg * P.gravity_m_s2 * P.length_m));
  // And the friction is really acting: without it the swing differs far more.
  model::ParamsD frictionless;
  EXPECT_GT(compare(frictionless, R, kFreeSwing84).direction_rad, 10 * swing.direction_rad);
}

}  // namespace
}  // namespace windbob
