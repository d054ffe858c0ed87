#pragma once
// Second-order Butterworth low-pass designed by the bilinear transform with the
// cutoff pre-warped, so the digital filter is exactly −3 dB at cutoff_hz. This is
// the paper's "2nd-order low-pass" used after differencing the angle.

#include <complex>

namespace windbob::signal {

// y[k] = b0 x[k] + b1 x[k-1] + b2 x[k-2] − a1 y[k-1] − a2 y[k-2]  (a0 = 1).
struct Biquad {
  double b0 = 1, b1 = 0, b2 = 0;
  double a1 = 0, a2 = 0;
};

// Requires 0 < cutoff_hz < sample_rate_hz / 2 (throws std::invalid_argument).
Biquad butterworth_lowpass(double cutoff_hz, double sample_rate_hz);

// The filter's frequency response H(e^{jωT}) at f_hz (analytic, from the
// coefficients): what a steady sinusoid of that frequency is multiplied by.
std::complex<double> frequency_response(const Biquad& f, double f_hz, double sample_rate_hz);

}  // namespace windbob::signal
