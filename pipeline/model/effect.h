#pragma once
// What a physical effect is to windbob: one term of the model, one fitted
// coefficient, one switch of the synthetic generator and one candidate of the
// discrepancy workflow. Each effect is a struct in pipeline/model/effects/ with
// a static `info` (this file's EffectInfo) and any of these hooks, templated on
// the scalar so Ceres Jets flow through them (c is the effect's coefficient in
// its fit unit; P the model parameters; the model skips an effect whose
// coefficient is exactly 0):
//
//   T inertial_mass_kg(const P&, c)          mass added to what accelerates
//   T gravitational_mass_kg(const P&, c)     mass added to what gravity pulls on
//   T wind_factor(const P&, c, h)            wind at height h above rest over the wind at rest
//   T drag_factor(const P&, c, speed, along) C_d over its base value; speed = |ṗ − w|,
//                                            along = ṗ·ŵ (the ball's speed with the wind)
//   Vec3 force(const P&, c, p, v, wind)      force on the ball (Cartesian form; wind:
//                                            the horizontal wind at the rest height)
//   T planar_force(const P&, c, θ, θ̇, W)     the same force along e_θ (planar form)
//
// A hook may call effects_wind_factor(P, h) (effect_terms.h) for the wind's
// profile at another height.
//
// The registry (effect_registry.h) lists the effects; everything else —
// parameter blocks, JSON, the fit, the candidate library, the generator's
// catalogue — iterates over it.

#include <Eigen/Core>
#include <limits>

namespace windbob::model {

// Smoothing scale of |u|: small enough to be physically invisible, large enough
// to keep RK4 and automatic differentiation well behaved. The model and any
// effect's hooks use it; an effect's own smoothing scales are in its file.
inline constexpr double kSpeedGuard_m_s = 1e-6;  // |u| = sqrt(u·u + ε²)

template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Vec2 = Eigen::Matrix<T, 2, 1>;

// An effect's names and descriptions, in the order each effect's `.text` lists
// them; every text reaches the store, --help or the diagnosis as written.
struct EffectText {
  const char* id;         // name in specs, truth files, the store and `windbob-diagnose`
  const char* param;      // fitted coefficient with its unit: JSON key and fit-table name
  const char* magnitude;  // the reported magnitude (the generator's unit) with its unit
  const char* unit;       // the magnitude's unit, for people
  const char* acts_on;    // what it changes in the motion, for the diagnosis' evidence
  const char* meaning;    // one line for the generator's catalogue and --help
};

// Where the magnitude can lie at all, and why (for the verdict).
struct EffectDomain {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool open = false;  // the ends themselves excluded
  const char* reason = "";
};

// The domain of most effects: a magnitude that cannot be negative.
constexpr EffectDomain non_negative(const char* reason) { return {.min = 0, .reason = reason}; }
// A closed interval [min, max].
constexpr EffectDomain within(double min, double max, const char* reason) {
  return {.min = min, .max = max, .reason = reason};
}

// How the fit treats the coefficient.
struct EffectFit {
  // A free coefficient starts here when it is 0 (the model skips a zero term,
  // which would leave Ceres no derivative).
  double start = 1e-4;
  // Bounds the fit always applies (a box for the solver, wider than the domain).
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

// Magnitude ↔ coefficient; nullptr: they are equal.
struct EffectScale {
  double (*magnitude_of)(double coefficient) = nullptr;
  double (*magnitude_slope)(double coefficient) = nullptr;  // d magnitude / d coefficient
  double (*coefficient_of)(double magnitude) = nullptr;     // throws std::invalid_argument
};

struct EffectInfo {
  EffectText text;
  double synth_default;  // the generator's default magnitude
  EffectDomain domain = {};
  // The domain bounds the fitted coefficient rather than the magnitude (a
  // jet's half-width is reported, κ ≥ 0 is what can be judged).
  bool domain_on_fitted = false;
  EffectFit fit = {};
  EffectScale scale = {};
};

// The info of a loss (a damping or a friction): it only takes energy out of the
// swing, so its magnitude cannot be negative, and a free coefficient starts at
// `start`, far below what can be measured, from an almost undamped swing.
constexpr EffectInfo energy_loss(EffectText text, double synth_default, double start) {
  return {.text = text,
          .synth_default = synth_default,
          .domain =
              non_negative("a loss only takes energy out; a negative one would feed the swing"),
          .fit = {.start = start}};
}

}  // namespace windbob::model
