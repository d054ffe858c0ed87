#include "pipeline/signal/butterworth.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace windbob::signal {

Biquad butterworth_lowpass(double cutoff_hz, double sample_rate_hz) {
  if (!(sample_rate_hz > 0) || !(cutoff_hz > 0) || !(cutoff_hz < 0.5 * sample_rate_hz))
    throw std::invalid_argument("butterworth_lowpass: need 0 < cutoff (" +
                                std::to_string(cutoff_hz) + " Hz) < Nyquist (" +
                                std::to_string(0.5 * sample_rate_hz) + " Hz)");
  // Analog prototype H(s) = 1 / (s² + √2 s + 1) at s/Ωc, with the cutoff
  // pre-warped: K = tan(π fc / fs) maps Ωc onto the digital cutoff exactly.
  const double k = std::tan(std::numbers::pi * cutoff_hz / sample_rate_hz);
  const double k2 = k * k;
  const double norm = 1.0 / (1.0 + std::numbers::sqrt2 * k + k2);
  Biquad f;
  f.b0 = k2 * norm;
  f.b1 = 2.0 * f.b0;
  f.b2 = f.b0;
  f.a1 = 2.0 * (k2 - 1.0) * norm;
  f.a2 = (1.0 - std::numbers::sqrt2 * k + k2) * norm;
  return f;
}

std::complex<double> frequency_response(const Biquad& f, double f_hz, double sample_rate_hz) {
  const std::complex<double> z1 =
      std::polar(1.0, -2.0 * std::numbers::pi * f_hz / sample_rate_hz);  // z^-1
  const std::complex<double> z2 = z1 * z1;
  return (f.b0 + f.b1 * z1 + f.b2 * z2) / (1.0 + f.a1 * z1 + f.a2 * z2);
}

}  // namespace windbob::signal
