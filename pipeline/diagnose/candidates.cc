#include "pipeline/diagnose/candidates.h"

#include <fmt/format.h>
#include <algorithm>
#include <string_view>
#include <utility>
#include <vector>

namespace windbob::diagnose {

using fit::GlobalParam;

const std::vector<Candidate>& candidate_library() {
  constexpr double inf = std::numeric_limits<double>::infinity();
  static const std::vector<Candidate> all = [] {
    std::vector<Candidate> out;
    // Every registered effect: a term of the model, refitted.
    for (int e = 0; e < model::kNumEffects; ++e) {
      const model::EffectInfo& info = model::effect_infos()[e];
      out.push_back({info.text.id,
                     info.text.magnitude,
                     CandidateKind::refit,
                     GlobalParam::effect(e),
                     info.text.acts_on,
                     {info.domain.min, info.domain.max, info.domain.open, info.domain.reason},
                     PriorKind::none,
                     info.domain_on_fitted});
    }
    // Errors of what the user measured, and what the planar model cannot fit.
    out.push_back({"length_offset",
                   "delta_length_m",
                   CandidateKind::refit,
                   GlobalParam::length,
                   "pendulum length (period)",
                   {},
                   PriorKind::length});
    out.push_back({"frame_rate",
                   "fps_fraction",
                   CandidateKind::refit,
                   GlobalParam::time_scale,
                   "every time scale (period and decay alike)",
                   {-1, inf, true, "a frame rate is positive"},
                   PriorKind::frame_rate});
    out.push_back({"out_of_plane",
                   "wind_azimuth_deg",
                   CandidateKind::out_of_plane,
                   GlobalParam::cd,
                   "the ball's azimuth φ (apparent size, horizontal track)",
                   {}});
    out.push_back({"turbulence",
                   "intensity",
                   CandidateKind::turbulence,
                   GlobalParam::cd,
                   "unmodelled low-frequency motion in steady wind",
                   {0, inf, false, "an RMS is not negative"}});
    return out;
  }();
  return all;
}

const Candidate* find_candidate(const std::string& effect) {
  for (const Candidate& c : candidate_library())
    if (c.effect == effect) return &c;
  return nullptr;
}

double effect_magnitude(const Candidate& c, double v, const model::ParamsD& manifest) {
  if (c.global == GlobalParam::length) return v - manifest.length_m;
  if (c.global == GlobalParam::time_scale) return 1.0 / v - 1.0;  // true fps = stated (1 + ε)
  if (const auto e = c.global.effect_index())
    return model::effect_magnitude_of(model::effect_infos()[*e], v);
  return v;
}

double effect_magnitude_slope(const Candidate& c, double v) {
  if (c.global == GlobalParam::time_scale) return -1.0 / (v * v);
  if (const auto e = c.global.effect_index())
    return model::effect_magnitude_slope(model::effect_infos()[*e], v);
  return 1.0;
}

MeasurementPriors::MeasurementPriors(const campaign::Apparatus& a, const campaign::Camera& c)
    // L = string + D/2: both uncertainties enter.
    : length_sigma_m(std::hypot(a.string_length_sigma_m(), 0.5 * a.ball_diameter_sigma_m())),
      fps_sigma(c.fps_sigma()),
      ball_mass_sigma_kg(a.ball_mass_sigma_kg()),
      ball_diameter_sigma_m(a.ball_diameter_sigma_m()) {}

std::optional<double> prior_sigma(const Candidate& c, const MeasurementPriors& p) {
  switch (c.prior) {
    case PriorKind::length:
      return p.length_sigma_m;
    case PriorKind::frame_rate:
      return p.fps_sigma;
    case PriorKind::none:
      break;
  }
  return std::nullopt;
}

Admissibility judge(const Candidate& c, double v, double sigma, const MeasurementPriors& p,
                    double max_sigmas) {
  Admissibility a;
  const Domain& d = c.domain;
  const bool below = d.open ? !(v > d.min) : !(v >= d.min);
  const bool above = d.open ? !(v < d.max) : !(v <= d.max);
  if (below || above) {
    const double bound = below ? d.min : d.max;
    if (std::isfinite(sigma) && std::abs(v - bound) <= domain_sigmas * sigma) {
      a.at_bound = true;
      a.why = fmt::format(
          "{} = {:.3g} ± {:.2g}: at its bound {:g} within the errors (the data do not ask for it)",
          c.parameter, v, sigma, bound);
    } else {
      a.physical = false;
      a.why = fmt::format("{} = {:.3g} {} {:g}: not physical ({})", c.parameter, v,
                          below ? (d.open ? "<=" : "<") : (d.open ? ">=" : ">"), bound, d.reason);
    }
    return a;
  }
  const std::optional<double> prior = prior_sigma(c, p);
  if (!prior) return a;
  const double z = v / *prior;
  a.prior_penalty = z * z;
  if (std::abs(z) > max_sigmas) {
    a.plausible = false;
    a.why =
        c.prior == PriorKind::length
            ? fmt::format(
                  "a length offset of {:+.1f} mm is {:.1f}σ of the ±{:.1f} mm the pendulum length "
                  "is "
                  "known to (apparatus.string_length_uncertainty_m, ball_diameter_uncertainty_m): "
                  "implausible beyond {:g}σ",
                  1e3 * v, std::abs(z), 1e3 * *prior, max_sigmas)
            : fmt::format(
                  "a frame-rate error of {:+.2f} % is {:.1f}σ of the ±{:.2f} % the frame rate is "
                  "known to (camera.fps_uncertainty): implausible beyond {:g}σ",
                  100 * v, std::abs(z), 100 * *prior, max_sigmas);
  }
  return a;
}

std::pair<double, double> fit_bounds(const Candidate& c, const model::ParamsD& manifest,
                                     const MeasurementPriors& p, double max_sigmas) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  switch (c.prior) {
    case PriorKind::length: {
      const double w = max_sigmas * p.length_sigma_m;
      return {manifest.length_m - w, manifest.length_m + w};
    }
    case PriorKind::frame_rate: {
      // time_scale = 1 / (1 + ε) for ε within ±max_sigmas·σ.
      const double w = max_sigmas * p.fps_sigma;
      return {1 / (1 + w), w < 1 ? 1 / (1 - w) : inf};
    }
    case PriorKind::none:
      break;
  }
  // Open ends: a hair inside.
  const double lo = c.domain.open ? c.domain.min + 1e-9 : c.domain.min;
  const double hi = c.domain.open ? c.domain.max - 1e-9 : c.domain.max;
  return {lo, hi};
}

