#include "pipeline/diagnose/turbulence.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "pipeline/core/median.h"
#include "pipeline/model/derived.h"
#include "pipeline/model/pendulum.h"

namespace windbob::diagnose {

GustEstimate estimate_gusts(const model::ParamsD& P, double W, const std::vector<double>& t,
                            const std::vector<double>& r, double noise_rad, double max_factor) {
  GustEstimate g;
  const size_t n = r.size();
  if (n < 50 || !(std::abs(W) > 0)) return g;
  const double th = model::equilibrium_theta_rad(P, W);
  const auto f = [&](double a, double b, double w) {
    return model::planar_theta_ddot<double>(P, a, b, w);
  };
  const double e = 1e-6;
  const double a = (f(th + e, 0, W) - f(th - e, 0, W)) / (2 * e);
  const double b = (f(th, e, W) - f(th, -e, W)) / (2 * e);
  const double G = (f(th, 0, W + e) - f(th, 0, W - e)) / (2 * e);
  g.gain_rad = std::abs(G / a) * std::abs(W);
  const double f0 = std::sqrt(std::max(-a, 1e-9)) / (2 * std::numbers::pi);

  // Frames without a ball leave gaps (a tracker at quarter scale may find the
  // ball on a third of them): a DFT over the samples present spreads their power
  // over bins the pendulum hardly answers, where dividing by |H|² inflates it.
  // Resample the residual on the frame grid, linear across gaps (short beside the
  // pendulum's period), and take the spectrum of the whole grid.
  std::vector<double> steps;
  for (size_t i = 1; i < n; ++i) steps.push_back(t[i] - t[i - 1]);
  const double dt = median(steps);
  const double span = t.back() - t.front();
  const size_t N = std::max<size_t>(n, static_cast<size_t>(std::lround(span / dt)) + 1);
  std::vector<double> tg(N), rg(N);
  for (size_t j = 0, i = 0; j < N; ++j) {
    tg[j] = t.front() + span * static_cast<double>(j) / static_cast<double>(N - 1);
    while (i + 2 < n && t[i + 1] < tg[j]) ++i;
    const double u = std::clamp((tg[j] - t[i]) / (t[i + 1] - t[i]), 0.0, 1.0);
    rg[j] = r[i] + u * (r[i + 1] - r[i]);
  }
  double mean = 0;
  for (double x : rg) mean += x;
  mean /= static_cast<double>(N);
  const double df = 1.0 / span;
  const double nn = static_cast<double>(N);
  const double noise_bin = 2 * noise_rad * noise_rad / nn;
  double var_w = 0;
  for (double fr = df; fr <= max_factor * f0; fr += df) {
    std::complex<double> s = 0;
    for (size_t i = 0; i < N; ++i)
      s += (rg[i] - mean) * std::polar(1.0, -2 * std::numbers::pi * fr * tg[i]);
    const double p = 2 * std::norm(s) / (nn * nn);
    const double w = 2 * std::numbers::pi * fr;
    const std::complex<double> h = G / std::complex<double>(-w * w - a, -w * b);
    var_w += std::max(p - noise_bin, 0.0) / std::norm(h);
  }
  g.wind_std_m_s = std::sqrt(var_w);
  g.intensity = g.wind_std_m_s / std::abs(W);
  return g;
}

}  // namespace windbob::diagnose
