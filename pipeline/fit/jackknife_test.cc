// The jackknife covariance against a second method: with runs that disagree
// (each swung with its own true C_d), the spread of the leave-one-out fits must
// match the standard error of the per-run fits' mean; with runs that agree it
// must be small.

#include "pipeline/fit/jackknife.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/fit/test_support.h"

namespace windbob::fit {
namespace {

double fitted_cd(const std::vector<RunSamples>& runs, const FitOptions& o) {
  const FitResult f = fit_trajectories(runs, o);
  EXPECT_TRUE(f.converged);
  return f.find("cd")->value;
}

std::vector<RunSamples> swings(const std::vector<double>& cds) {
  std::vector<RunSamples> runs;
  for (std::size_t i = 0; i < cds.size(); ++i) {
    reference::Physics truth;
    truth.drag_coefficient = cds[i];
    testing::SimulatedRun s;
    s.run_id = "free" + std::to_string(i);
    s.theta0_rad = 30 * std::acos(-1.0) / 180;
    s.duration_s = 15;
    s.seed = 3 + static_cast<unsigned>(i);
    runs.push_back(testing::simulate_run_samples(truth, s));
  }
  return runs;
}

TEST(Jackknife, SpreadOfDisagreeingRunsIsTheStandardErrorOfTheirMean) {
  const std::vector<RunSamples> runs = swings({0.45, 0.50, 0.55});
  FitOptions o;
  o.base = testing::base_params_of(reference::Physics{});
  double sum = 0, sq = 0;
  for (const RunSamples& r : runs) {
    const double c = fitted_cd({r}, o);
    sum += c;
    sq += c * c;
  }
  const double n = static_cast<double>(runs.size());
  const double sem = std::sqrt((sq - sum * sum / n) / (n - 1) / n);
  const GlobalCovariance jk = jackknife_globals(runs, o, {0, 1, 2});
  ASSERT_EQ(jk.n_fits, 3);
  ASSERT_EQ(jk.names, (std::vector<std::string>{"cd"}));
  const double sigma = std::sqrt(jk.matrix[0][0]);
  EXPECT_NEAR(sigma / sem, 1.0, 0.2) << "jackknife " << sigma << ", standard error " << sem;
  // The solver's own σ knows nothing of the disagreement: far smaller.
  const FitResult all = fit_trajectories(runs, o);
  EXPECT_LT(all.find("cd")->sigma, 0.2 * sigma);

  const GlobalCovariance agree = jackknife_globals(swings({0.5, 0.5, 0.5}), o, {0, 1, 2});
  ASSERT_EQ(agree.n_fits, 3);
  EXPECT_LT(std::sqrt(agree.matrix[0][0]), 0.1 * sigma);
}

}  // namespace
}  // namespace windbob::fit