double systematic_sigma(const Candidate& c, double v, const model::ParamsD& m,
                        const MeasurementPriors& p) {
  if (c.global != GlobalParam::of<model::AddedMass>()) return 0;
  // Period and weight fix (1 + C_a)·ρV/m, so C_a carries the relative errors of
  // m and of V ∝ D³.
  return std::abs(1 + v) * std::hypot(p.ball_mass_sigma_kg / m.ball_mass_kg,
                                      3 * p.ball_diameter_sigma_m / m.ball_diameter_m);
}

const std::vector<SeparatingExperiment>& separating_experiments() {
  static const std::vector<SeparatingExperiment> table = {
      {{"added_mass"},
       {"length_offset"},
       "measure the pivot-to-centre length directly (or swing the same ball on a second string "
       "length: a length offset shifts the period by a constant length, added mass by a constant "
       "factor), or swing a heavier ball of the same diameter (added mass shrinks with ball "
       "mass, a length offset does not)"},
      {{"added_mass", "length_offset"},
       {"frame_rate"},
       "film a stopwatch or an LED blinking at a known rate to check the true frame rate (a "
       "frame-rate error scales every time, the pendulum physics only the period)"},
      {{"linear_damping"},
       {"coulomb_friction"},
       "record a long small-amplitude free swing: viscous damping decays exponentially, pivot "
       "friction linearly to a stop"},
      {{"linear_damping", "coulomb_friction"},
       {"reynolds_cd"},
       "free swings from several release angles: a Reynolds-dependent C_d changes the decay with "
       "speed, pivot losses with amplitude only"},
      {{"wind_shear"},
       {"jet_profile"},
       "map the blower's wind speed with the anemometer at several heights above the rest "
       "position (a shear changes linearly with height, a jet falls off like a bell curve), or "
       "add a run at a higher throttle, where the ball leaves the jet's core"},
      {{"wind_shear", "jet_profile"},
       {"wake_asymmetry", "reynolds_cd"},
       "map the blower's wind profile with the anemometer at several heights"},
      {{"pivot_stiffness"},
       {"length_offset", "added_mass"},
       "free swings from small and large release angles: pivot stiffness matters most at small "
       "amplitude relative to gravity's sin θ"},
  };
  return table;
}

std::string separating_experiment(const std::string& a, const std::string& b) {
  const auto has = [](const std::vector<std::string_view>& names, const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
  };
  for (const SeparatingExperiment& e : separating_experiments())
    if ((has(e.one, a) && has(e.other, b)) || (has(e.one, b) && has(e.other, a))) return e.advice;
  return "repeat the campaign with a different string length and release angle";
}

}  // namespace windbob::diagnose
