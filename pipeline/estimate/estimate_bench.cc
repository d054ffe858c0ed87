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

// Times `estimate(params, history)` over the minute; with frames_per_s, the
// rate in frames of video per second of CPU.
template <typename Estimate>
void time_minute(benchmark::State& state, Estimate&& estimate, bool frames_per_s = true) {
  const SimulatedRun& run = one_minute();
  const model::ParamsD P;
  for (auto _ : state) benchmark::DoNotOptimize(estimate(P, run.history));
  if (frames_per_s)
    state.counters["frames/s"] = benchmark::Counter(static_cast<double>(run.history.size()),
                                                    benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Ekf60s(benchmark::State& state) {
  time_minute(state, [](const auto& P, const auto& h) { return run_ekf(P, h); });
}
BENCHMARK(BM_Ekf60s)->Unit(benchmark::kMillisecond);

void BM_EkfAndSmoother60s(benchmark::State& state) {
  const auto ekf_and_smoother = [](const auto& P, const auto& h) {
    return smoothed_wind(h, rts_smooth(run_ekf(P, h)));
  };
  time_minute(state, ekf_and_smoother, false);
}
BENCHMARK(BM_EkfAndSmoother60s)->Unit(benchmark::kMillisecond);

void BM_Dynamic60s(benchmark::State& state) {
  time_minute(state, [](const auto& P, const auto& h) { return estimate_dynamic(P, h); });
}
BENCHMARK(BM_Dynamic60s)->Unit(benchmark::kMillisecond);

void BM_Equilibrium60s(benchmark::State& state) {
  time_minute(
      state, [](const auto& P, const auto& h) { return estimate_equilibrium(P, h); }, false);
}
BENCHMARK(BM_Equilibrium60s)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace windbob::estimate

BENCHMARK_MAIN();
