#include "pipeline/diagnose/turbulence.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "pipeline/model/derived.h"
#include "pipeline/model/pendulum.h"

namespace windbob::diagnose {

GustEstimate estimate_gusts(const model::ParamsD& P, double W, const std::vector<double>& t,
                            const std::vector<double>& r, double noise_rad, double max_factor) {
  GustEstimate g;
  const size_t n = r.size();
  if (n < 50 || !(std::abs(W) > 0)) return g;
  const double th = model::equilibrium_theta_rad(P, W);
  const auto f = [&](double a, double b, double w) { return model::planar_theta_ddot<double>(P, a, b, w); };
  const double e = 1e-6;
  const double a = (f(th + e, 0, W) - f(th - e, 0, W)) / (2 * e);
  const double b = (f(th, e, W) - f(th, -e, W)) / (2 * e);
  const double G = (f(th, 0, W + e) - f(th, 0, W - e)) / (2 * e);
  const double f0 = std::sqrt(std::max(-a, 1e-9)) / (2 * std::numbers::pi);

  double mean = 0;
  for (double x : r) mean += x;
  mean /= static_cast<double>(n);
  const double span = t.back() - t.front();
  const double df = 1.0 / span;
  const double noise_bin = 2 * noise_rad * noise_rad / static_cast<double>(n);
  double var_w = 0;
  for (double fr = df; fr <= max_factor * f0; fr += df) {
    std::complex<double> s = 0;
    for (size_t i = 0; i < n; ++i) s += (r[i] - mean) * std::polar(1.0, -2 * std::numbers::pi * fr * t[i]);
    const double p = 2 * std::norm(s) / (static_cast<double>(n) * static_cast<double>(n));
    const double w = 2 * std::numbers::pi * fr;
    const std::complex<double> h = G / std::complex<double>(-w * w - a, -w * b);
    var_w += std::max(p - noise_bin, 0.0) / std::norm(h);
  }
  g.wind_std_m_s = std::sqrt(var_w);
  g.intensity = g.wind_std_m_s / std::abs(W);
  return g;
}

}  // namespace windbob::diagnose
