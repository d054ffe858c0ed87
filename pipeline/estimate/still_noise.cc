#include "pipeline/estimate/still_noise.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pipeline/estimate/settled_window.h"
#include "pipeline/signal/noise_floor.h"

namespace windbob::estimate {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMadToSigma = 1.482602218505602;  // 1 / Φ⁻¹(3/4)
constexpr double kMovingExcess = 1.25;

double median(std::vector<double>& v) {
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(mid), v.end());
  const double hi = v[mid];
  if (v.size() % 2 == 1) return hi;
  return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + static_cast<long>(mid)));
}
// σ of white noise from its second differences (var = 6σ²), trimmed of the
// swing and glitches (signal::trimmed_rms_sigma).
double second_difference_sigma(std::vector<double> d2) {
  return signal::trimmed_rms_sigma(std::move(d2)) / std::sqrt(6.0);
}

}  // namespace

double robust_sigma(std::vector<double> values) {
  std::erase_if(values, [](double x) { return !std::isfinite(x); });
  if (values.empty()) return kNaN;
  const double m = median(values);
  for (double& x : values) x = std::abs(x - m);
  return kMadToSigma * median(values);
}

double still_theta_noise_rad(const AngleHistory& h, double still_duration_s) {
  if (h.size() == 0) return kNaN;
  const double end_s = h.t_s.front() + still_duration_s;
  std::vector<double> t, theta;
  for (std::size_t k = 0; k < h.size() && h.t_s[k] <= end_s; ++k)
    if (h.has_theta(k)) {
      t.push_back(h.t_s[k]);
      theta.push_back(h.theta_rad[k]);
    }
  if (theta.size() < 5) return kNaN;
  // A robust first guess from second differences (var = 6σ² for white noise)
  // sets which frames count as glitches ...
  std::vector<double> d2;
  for (std::size_t k = 1; k + 1 < theta.size(); ++k)
    d2.push_back(theta[k + 1] - 2 * theta[k] + theta[k - 1]);
  const double guess = second_difference_sigma(std::move(d2));
  // ... then the efficient estimate: scatter about a straight line (a slow
  // drift of the rest angle is not noise), fitted to the frames that are left.
  std::vector<char> keep(theta.size(), 1);
  double sigma = guess;
  for (int pass = 0; pass < 2; ++pass) {
    double n = 0, st = 0, sy = 0, stt = 0, sty = 0;
    for (std::size_t k = 0; k < theta.size(); ++k)
      if (keep[k]) {
        n += 1;
        st += t[k];
        sy += theta[k];
        stt += t[k] * t[k];
        sty += t[k] * theta[k];
      }
    if (n < 5) return guess;
    const double det = n * stt - st * st;
    const double slope = det > 0 ? (n * sty - st * sy) / det : 0.0;
    const double intercept = (sy - slope * st) / n;
    double rss = 0;
    for (std::size_t k = 0; k < theta.size(); ++k) {
      const double r = theta[k] - intercept - slope * t[k];
      if (pass == 0) keep[k] = std::abs(r) <= 4 * guess + 1e-15;
      if (keep[k]) rss += r * r;
    }
    if (pass == 1) sigma = std::sqrt(rss / (n - 2));
  }
  return sigma;
}

double run_theta_noise_rad(const AngleHistory& h) {
  std::vector<double> d2;
  for (std::size_t k = 1; k + 1 < h.size(); ++k)
    if (h.has_theta(k - 1) && h.has_theta(k) && h.has_theta(k + 1))
      d2.push_back(h.theta_rad[k + 1] - 2 * h.theta_rad[k] + h.theta_rad[k - 1]);
  return second_difference_sigma(std::move(d2));
}

double moving_theta_noise_rad(const AngleHistory& h, double still_duration_s) {
  if (h.size() == 0) return kNaN;
  // Once the wind has settled; the still start (which may outlast
  // still_duration_s) would pull the median towards the still ball's noise.
  const double settle_s = find_settling(h.t_s, h.theta_rad).settle_s;
  const double from_s = std::isfinite(settle_s) ? settle_s : h.t_s.front() + still_duration_s;
  std::vector<double> theta;
  for (std::size_t k = 0; k < h.size(); ++k)
    if (h.t_s[k] > from_s) theta.push_back(h.has_theta(k) ? h.theta_rad[k] : kNaN);
  return signal::robust_fourth_difference_sigma(theta);
}

NoiseEstimate theta_noise(const AngleHistory& h, double given_rad, double still_duration_s,
                          double floor_rad) {
  NoiseEstimate e{given_rad, "given"};
  if (!(given_rad > 0)) {
    // Both over-estimate when the ball moves (a still start that is not still,
    // a swinging run) and neither otherwise: the smaller is the better guess.
    const double still = still_theta_noise_rad(h, still_duration_s);
    const double run = run_theta_noise_rad(h);
    if (std::isfinite(still) && !(run < still))
      e = {still, "still start"};
    else
      e = {run, "whole run"};
    e.still_rad = e.sigma_rad;
    // What the data say once the ball moves; the noise is not smaller than
    // that. Only a clear excess counts: on white noise both estimate the same
    // σ, each within ≈ 10 % on a few hundred frames.
    e.moving_rad = moving_theta_noise_rad(h, still_duration_s);
    if (std::isfinite(e.moving_rad) && !(e.moving_rad <= kMovingExcess * e.sigma_rad)) {
      e.sigma_rad = e.moving_rad;
      e.source = "moving ball";
    }
  }
  if (!std::isfinite(e.sigma_rad) || e.sigma_rad < floor_rad) {
    e.sigma_rad = floor_rad;
    e.source = "floor";
  }
  return e;
}

double still_theta_ddot_noise_rad_s2(const AngleHistory& h, double still_duration_s) {
  if (h.size() == 0 || h.theta_ddot_rad_s2.size() != h.size()) return kNaN;
  const double end_s = h.t_s.front() + still_duration_s;
  std::vector<double> a;
  for (std::size_t k = 0; k < h.size() && h.t_s[k] <= end_s; ++k)
    if (std::isfinite(h.theta_ddot_rad_s2[k])) a.push_back(h.theta_ddot_rad_s2[k]);
  if (a.size() < 5) return kNaN;
  return robust_sigma(std::move(a));
}

}  // namespace windbob::estimate
