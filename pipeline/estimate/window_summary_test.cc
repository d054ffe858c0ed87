// Summary windows and the calibration line against closed forms.

#include "pipeline/estimate/window_summary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pipeline/estimate/calibration_line.h"

namespace windbob::estimate {
namespace {

TEST(WindowSummary, LastTenSecondsOfARun) {
  // 30 fps over 0…60 s, value = t: the last 10 s hold t = 50 … 60, 301 frames,
  // mean 55 and std of a uniform grid sqrt(n(n+1)/12)·dt.
  std::vector<double> t, v;
  for (int k = 0; k <= 1800; ++k) {
    t.push_back(k / 30.0);
    v.push_back(k / 30.0);
  }
  const TimeWindow w = last_window(t.front(), t.back(), 10);
  EXPECT_DOUBLE_EQ(w.begin_s, 50);
  const WindowStats s = window_stats(t, v, w);
  EXPECT_EQ(s.n, 301u);
  EXPECT_NEAR(s.mean, 55, 1e-9);
  EXPECT_NEAR(s.std, std::sqrt(301.0 * 302.0 / 12.0) / 30.0, 1e-9);
  // A settable window.
  EXPECT_EQ(window_stats(t, v, last_window(0, 60, 5)).n, 151u);
}

// The uncertainty of a correlated window's mean, against the scatter of the
// means over many independent realisations (AR(1), ρ = 0.8: the plain std/√n
// is three times too small, since the variance of the mean is σ²/n·(1+ρ)/(1−ρ)).
TEST(WindowSummary, BatchMeansCoverCorrelatedScatter) {
  const int n = 300, realisations = 400;
  const double rho = 0.8;
  std::mt19937 rng(11);
  std::normal_distribution<double> white(0, 1);
  std::vector<double> t(n);
  for (int k = 0; k < n; ++k) t[k] = k / 30.0;
  const TimeWindow w{t.front(), t.back()};
  double sum_mean = 0, sum_mean2 = 0, sum_u2 = 0, sum_plain2 = 0;
  for (int r = 0; r < realisations; ++r) {
    std::vector<double> v(n);
    double x = white(rng) / std::sqrt(1 - rho * rho);  // stationary start
    for (int k = 0; k < n; ++k) v[k] = x = rho * x + white(rng);
    const WindowStats s = window_stats(t, v, w);
    sum_mean += s.mean;
    sum_mean2 += s.mean * s.mean;
    const double u = batch_mean_sigma(t, v, w);
    sum_u2 += u * u;
    sum_plain2 += s.std * s.std / n;
  }
  const double m = sum_mean / realisations;
  const double scatter = std::sqrt(sum_mean2 / realisations - m * m);
  const double u_rms = std::sqrt(sum_u2 / realisations);
  EXPECT_NEAR(u_rms / scatter, 1.0, 0.2);
  EXPECT_LT(std::sqrt(sum_plain2 / realisations) / scatter, 0.5);  // the plain formula is not
  // Too few values: NaN; fewer than two per batch: std/√n.
  EXPECT_TRUE(std::isnan(batch_mean_sigma({0.0}, {1.0}, {0, 1})));
  EXPECT_NEAR(batch_mean_sigma({0, 1, 2}, {1, 2, 3}, {0, 2}), 1 / std::sqrt(3.0), 1e-12);
}

TEST(WindowSummary, NaNsAreSkippedAndCounted) {
  const std::vector<double> t{0, 1, 2, 3}, v{1, std::nan(""), 3, 5};
  const WindowStats s = window_stats(t, v, {0.5, 3});
  EXPECT_EQ(s.n, 2u);
  EXPECT_DOUBLE_EQ(s.mean, 4);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(2.0));
  EXPECT_TRUE(std::isnan(window_stats(t, v, {10, 20}).mean));
}

TEST(WindowSummary, TooShortRunIsAClearMessageNotANumber) {
  try {
    last_window(0.0, 6.5, 10.0);
    FAIL() << "no error";
  } catch (const WindowTooShort& e) {
    EXPECT_NE(std::string(e.what()).find("run lasts 6.50 s, shorter than the 10.00 s"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(last_window(0, 60, 0), std::invalid_argument);
}

TEST(CalibrationLine, ExactLineAndTextbookStandardErrors) {
  // y = 0.3 + 0.095 x on the default throttles: exact, zero residual.
  const std::vector<double> x{20, 30, 40, 50, 60, 70};
  std::vector<double> y;
  for (double xi : x) y.push_back(0.3 + 0.095 * xi);
  const CalibrationLine exact = fit_calibration_line(x, y);
  EXPECT_NEAR(exact.slope_m_s_per_pct, 0.095, 1e-12);
  EXPECT_NEAR(exact.intercept_m_s, 0.3, 1e-10);
  EXPECT_NEAR(*exact.slope_sigma_m_s_per_pct, 0.0, 1e-10);

  // Perturbed: closed-form OLS with Sxx = Σ(x − x̄)²,
  // se(slope) = s/sqrt(Sxx), se(intercept) = s·sqrt(1/n + x̄²/Sxx).
  const std::vector<double> e{0.05, -0.03, 0.02, -0.06, 0.04, -0.01};
  for (std::size_t i = 0; i < y.size(); ++i) y[i] += e[i];
  const CalibrationLine l = fit_calibration_line(x, y);
  double xbar = 0, ybar = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    xbar += x[i] / 6;
    ybar += y[i] / 6;
  }
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - xbar) * (x[i] - xbar);
    sxy += (x[i] - xbar) * (y[i] - ybar);
  }
  const double slope = sxy / sxx, intercept = ybar - slope * xbar;
  double rss = 0;
  for (std::size_t i = 0; i < x.size(); ++i) rss += std::pow(y[i] - intercept - slope * x[i], 2);
  const double s = std::sqrt(rss / 4);
  EXPECT_NEAR(l.slope_m_s_per_pct, slope, 1e-12);
  EXPECT_NEAR(l.intercept_m_s, intercept, 1e-10);
  EXPECT_NEAR(*l.slope_sigma_m_s_per_pct, s / std::sqrt(sxx), 1e-12);
  EXPECT_NEAR(*l.intercept_sigma_m_s, s * std::sqrt(1.0 / 6 + xbar * xbar / sxx), 1e-10);
  EXPECT_NEAR(*l.slope_intercept_correlation, -xbar / std::sqrt(sxx / 6 + xbar * xbar), 1e-10);
  EXPECT_NEAR(l.residual_rms_m_s, std::sqrt(rss / 6), 1e-12);
  EXPECT_EQ(l.n, 6u);
}

TEST(CalibrationLine, TwoRunsHaveNoUncertaintyAndOneIsRefused) {
  const CalibrationLine l = fit_calibration_line({30, 60}, {2.0, 5.0});
  EXPECT_NEAR(l.slope_m_s_per_pct, 0.1, 1e-12);
  EXPECT_FALSE(l.slope_sigma_m_s_per_pct);
  EXPECT_THROW(fit_calibration_line({30, 30}, {2.0, 2.1}), std::invalid_argument);
  EXPECT_THROW(fit_calibration_line({30}, {2.0}), std::invalid_argument);
}

}  // namespace
}  // namespace windbob::estimate
