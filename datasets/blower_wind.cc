#include "datasets/blower_wind.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>

namespace windbob::synth {

BlowerWind::BlowerWind(const BlowerWindSpec& spec) : spec_(spec) {
  const double speed = spec.mean_m_s.norm();
  const double along_rms = spec.turbulence_intensity * speed;
  if (!(along_rms > 0)) return;
  const Eigen::Vector2d along = spec.mean_m_s / speed;
  const Eigen::Vector2d across(-along.y(), along.x());
  const double cross_rms = spec.cross_ratio * along_rms;
  const size_t n = static_cast<size_t>(std::ceil(std::max(spec.end_s, 0.0) / kGridS)) + 2;
  std::mt19937_64 rng(spec.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  // Exact OU update over one grid step; started from its stationary law.
  const double decay = std::exp(-kGridS / spec.correlation_s);
  const double kick = std::sqrt(1.0 - decay * decay);
  double a = along_rms * normal(rng), c = cross_rms * normal(rng);
  gust_m_s_.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    gust_m_s_.push_back(a * along + c * across);
    a = decay * a + along_rms * kick * normal(rng);
    c = decay * c + cross_rms * kick * normal(rng);
  }
}

Eigen::Vector2d BlowerWind::at(double t) const {
  if (t <= spec_.start_s) return Eigen::Vector2d::Zero();
  double f = 1.0;
  if (spec_.ramp_s > 0 && t < spec_.start_s + spec_.ramp_s)
    f = 0.5 - 0.5 * std::cos(std::numbers::pi * (t - spec_.start_s) / spec_.ramp_s);
  Eigen::Vector2d w = spec_.mean_m_s;
  if (!gust_m_s_.empty()) {
    const double x = std::clamp(t / kGridS, 0.0, static_cast<double>(gust_m_s_.size() - 1));
    const size_t i = std::min(static_cast<size_t>(x), gust_m_s_.size() - 2);
    const double frac = x - static_cast<double>(i);
    w += (1 - frac) * gust_m_s_[i] + frac * gust_m_s_[i + 1];
  }
  return f * w;
}

model::WindFunction BlowerWind::function() const {
  auto self = std::make_shared<BlowerWind>(*this);
  return [self](double t) { return self->at(t); };
}

WindStats wind_stats(const BlowerWind& wind, double t0, double t1) {
  WindStats s;
  const long n = std::max<long>(1, std::lround((t1 - t0) / 1e-3));
  Eigen::Vector2d sum = Eigen::Vector2d::Zero(), sq = Eigen::Vector2d::Zero();
  double ssum = 0, ssq = 0;
  for (long i = 0; i <= n; ++i) {
    const Eigen::Vector2d w =
        wind.at(t0 + (t1 - t0) * static_cast<double>(i) / static_cast<double>(n));
    sum += w;
    sq += w.cwiseProduct(w);
    ssum += w.norm();
    ssq += w.squaredNorm();
  }
  const double count = static_cast<double>(n + 1);
  s.mean_m_s = sum / count;
  s.std_m_s = (sq / count - s.mean_m_s.cwiseProduct(s.mean_m_s)).cwiseMax(0.0).cwiseSqrt();
  s.speed_mean_m_s = ssum / count;
  s.speed_std_m_s = std::sqrt(std::max(0.0, ssq / count - s.speed_mean_m_s * s.speed_mean_m_s));
  return s;
}

}  // namespace windbob::synth
