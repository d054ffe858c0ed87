#include "pipeline/signal/noise_floor.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace windbob::signal {
namespace {
double fourth_difference(const std::vector<double>& x, std::size_t i) {
  return x[i] - 4 * x[i - 1] + 6 * x[i - 2] - 4 * x[i - 3] + x[i - 4];
}
}  // namespace

double fourth_difference_sigma(const std::vector<double>& x) {
  if (x.size() < 5) return 0;
  double s = 0;
  for (std::size_t i = 4; i < x.size(); ++i) {
    const double d = fourth_difference(x, i);
    s += d * d;
  }
  return std::sqrt(s / static_cast<double>(x.size() - 4) / 70.0);
}

double trimmed_rms_sigma(std::vector<double> v) {
  if (v.size() < 5) return std::numeric_limits<double>::quiet_NaN();
  for (double& x : v) x = std::abs(x);
  std::sort(v.begin(), v.end());
  const std::size_t keep = std::max<std::size_t>(4, static_cast<std::size_t>(0.95 * v.size()));
  double ss = 0;
  for (std::size_t i = 0; i < keep; ++i) ss += v[i] * v[i];
  return std::sqrt(ss / static_cast<double>(keep)) / 0.871;
}

double robust_fourth_difference_sigma(const std::vector<double>& x) {
  std::vector<double> d;
  for (std::size_t i = 4; i < x.size(); ++i) {
    bool finite = true;
    for (std::size_t k = i - 4; k <= i; ++k) finite = finite && std::isfinite(x[k]);
    if (finite) d.push_back(fourth_difference(x, i));
  }
  return trimmed_rms_sigma(std::move(d)) / std::sqrt(70.0);
}

}  // namespace windbob::signal
