#pragma once
// The library of candidate effects the discrepancy workflow tries.
// Identifiers are those of the synthetic generator, and each candidate reports
// its magnitude in the generator's unit, so a named effect can be checked
// against the truth it was hidden with. Each has a physical domain (C_a ≥ 0, …)
// and, for the quantities a user measured (length, frame rate), a plausibility
// prior from how well they were measured.

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/config/manifest.h"
#include "pipeline/fit/fit_parameters.h"
#include "pipeline/model/parameters.h"

namespace windbob::diagnose {

enum class CandidateKind {
  refit,         // a deterministic term: free one model parameter and refit
  out_of_plane,  // seen in φ, not in the planar fit
  turbulence,    // stochastic forcing: excess low-frequency residual in wind runs
};

// Where a magnitude can lie at all, in the magnitude's unit.
struct Domain {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool open = false;   // the ends themselves excluded (wake asymmetry's (−1, 1))
  std::string reason;  // why, for the verdict: "a negative added mass does not exist"
};

// Which measured quantity a candidate's magnitude is an error of.
enum class PriorKind { none, length, frame_rate };

struct Candidate {
  std::string effect;     // added_mass, linear_damping, …
  std::string parameter;  // name of the reported magnitude, with its unit
  CandidateKind kind = CandidateKind::refit;
  fit::GlobalParam global = fit::GlobalParam::cd;  // the parameter a refit frees
  std::string acts_on;                             // what it changes, for the evidence line
  Domain domain;
  PriorKind prior = PriorKind::none;
  // The domain bounds the fitted parameter itself, not the reported magnitude
  // (a jet's half-width σ = 1/√(2κ) is reported; κ ≥ 0 is what can be judged,
  // also near the uniform wind κ = 0 where σ is unbounded).
  bool domain_on_fitted = false;
};

// How well the user knows what they measured (1σ), from the manifest.
struct MeasurementPriors {
  double length_sigma_m;  // pendulum length L = string + D/2
  double fps_sigma;       // fraction of the frame rate
  double ball_mass_sigma_kg;
  double ball_diameter_sigma_m;
  // The manifest's defaults.
  MeasurementPriors() : MeasurementPriors(campaign::Apparatus{}, campaign::Camera{}) {}
  MeasurementPriors(const campaign::Apparatus& a, const campaign::Camera& c);
};

// A candidate's fitted magnitude against its domain and its prior.
struct Admissibility {
  bool physical = true;
  bool plausible = true;
  // Outside the domain by less than `domain_sigmas` of its own σ: at the bound
  // within the errors (the data do not ask for the term), not unphysical.
  bool at_bound = false;
  double prior_penalty = 0;  // (value / σ_prior)², added to the score when plausible
  std::string why;           // the reason it is not admissible, with the numbers
  bool admissible() const { return physical && plausible && !at_bound; }
};
// `max_sigmas`: how far outside the prior a value may lie before it is
// implausible; `sigma` is the value's own uncertainty.
inline constexpr double domain_sigmas = 2;
Admissibility judge(const Candidate& c, double value, double sigma, const MeasurementPriors& priors,
                    double max_sigmas);
// σ of the candidate's prior in the magnitude's unit (nullopt: no prior).
std::optional<double> prior_sigma(const Candidate& c, const MeasurementPriors& priors);

// Bounds on the fitted parameter that keep a term already in the model
// admissible in later refits (fit-parameter units; infinite = none).
std::pair<double, double> fit_bounds(const Candidate& c, const model::ParamsD& manifest,
                                     const MeasurementPriors& priors, double max_sigmas);

// Uncertainty of a magnitude from what the fit holds fixed (ball mass and
// diameter for the added-mass coefficient), to add in quadrature to the fit's.
double systematic_sigma(const Candidate& c, double value, const model::ParamsD& manifest,
                        const MeasurementPriors& priors);

// Every candidate, in a fixed order (ties are broken by it).
const std::vector<Candidate>& candidate_library();
const Candidate* find_candidate(const std::string& effect);

// The fitted model parameter as the generator's magnitude of the effect
// (e.g. time_scale → fractional fps error, length → offset from the manifest).
double effect_magnitude(const Candidate& c, double fitted_value, const model::ParamsD& manifest);
// d(magnitude)/d(fitted value), to carry sigma over.
double effect_magnitude_slope(const Candidate& c, double fitted_value);

// What tells two look-alike candidates apart: it separates each effect of
// `one` from each of `other`.
struct SeparatingExperiment {
  std::vector<std::string_view> one, other;
  const char* advice;
};
const std::vector<SeparatingExperiment>& separating_experiments();

// An experiment that would tell two look-alike candidates apart (a generic one
// when the table has none for the pair).
std::string separating_experiment(const std::string& effect_a, const std::string& effect_b);

}  // namespace windbob::diagnose
