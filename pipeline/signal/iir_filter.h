#pragma once
// Running a biquad over a sampled signal: causal (what the paper did: delays the
// signal by the filter's group delay) or forward-backward (zero phase, the
// magnitude response squared). Both start from the steady state of the first
// sample, so a signal that starts at a constant shows no start-up transient.

#include <vector>

#include "pipeline/signal/butterworth.h"

namespace windbob::signal {

// Causal filtering, initial state = steady state for x[0].
std::vector<double> filter_causal(const Biquad& f, const std::vector<double>& x);

// Zero-phase filtering (like scipy's filtfilt): odd reflection of pad_samples at
// both ends (clamped to size − 1), forward pass, backward pass, padding removed.
std::vector<double> filter_zero_phase(const Biquad& f, const std::vector<double>& x,
                                      int pad_samples);

}  // namespace windbob::signal
