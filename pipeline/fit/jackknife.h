#pragma once
// Leave-one-run-out (jackknife) covariance of the fitted globals: a second,
// empirical measure of how well the campaign pins the shared parameters down.
// The solver's covariance counts samples; when each run carries its own
// systematic error (a tracker's angle bias that does not average away over
// frames), the spread of the fits that each leave one run out shows it, and
// the solver's does not.

#include <string>
#include <vector>

#include "pipeline/fit/trajectory_fit.h"

namespace windbob::fit {

struct GlobalCovariance {
  std::vector<std::string> names;           // the free globals (fit_parameters.h names)
  std::vector<std::vector<double>> matrix;  // their covariance
  int n_fits = 0;                           // leave-one-out fits that converged
};

// Refits `options` (its base and time scale: the full fit's values, as start)
// once per run in `leave_out` (indices into `runs`), each without that run, and
// returns (n−1)/n Σ (p₍ⱼ₎ − p̄)(p₍ⱼ₎ − p̄)ᵀ over the free globals. Fits that do
// not converge are left out; with fewer than two left, the matrix is empty.
// `initial_runs`, when given, warm-starts each run's nuisance block.
GlobalCovariance jackknife_globals(const std::vector<RunSamples>& runs, const FitOptions& options,
                                   const std::vector<std::size_t>& leave_out);

}  // namespace windbob::fit
