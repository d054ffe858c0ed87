// How fast the model runs: one minute of video (1800 frames at 30 fps) of the
// free swing from 84°, and one RK4 step of the planar model (what fits and the
// EKF evaluate thousands of times).

#include <benchmark/benchmark.h>

#include <numbers>

#include "pipeline/model/pendulum.h"
#include "pipeline/model/simulator.h"

namespace windbob::model {
namespace {

void BM_SimulateOneMinuteFreeSwing(benchmark::State& state) {
  const ParamsD P;
  const auto init = state_from_spherical(P.length_m, 84 * std::numbers::pi / 180, 0, 0, 0);
  for (auto _ : state) {
    auto s = simulate(P, constant_wind({0, 0}), init, 60.0, 1 / 30.0);
    benchmark::DoNotOptimize(s.back().theta_rad);
  }
  state.counters["sim_s_per_s"] =
      benchmark::Counter(60.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_SimulateOneMinuteFreeSwing)->Unit(benchmark::kMillisecond);

void BM_PlanarRk4Step(benchmark::State& state) {
  const ParamsD P;
  double th = 0.3, om = 0.1;
  for (auto _ : state) {
    planar_rk4_step<double>(P, 4.35, 1e-3, &th, &om);
    benchmark::DoNotOptimize(th);
  }
}
BENCHMARK(BM_PlanarRk4Step);

}  // namespace
}  // namespace windbob::model

BENCHMARK_MAIN();
