// Generator speed at full size (1920×1080): simulating a 60 s run, rendering a
// frame (ball, string, YUV update, sensor noise) and rendering + H.264 encoding.
// The default campaign is 7 × 1800 frames; frames/s here bound its duration.

#include <benchmark/benchmark.h>

#include <filesystem>

#include "datasets/generate.h"
#include "datasets/scene.h"
#include "datasets/video_encoder.h"

namespace windbob::synth {
namespace {

CampaignSpec bench_spec(double duration_s) {
  CampaignSpec s;
  s.duration_s = duration_s;
  s.runs = {CampaignSpec::default_runs().front()};  // the free swing: the most motion blur
  return s;
}

void BM_SimulateRun60s(benchmark::State& state) {
  const CampaignSpec spec = bench_spec(60);
  for (auto _ : state) benchmark::DoNotOptimize(simulate_run(spec, 0).frames.size());
}
BENCHMARK(BM_SimulateRun60s)->Unit(benchmark::kMillisecond);

void BM_RenderFrame1080p(benchmark::State& state) {
  const CampaignSpec spec = bench_spec(10);
  const RunTruth truth = simulate_run(spec, 0);
  const PinholeCamera camera = campaign_camera(spec);
  FrameRenderer renderer(paint_background(camera, {}), {});
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(renderer.render(frame_content(spec, camera, truth, k)).data);
    k = (k + 1) % truth.frames.size();
  }
  state.SetItemsProcessed(state.iterations());  // frames
}
BENCHMARK(BM_RenderFrame1080p)->Unit(benchmark::kMillisecond);

void BM_RenderAndEncodeFrame1080p(benchmark::State& state) {
  const CampaignSpec spec = bench_spec(10);
  const RunTruth truth = simulate_run(spec, 0);
  const PinholeCamera camera = campaign_camera(spec);
  FrameRenderer renderer(paint_background(camera, {}), {});
  const std::string path =
      (std::filesystem::temp_directory_path() / "windbob_synth_bench.mp4").string();
  {
    VideoWriter video(path, camera.width_px, camera.height_px, 30, 1, spec.encoder);
    size_t k = 0;
    for (auto _ : state) {
      video.write(renderer.render(frame_content(spec, camera, truth, k)));
      k = (k + 1) % truth.frames.size();
    }
    video.finish();
  }
  std::filesystem::remove(path);
  state.SetItemsProcessed(state.iterations());
}
// Enough frames that x264's look-ahead start-up does not dominate.
BENCHMARK(BM_RenderAndEncodeFrame1080p)->Unit(benchmark::kMillisecond)->Iterations(150);

}  // namespace
}  // namespace windbob::synth

BENCHMARK_MAIN();
