// Speed of the estimators on one minute of 30 fps video (1801 frames), the
// length of a campaign's wind run.

#include <benchmark/benchmark.h>

#include "pipeline/estimate/dynamic_estimator.h"
#include "pipeline/estimate/ekf.h"
#include "pipeline/estimate/equilibrium_estimator.h"
#include "pipeline/estimate/rts_smoother.h"
#include "pipeline/estimate/simulated_history.h"

namespace windbob::estimate {
namespace {

const SimulatedRun& one_minute() {
  static const SimulatedRun run = [] {
    SimulationSpec spec;
    spec.wind = reference::ramped_wind({4.35, 0}, 2.0, 1.0);
    spec.duration_s = 60;
    spec.theta_noise_rad = 3.5e-4;
    return simulate_history(spec);
  }();
  return run;
}

void BM_Ekf60s(benchmark::State& state) {
  const SimulatedRun& run = one_minute();
  const model::ParamsD P;
  for (auto _ : state) benchmark::DoNotOptimize(run_ekf(P, run.history));
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(run.history.size()),
                                                  benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Ekf60s)->Unit(benchmark::kMillisecond);

void BM_EkfAndSmoother60s(benchmark::State& state) {
  const SimulatedRun& run = one_minute();
  const model::ParamsD P;
  for (auto _ : state)
    benchmark::DoNotOptimize(smoothed_wind(run.history, rts_smooth(run_ekf(P, run.history))));
}
BENCHMARK(BM_EkfAndSmoother60s)->Unit(benchmark::kMillisecond);

void BM_Dynamic60s(benchmark::State& state) {
  const SimulatedRun& run = one_minute();
  const model::ParamsD P;
  for (auto _ : state) benchmark::DoNotOptimize(estimate_dynamic(P, run.history));
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(run.history.size()),
                                                  benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Dynamic60s)->Unit(benchmark::kMillisecond);

void BM_Equilibrium60s(benchmark::State& state) {
  const SimulatedRun& run = one_minute();
  const model::ParamsD P;
  for (auto _ : state) benchmark::DoNotOptimize(estimate_equilibrium(P, run.history));
}
BENCHMARK(BM_Equilibrium60s)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace windbob::estimate

BENCHMARK_MAIN();
