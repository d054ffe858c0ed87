#pragma once
// Where a fitted model and the data disagree, as numbers:
// per run the residual RMS and its noise floor, the period and amplitude shift
// early/middle/late in the window (from a regression of the residual on the
// model's own θ̇ and θ: r ≈ −θ̇·δt(t) + (θ − θ̄)·α), the with/against-wind
// asymmetry, the residual spectrum, the unmodelled motion left in steady wind,
// and the out-of-plane angle φ.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/fit/trajectory_fit.h"

namespace windbob::diagnose {

struct RunMetrics {
  std::string run_id;
  bool wind_run = false;
  double wind_m_s = 0;
  long n = 0;
  double rms_rad = 0;
  double noise_rad = 0;        // from fourth differences of the residual
  double correlation_len = 1;  // residual autocorrelation length in samples (N_eff = n / it)
  // Relative period shift (data/model − 1) and amplitude shift per third of the window.
  std::array<double, 3> period_shift{NAN, NAN, NAN};
  std::array<double, 3> amplitude_shift{NAN, NAN, NAN};
  double asymmetry_rad = NAN;  // mean residual moving downwind − moving upwind (wind runs)
  double spectrum_peak_hz = NAN, spectrum_peak_fraction = NAN;
  double low_frequency_fraction = NAN;  // residual power below half the pendulum frequency
  double late_excess = NAN;  // (residual variance in the last half − noise²) / noise²
  std::optional<double> phi_mean_rad, phi_noise_rad;
  long n_phi = 0;
};

struct Disagreement {
  std::vector<RunMetrics> runs;
  double rms_rad = 0;    // pooled
  double noise_rad = 0;  // pooled noise floor
  double n_eff = 0;      // effective number of independent samples
  // One line per notable number, for logs and the report.
  std::string summary() const;
};

// `phi_rad[k]` are the out-of-plane angles of run k at its sample times (empty
// when not measured).
Disagreement measure_disagreement(const fit::FitResult& fit,
                                  const std::vector<fit::RunSamples>& runs,
                                  const std::vector<std::vector<double>>& phi_rad);

// Residual noise floor (fourth differences: signal/noise_floor.h) and
// autocorrelation length of one residual series.
double residual_noise_rad(const std::vector<double>& r);
double correlation_length(const std::vector<double>& r);

}  // namespace windbob::diagnose
