#include "pipeline/signal/butterworth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pipeline/signal/iir_filter.h"
#include "pipeline/signal/sinusoid_fit_test_util.h"

namespace windbob::signal {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Butterworth, MagnitudeMatchesThePrewarpedAnalogPrototype) {
  const double fs = 30, fc = 5;
  const Biquad f = butterworth_lowpass(fc, fs);
  EXPECT_NEAR(std::abs(frequency_response(f, 0, fs)), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(frequency_response(f, fc, fs)), 1.0 / std::sqrt(2.0), 1e-12);
  // Bilinear transform: digital f ↔ analog Ω = tan(π f / fs) (scaled), where the
  // analog Butterworth has |H|² = 1 / (1 + (Ω/Ωc)⁴).
  for (double fr : {0.3, 1.0, 2.5, 7.0, 10.0, 14.0}) {
    const double ratio = std::tan(kPi * fr / fs) / std::tan(kPi * fc / fs);
    EXPECT_NEAR(std::abs(frequency_response(f, fr, fs)), 1.0 / std::sqrt(1 + std::pow(ratio, 4)),
                1e-12)
        << fr << " Hz";
  }
  // A zero at Nyquist (b = [1 2 1]).
  EXPECT_NEAR(std::abs(frequency_response(f, fs / 2, fs)), 0.0, 1e-12);
}

TEST(Butterworth, RejectsCutoffsOutsideTheBand) {
  EXPECT_THROW(butterworth_lowpass(0, 30), std::invalid_argument);
  EXPECT_THROW(butterworth_lowpass(15, 30), std::invalid_argument);
  EXPECT_THROW(butterworth_lowpass(-1, 30), std::invalid_argument);
}

// A steady sinusoid through the causal filter comes out multiplied by H(e^{jωT}):
// amplitude and phase measured on the signal against the transfer function.
TEST(Butterworth, CausalSinusoidResponseMatchesTransferFunction) {
  const double fs = 30, fc = 4;
  const Biquad f = butterworth_lowpass(fc, fs);
  for (double fr : {0.5, 2.0, 4.0, 6.0, 9.0}) {
    const double w = 2 * kPi * fr;
    std::vector<double> t, x;
    for (int k = 0; k < 1200; ++k) {
      t.push_back(k / fs);
      x.push_back(std::sin(w * t.back()));
    }
    const auto y = filter_causal(f, x);
    const auto measured = testing::fit_sinusoid(t, y, w, 300, t.size());
    const auto expected = frequency_response(f, fr, fs);
    EXPECT_NEAR(std::abs(measured), std::abs(expected), 1e-6) << fr << " Hz";
    EXPECT_NEAR(std::arg(measured), std::arg(expected), 1e-6) << fr << " Hz";
  }
}

TEST(Butterworth, ZeroPhaseResponseIsMagnitudeSquaredWithoutLag) {
  const double fs = 30, fc = 4;
  const Biquad f = butterworth_lowpass(fc, fs);
  for (double fr : {0.6, 2.0, 4.0, 6.0}) {
    const double w = 2 * kPi * fr;
    std::vector<double> t, x;
    for (int k = 0; k < 1500; ++k) {
      t.push_back(k / fs);
      x.push_back(std::sin(w * t.back() + 0.3));
    }
    const auto y = filter_zero_phase(f, x, 30);
    const auto measured = testing::fit_sinusoid(t, y, w, 300, 1200);
    EXPECT_NEAR(std::abs(measured), std::norm(frequency_response(f, fr, fs)), 1e-6) << fr;
    EXPECT_NEAR(std::arg(measured), 0.3, 1e-6) << fr;
  }
}

TEST(Butterworth, StartsFromSteadyStateWithoutTransient) {
  const Biquad f = butterworth_lowpass(3, 30);
  const std::vector<double> constant(50, 2.5);
  for (double y : filter_causal(f, constant)) EXPECT_NEAR(y, 2.5, 1e-12);
  for (double y : filter_zero_phase(f, constant, 10)) EXPECT_NEAR(y, 2.5, 1e-12);
}

}  // namespace
}  // namespace windbob::signal
