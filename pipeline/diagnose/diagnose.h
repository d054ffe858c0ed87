#pragma once
// The discrepancy workflow over measured angle histories: fit the base model
// to every run, measure the disagreement, try each candidate effect (refit with
// Ceres), judge its value against the candidate's physical domain and the
// user's measurement uncertainty, score it by an information criterion plus
// that prior and by the error on held-out data, name the best admissible one
// with its magnitude ± sigma and the evidence, add it, and repeat until nothing
// significant is left — then say whether the model reached the noise floor or
// what is left unexplained. The rule is written out in README.md ("How the
// discrepancy workflow decides").

#include <map>
#include <string>
#include <vector>

#include "pipeline/diagnose/candidates.h"
#include "pipeline/diagnose/disagreement.h"
#include "pipeline/fit/trajectory_fit.h"

namespace windbob::diagnose {

struct DiagnoseRun {
  fit::RunSamples samples;      // the fit window
  std::vector<double> phi_rad;  // out-of-plane angle at the same samples (may be empty)
};

struct DiagnoseOptions {
  model::ParamsD manifest;           // the apparatus as the manifest describes it
  std::vector<std::string> effects;  // candidates to try; empty: the whole library
  int max_steps = 4;
  // How well the user knows the length and the frame rate (the manifest's
  // uncertainties); a fitted error of either is judged against it.
  MeasurementPriors priors;
  // Beyond this many σ of its prior a value is implausible and rejected; inside,
  // (value / σ)² is added to the candidate's score.
  double max_prior_sigmas = 4;
  // Significance: score (ΔBIC with the effective sample count of autocorrelated
  // residuals, plus the prior) below −bic_threshold, at least `min_explained` of
  // the excess residual variance (over the noise floor) explained, and held-out
  // error down by `min_heldout_gain`.
  double bic_threshold = 10, min_explained = 0.2, min_heldout_gain = 0.02;
  // Look-alikes: significant admissible candidates whose score is within this
  // margin of the best's explain the data equally well (10: "strong evidence"
  // on the BIC scale separates them).
  double ambiguity_margin = 10;
  // The ending: a residual RMS above this multiple of the noise floor with no
  // candidate left is reported 'unexplained', not 'none'. The floor counts only
  // white tracking noise; the correlated part of video tracking error leaves a
  // complete model at about 2× it, so the line sits at 3×.
  double unexplained_ratio = 3.0;
  double heldout_fraction = 0.4;  // last part of every run predicted, not fitted
  // Out-of-plane: |mean φ| ≥ this many standard errors and ≥ min_azimuth.
  double phi_sigmas = 5, min_azimuth_rad = 0.5 * 3.14159265358979 / 180;
  // Turbulence: settled residual variance over noise² at least this ratio.
  double turbulence_variance_ratio = 4;
  // … and a campaign intensity of at least this (below, gusts and the tracker's
  // slowly varying error look alike; 1 % is a very steady blower).
  double min_gust_intensity = 0.01;
  double max_step_s = 1.0 / 150;
  int num_threads = 1;
};

struct RunGap {
  std::string run_id;
  double rms_before_rad = 0, rms_after_rad = 0;
};

// One row of the `discrepancy` table (plus what the companions keep).
struct CandidateOutcome {
  int step = 0;
  std::string effect;     // an identifier of candidates.h, or "none" (the ending)
  std::string parameter;  // its magnitude's name
  double value = 0, sigma = NAN;
  double rms_before_rad = 0, rms_after_rad = 0;  // pooled over the campaign
  double score = 0;  // ΔBIC against the step's current model plus the prior (lower is better)
  double prior_penalty = 0;  // (value / σ_prior)², included in score
  std::string verdict;       // added | rejected | ambiguous | none | unexplained
  double explained = 0;      // fraction of the excess residual variance explained
  double heldout_rms_before_rad = NAN, heldout_rms_after_rad = NAN;
  std::string message;  // evidence, and the separating experiment when ambiguous
  std::vector<RunGap> runs;
};

struct DiagnoseStep {
  int step = 0;
  Disagreement before;  // the current model's disagreement at the start of the step
  std::vector<CandidateOutcome> candidates;
  std::vector<std::string> added;  // effect(s) added to the model in this step
  // When the step was ambiguous: each look-alike's fitted wind per run (m/s),
  // effect → run id → wind; what the choice among them does to the estimates.
  std::map<std::string, std::map<std::string, double>> look_alike_winds_m_s;
};

struct Diagnosis {
  fit::FitResult base_fit;
  fit::FitResult final_fit;
  std::vector<DiagnoseStep> steps;
  std::vector<std::string> named;  // every effect added, in order
  std::vector<std::string> model;  // the final model's terms ("base", then effects)
  std::string summary;             // human-readable report of the whole workflow
};

Diagnosis diagnose(const std::vector<DiagnoseRun>& runs, const DiagnoseOptions& options);

}  // namespace windbob::diagnose
