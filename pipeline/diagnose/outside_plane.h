#pragma once
// The candidates seen outside the planar residual, tried once no refit
// candidate is left: the ball hanging out of the camera's plane (from φ), and
// turbulence (from the settled wind runs' unmodelled motion, a stochastic
// forcing that no deterministic term would shrink). Each fills a row's value,
// σ, score and message, and says whether the evidence is significant.

#include <vector>

#include "pipeline/diagnose/diagnose.h"
#include "pipeline/diagnose/disagreement.h"
#include "pipeline/fit/trajectory_fit.h"

namespace windbob::diagnose {

// The mean azimuth φ over the wind runs, weighted by each run's scatter.
bool out_of_plane_evidence(const Disagreement& before, const DiagnoseOptions& o,
                           CandidateOutcome& row);

// The gust intensity of the campaign from the second half of each wind run's
// residual under the current fit (samples: the fitted runs' samples).
bool turbulence_evidence(const Disagreement& before, const fit::FitResult& current,
                         const std::vector<fit::RunSamples>& samples, const DiagnoseOptions& o,
                         CandidateOutcome& row);

}  // namespace windbob::diagnose
