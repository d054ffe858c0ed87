#pragma once
// Test helper: least-squares amplitude and phase of y ≈ A sin(ωt + φ) over
// samples [begin, end).

#include <cmath>
#include <complex>
#include <vector>

namespace windbob::signal::testing {

// Returns A e^{jφ}.
inline std::complex<double> fit_sinusoid(const std::vector<double>& t, const std::vector<double>& y,
                                         double omega, size_t begin, size_t end) {
  double ss = 0, sc = 0, cc = 0, ys = 0, yc = 0;
  for (size_t k = begin; k < end; ++k) {
    const double s = std::sin(omega * t[k]), c = std::cos(omega * t[k]);
    ss += s * s, sc += s * c, cc += c * c, ys += y[k] * s, yc += y[k] * c;
  }
  // y = a sin + b cos, with a = A cos φ, b = A sin φ.
  const double det = ss * cc - sc * sc;
  const double a = (ys * cc - yc * sc) / det;
  const double b = (yc * ss - ys * sc) / det;
  return {a, b};
}

}  // namespace windbob::signal::testing
