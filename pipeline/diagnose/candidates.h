#pragma once
// The library of candidate effects the discrepancy workflow tries (DESIGN §5).
// Identifiers are those of the synthetic generator (issue 3), and each
// candidate reports its magnitude in the generator's unit, so a named effect can
// be checked against the truth it was hidden with.

#include <optional>
#include <string>
#include <vector>

#include "pipeline/fit/fit_parameters.h"
#include "pipeline/model/parameters.h"

namespace windbob::diagnose {

enum class CandidateKind {
  refit,       // a deterministic term: free one model parameter and refit
  out_of_plane,  // seen in φ, not in the planar fit
  turbulence,  // stochastic forcing: excess low-frequency residual in wind runs
};

struct Candidate {
  std::string effect;     // added_mass, linear_damping, …
  std::string parameter;  // name of the reported magnitude, with its unit
  CandidateKind kind = CandidateKind::refit;
  fit::GlobalParam global = fit::GlobalParam::cd;  // the parameter a refit frees
  std::string acts_on;    // what it changes, for the evidence line
};

// Every candidate, in a fixed order (ties are broken by it).
const std::vector<Candidate>& candidate_library();
const Candidate* find_candidate(const std::string& effect);

// The fitted model parameter as the generator's magnitude of the effect
// (e.g. time_scale → fractional fps error, length → offset from the manifest).
double effect_magnitude(const Candidate& c, double fitted_value, const model::ParamsD& manifest);
// d(magnitude)/d(fitted value), to carry sigma over.
double effect_magnitude_slope(const Candidate& c, double fitted_value);

// An experiment that would tell two look-alike candidates apart.
std::string separating_experiment(const std::string& effect_a, const std::string& effect_b);

}  // namespace windbob::diagnose
