#include "pipeline/signal/derivatives.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "pipeline/signal/butterworth.h"
#include "pipeline/signal/iir_filter.h"

namespace windbob::signal {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double median_interval_s(const std::vector<double>& t) {
  std::vector<double> dt;
  for (size_t k = 1; k < t.size(); ++k) dt.push_back(t[k] - t[k - 1]);
  if (dt.empty()) return kNaN;
  std::nth_element(dt.begin(), dt.begin() + dt.size() / 2, dt.end());
  return dt[dt.size() / 2];
}

// Second derivative through three points at t0 < t1 < t2 (exact for parabolas).
double second_difference(double t0, double t1, double t2, double x0, double x1, double x2) {
  const double h1 = t1 - t0, h2 = t2 - t1;
  return 2.0 * ((x2 - x1) / h2 - (x1 - x0) / h1) / (h1 + h2);
}

// Slope at t0 of the parabola through (t0, x0), (t1, x1), (t2, x2); the points
// may lie on either side of t0 (used at the ends of a segment).
double end_slope(double t0, double t1, double t2, double x0, double x1, double x2) {
  const double h1 = t1 - t0, h2 = t2 - t0;
  return ((x1 - x0) * h2 * h2 - (x2 - x0) * h1 * h1) / (h1 * h2 * (h2 - h1));
}

// Raw derivative estimates for one gap-free segment [t, x] (size n ≥ 3).
void forward_differences(const double* t, const double* x, int n, std::vector<double>& d1,
                         std::vector<double>& d2) {
  d1.assign(n, 0);
  d2.assign(n, 0);
  for (int k = 0; k + 1 < n; ++k) d1[k] = (x[k + 1] - x[k]) / (t[k + 1] - t[k]);
  d1[n - 1] = d1[n - 2];  // no sample ahead of the last: hold
  for (int k = 0; k + 2 < n; ++k)
    d2[k] = second_difference(t[k], t[k + 1], t[k + 2], x[k], x[k + 1], x[k + 2]);
  d2[n - 2] = d2[n - 3];
  d2[n - 1] = d2[n - 3];
}

void central_differences(const double* t, const double* x, int n, std::vector<double>& d1,
                         std::vector<double>& d2) {
  d1.assign(n, 0);
  d2.assign(n, 0);
  for (int k = 1; k + 1 < n; ++k) {
    const double h1 = t[k] - t[k - 1], h2 = t[k + 1] - t[k];
    // 3-point derivative, exact for parabolas on uneven intervals.
    d1[k] = (h1 * h1 * (x[k + 1] - x[k]) + h2 * h2 * (x[k] - x[k - 1])) / (h1 * h2 * (h1 + h2));
    d2[k] = second_difference(t[k - 1], t[k], t[k + 1], x[k - 1], x[k], x[k + 1]);
  }
  // Ends: slope of the parabola through the three end samples, and the
  // second derivative extrapolated linearly (both second-order accurate).
  d1[0] = end_slope(t[0], t[1], t[2], x[0], x[1], x[2]);
  d1[n - 1] = end_slope(t[n - 1], t[n - 2], t[n - 3], x[n - 1], x[n - 2], x[n - 3]);
  if (n >= 4) {
    d2[0] = d2[1] + (d2[1] - d2[2]) * (t[1] - t[0]) / (t[2] - t[1]);
    d2[n - 1] = d2[n - 2] + (d2[n - 2] - d2[n - 3]) * (t[n - 1] - t[n - 2]) / (t[n - 2] - t[n - 3]);
  } else {
    d2[0] = d2[n - 1] = d2[1];
  }
}
}  // namespace

std::string to_string(DerivativeMethod m) {
  return m == DerivativeMethod::zero_phase ? "zero_phase" : "forward_difference_lowpass";
}

DerivativeMethod derivative_method_from_string(const std::string& name) {
  if (name == "forward_difference_lowpass") return DerivativeMethod::forward_difference_lowpass;
  if (name == "zero_phase") return DerivativeMethod::zero_phase;
  throw std::invalid_argument("unknown derivative method '" + name +
                              "' (expected forward_difference_lowpass or zero_phase)");
}

Derivatives differentiate(const std::vector<double>& t_s, const std::vector<double>& x,
                          const DerivativeOptions& options) {
  if (t_s.size() != x.size())
    throw std::invalid_argument("differentiate: time and value series differ in length");
  for (size_t k = 1; k < t_s.size(); ++k)
    if (!(t_s[k] > t_s[k - 1]))
      throw std::invalid_argument("differentiate: times must increase strictly (sample " +
                                  std::to_string(k) + ")");
  const int n = static_cast<int>(x.size());
  Derivatives out;
  out.first.assign(n, kNaN);
  out.second.assign(n, kNaN);
  if (n < 2) return out;
  out.sample_rate_hz = 1.0 / median_interval_s(t_s);
  const Biquad lowpass = butterworth_lowpass(options.cutoff_hz, out.sample_rate_hz);
  const int pad = options.zero_phase_pad_samples > 0
                      ? options.zero_phase_pad_samples
                      : static_cast<int>(std::ceil(out.sample_rate_hz / options.cutoff_hz));
  const int min_n = std::max(3, options.min_segment_samples);

  std::vector<double> d1, d2;
  int k = 0;
  while (k < n) {
    if (!std::isfinite(x[k])) {
      ++k;
      continue;
    }
    int end = k;
    while (end < n && std::isfinite(x[end])) ++end;
    const int len = end - k;
    if (len >= min_n) {
      std::vector<double> f1, f2;
      if (options.method == DerivativeMethod::forward_difference_lowpass) {
        forward_differences(&t_s[k], &x[k], len, d1, d2);
        f1 = filter_causal(lowpass, d1);
        f2 = filter_causal(lowpass, d2);
      } else {
        central_differences(&t_s[k], &x[k], len, d1, d2);
        f1 = filter_zero_phase(lowpass, d1, pad);
        f2 = filter_zero_phase(lowpass, d2, pad);
      }
      std::copy(f1.begin(), f1.end(), out.first.begin() + k);
      std::copy(f2.begin(), f2.end(), out.second.begin() + k);
    }
    k = end;
  }
  return out;
}

}  // namespace windbob::signal
