#include "pipeline/fit/fit_window.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace windbob::fit {

double angle_noise_rad(const std::vector<double>& t, const std::vector<double>& th, double span_s) {
  double s = 0;
  int n = 0;
  for (size_t i = 2; i < th.size() && t[i] - t[0] <= span_s; ++i) {
    const double d2 = th[i] - 2 * th[i - 1] + th[i - 2];
    s += d2 * d2;
    ++n;
  }
  return n > 0 ? std::sqrt(s / n / 6.0) : 0.0;
}

std::size_t motion_start_index(const std::vector<double>& t, const std::vector<double>& th) {
  if (th.size() < 3) return 0;
  const double threshold = std::max(10 * angle_noise_rad(t, th, 0.3), 0.2 * std::numbers::pi / 180);
  for (size_t i = 1; i < th.size(); ++i)
    if (std::abs(th[i] - th[0]) > threshold) return i >= 2 ? i - 2 : 0;
  return 0;
}

std::size_t wind_window_start_index(const std::vector<double>& t, const std::vector<double>& th,
                                    double settle_s) {
  if (th.size() < 10) throw std::invalid_argument("wind run too short to find the wind onset");
  // Still start: the first second; final deflection: the mean of the last quarter.
  double still = 0, fin = 0;
  size_t ns = 0, nf = 0;
  for (size_t i = 0; i < th.size(); ++i) {
    if (t[i] - t[0] <= 1.0) still += th[i], ++ns;
    if (t[i] >= t[0] + 0.75 * (t.back() - t[0])) fin += th[i], ++nf;
  }
  still /= static_cast<double>(ns);
  fin /= static_cast<double>(nf);
  const double half = 0.5 * (fin - still);
  if (std::abs(half) < 0.1 * std::numbers::pi / 180)
    throw std::invalid_argument("wind run shows no deflection: no wind onset found");
  for (size_t i = 0; i < th.size(); ++i) {
    if ((th[i] - still) / half >= 1.0) {
      const double t_on = t[i];
      for (size_t j = i; j < th.size(); ++j)
        if (t[j] >= t_on + settle_s) return j;
      break;
    }
  }
  throw std::invalid_argument("wind run ends before its wind has settled");
}

}  // namespace windbob::fit
