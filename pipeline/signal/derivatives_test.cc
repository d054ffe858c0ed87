#include "pipeline/signal/derivatives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "pipeline/signal/butterworth.h"
#include "pipeline/signal/sinusoid_fit_test_util.h"

namespace windbob::signal {
namespace {

constexpr double kPi = std::numbers::pi;
const std::complex<double> kJ(0, 1);

struct Series {
  std::vector<double> t, x;
};

Series sinusoid(double fs, double f_hz, int n, double amplitude = 1.0) {
  Series s;
  for (int k = 0; k < n; ++k) {
    s.t.push_back(k / fs);
    s.x.push_back(amplitude * std::sin(2 * kPi * f_hz * s.t.back()));
  }
  return s;
}

// The paper's method: forward difference (gain (e^{jωT} − 1)/T), forward second
// difference ((e^{jωT} − 1)²/T²), each followed by the causal low-pass H.
TEST(Derivatives, ForwardDifferenceLowpassMatchesItsTransferFunction) {
  const double fs = 30;
  DerivativeOptions opt;
  opt.cutoff_hz = 5;
  const Biquad h = butterworth_lowpass(opt.cutoff_hz, fs);
  for (double fr : {0.6, 1.5, 4.0}) {
    const double w = 2 * kPi * fr, T = 1 / fs;
    const Series s = sinusoid(fs, fr, 900);
    const Derivatives d = differentiate(s.t, s.x, opt);
    EXPECT_NEAR(d.sample_rate_hz, fs, 1e-9);
    const auto m1 = testing::fit_sinusoid(s.t, d.first, w, 200, 880);
    const auto m2 = testing::fit_sinusoid(s.t, d.second, w, 200, 880);
    const auto step = std::exp(kJ * w * T) - 1.0;
    const auto e1 = step / T * frequency_response(h, fr, fs);
    const auto e2 = step * step / (T * T) * frequency_response(h, fr, fs);
    EXPECT_NEAR(std::abs(m1), std::abs(e1), 1e-6 * w) << fr;
    EXPECT_NEAR(std::arg(m1), std::arg(e1), 1e-6) << fr;
    EXPECT_NEAR(std::abs(m2), std::abs(e2), 1e-6 * w * w) << fr;
    EXPECT_NEAR(std::arg(m2), std::arg(e2), 1e-6) << fr;
  }
}

// Zero phase: central differences (gain j sin(ωT)/T and (2cos ωT − 2)/T²), then
// |H|²: no lag, and close to the analytic derivative at pendulum frequencies.
TEST(Derivatives, ZeroPhaseMatchesTransferFunctionAndAnalyticDerivative) {
  const double fs = 30;
  DerivativeOptions opt;
  opt.method = DerivativeMethod::zero_phase;
  opt.cutoff_hz = 5;
  const Biquad h = butterworth_lowpass(opt.cutoff_hz, fs);
  for (double fr : {0.6, 1.5, 4.0}) {
    const double w = 2 * kPi * fr, T = 1 / fs;
    const Series s = sinusoid(fs, fr, 900);
    const Derivatives d = differentiate(s.t, s.x, opt);
    const auto m1 = testing::fit_sinusoid(s.t, d.first, w, 100, 800);
    const auto m2 = testing::fit_sinusoid(s.t, d.second, w, 100, 800);
    const double h2 = std::norm(frequency_response(h, fr, fs));
    const auto e1 = kJ * std::sin(w * T) / T * h2;
    const auto e2 = (2 * std::cos(w * T) - 2) / (T * T) * h2;
    EXPECT_NEAR(std::abs(m1 - e1), 0.0, 1e-5 * w) << fr;
    EXPECT_NEAR(std::abs(m2 - e2), 0.0, 1e-5 * w * w) << fr;
  }
  // At the pendulum's frequency both agree with d/dt sin = ω cos to < 0.5 %.
  const double fr = 0.6, w = 2 * kPi * fr;
  const Series s = sinusoid(fs, fr, 900, 0.2);
  const Derivatives d = differentiate(s.t, s.x, opt);
  // Within one cutoff period of the ends the reflection padding is only an
  // approximation, so the tolerance there is looser.
  for (size_t k = 0; k < s.t.size(); ++k) {
    const bool edge = k < 6 || k + 6 >= s.t.size();
    const double err1 = std::abs(d.first[k] - 0.2 * w * std::cos(w * s.t[k])) / (0.2 * w);
    const double err2 = std::abs(d.second[k] + 0.2 * w * w * std::sin(w * s.t[k])) / (0.2 * w * w);
    EXPECT_LT(err1, edge ? 0.03 : 0.005) << k;
    EXPECT_LT(err2, edge ? 0.1 : 0.01) << k;
  }
}

// Variable frame intervals (webcams): the 3-point formulas are exact for a
// parabola on uneven times; the low-pass, designed for the median rate, averages
// neighbouring samples as if evenly spaced, which shifts each value in time by at
// most the jitter (here ≤ 5 ms), so x' may be off by x'' × 5 ms = 0.015.
TEST(Derivatives, ZeroPhaseHandlesUnevenIntervals) {
  Series s;
  double t = 0;
  for (int k = 0; k < 300; ++k) {
    s.t.push_back(t);
    s.x.push_back(0.5 * 3.0 * t * t - 0.2 * t);  // x'' = 3, x' = 3t − 0.2
    t += (k % 3 == 0) ? 0.040 : 0.030;
  }
  DerivativeOptions opt;
  opt.method = DerivativeMethod::zero_phase;
  const Derivatives d = differentiate(s.t, s.x, opt);
  for (size_t k = 40; k + 40 < s.t.size(); ++k) {
    EXPECT_NEAR(d.first[k], 3 * s.t[k] - 0.2, 3.0 * 0.005) << k;
    EXPECT_NEAR(d.second[k], 3.0, 1e-2) << k;
  }
}

// Gaps: nothing is invented, and the pieces either side are processed as if the
// other did not exist; a piece shorter than the minimum gets no derivatives.
TEST(Derivatives, GapsStayEmptyAndSegmentsAreIndependent) {
  for (auto method : {DerivativeMethod::forward_difference_lowpass, DerivativeMethod::zero_phase}) {
    DerivativeOptions opt;
    opt.method = method;
    opt.min_segment_samples = 5;
    Series s = sinusoid(30, 0.7, 200);
    const double nan = std::nan("");
    for (int k = 80; k < 90; ++k) s.x[k] = nan;   // occlusion
    for (int k = 93; k < 200; ++k) s.x[k] = nan;  // 3-sample island at 90..92
    for (int k = 150; k < 200; ++k) s.x[k] = std::sin(2 * kPi * 0.7 * s.t[k]);
    const Derivatives d = differentiate(s.t, s.x, opt);
    for (int k = 80; k < 150; ++k) {
      EXPECT_TRUE(std::isnan(d.first[k])) << k;
      EXPECT_TRUE(std::isnan(d.second[k])) << k;
    }
    const Series head{{s.t.begin(), s.t.begin() + 80}, {s.x.begin(), s.x.begin() + 80}};
    const Series tail{{s.t.begin() + 150, s.t.end()}, {s.x.begin() + 150, s.x.end()}};
    const Derivatives dh = differentiate(head.t, head.x, opt);
    const Derivatives dt = differentiate(tail.t, tail.x, opt);
    for (int k = 0; k < 80; ++k) EXPECT_NEAR(d.first[k], dh.first[k], 1e-9);
    for (int k = 0; k < 50; ++k) EXPECT_NEAR(d.second[150 + k], dt.second[k], 1e-9);
  }
}

TEST(Derivatives, RejectsBadInput) {
  DerivativeOptions opt;
  EXPECT_THROW(differentiate({0, 1, 1}, {0, 0, 0}, opt), std::invalid_argument);
  EXPECT_THROW(differentiate({0, 1}, {0}, opt), std::invalid_argument);
  EXPECT_THROW(derivative_method_from_string("savgol"), std::invalid_argument);
  EXPECT_EQ(derivative_method_from_string(to_string(DerivativeMethod::zero_phase)),
            DerivativeMethod::zero_phase);
}

}  // namespace
}  // namespace windbob::signal
