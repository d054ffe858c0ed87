#pragma once
// First and second time derivatives of a sampled angle with gaps (NaN where the
// ball was not seen). Two methods:
//   forward_difference_lowpass  the paper's: forward differences, then a causal
//       2nd-order Butterworth low-pass. Lags by the filter's group delay (and the
//       forward difference leads by half a sample).
//   zero_phase  central differences (3-point, non-uniform-time formulas), then the
//       same Butterworth run forward and backward: no lag, magnitude |H|².
//       Chosen over Savitzky–Golay because it keeps one cutoff setting for both
//       methods and copes with variable frame intervals.
// Gaps are never filled: each run of consecutive finite samples is differentiated
// and filtered on its own, and a run shorter than min_segment_samples gets NaN.

#include <string>
#include <vector>

namespace windbob::signal {

enum class DerivativeMethod { forward_difference_lowpass, zero_phase };

std::string to_string(DerivativeMethod m);
DerivativeMethod derivative_method_from_string(const std::string& name);  // invalid_argument

struct DerivativeOptions {
  DerivativeMethod method = DerivativeMethod::forward_difference_lowpass;
  double cutoff_hz = 5.0;          // well above a pendulum's ~0.6 Hz, below sensor noise
  int min_segment_samples = 5;     // shorter runs between gaps get no derivatives
  int zero_phase_pad_samples = 0;  // 0: one period of the cutoff
};

struct Derivatives {
  std::vector<double> first;  // same length as the input, NaN in gaps
  std::vector<double> second;
  double sample_rate_hz = 0;  // the rate the filter was designed for
};

// t_s strictly increasing; x the same length (NaN marks a missing sample).
// The sample rate is 1 / median interval between consecutive samples.
Derivatives differentiate(const std::vector<double>& t_s, const std::vector<double>& x,
                          const DerivativeOptions& options);

}  // namespace windbob::signal
