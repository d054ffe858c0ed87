#include "pipeline/signal/iir_filter.h"

#include <algorithm>

namespace windbob::signal {

namespace {
// Direct form II transposed, initial state the steady state for a constant x0.
std::vector<double> run(const Biquad& f, const std::vector<double>& x) {
  std::vector<double> y(x.size());
  if (x.empty()) return y;
  const double gain = (f.b0 + f.b1 + f.b2) / (1.0 + f.a1 + f.a2);
  double s2 = (f.b2 - f.a2 * gain) * x[0];
  double s1 = (f.b1 - f.a1 * gain) * x[0] + s2;
  for (size_t k = 0; k < x.size(); ++k) {
    const double yk = f.b0 * x[k] + s1;
    s1 = f.b1 * x[k] - f.a1 * yk + s2;
    s2 = f.b2 * x[k] - f.a2 * yk;
    y[k] = yk;
  }
  return y;
}
}  // namespace

std::vector<double> filter_causal(const Biquad& f, const std::vector<double>& x) {
  return run(f, x);
}

std::vector<double> filter_zero_phase(const Biquad& f, const std::vector<double>& x,
                                      int pad_samples) {
  const int n = static_cast<int>(x.size());
  if (n == 0) return {};
  const int pad = std::clamp(pad_samples, 0, n - 1);
  // Odd reflection about the end points keeps value and slope continuous.
  std::vector<double> ext;
  ext.reserve(n + 2 * pad);
  for (int i = pad; i >= 1; --i) ext.push_back(2.0 * x[0] - x[i]);
  ext.insert(ext.end(), x.begin(), x.end());
  for (int i = 1; i <= pad; ++i) ext.push_back(2.0 * x[n - 1] - x[n - 1 - i]);

  std::vector<double> fwd = run(f, ext);
  std::reverse(fwd.begin(), fwd.end());
  std::vector<double> back = run(f, fwd);
  std::reverse(back.begin(), back.end());
  return std::vector<double>(back.begin() + pad, back.begin() + pad + n);
}

}  // namespace windbob::signal
