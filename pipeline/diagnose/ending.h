#pragma once
// How a diagnosis ends when no candidate is left: 'none' when the model
// explains the data to its noise floor (or what is left is the named
// stochastic forcing), 'unexplained' when the residual stays well above it,
// with where the residual lives and what kind of term would make it.

#include "pipeline/diagnose/diagnose.h"
#include "pipeline/diagnose/disagreement.h"
#include "pipeline/fit/trajectory_fit.h"

namespace windbob::diagnose {

// The last step's row, effect 'none' (its step and runs left to the caller).
CandidateOutcome ending_row(const fit::FitResult& current, const Disagreement& before,
                            bool turbulence_named, const DiagnoseOptions& o);

}  // namespace windbob::diagnose
