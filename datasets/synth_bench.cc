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

// A 10 s free swing at full size, rendered frame after frame (cycling).
struct RenderedRun {
  CampaignSpec spec = bench_spec(10);
  RunTruth truth = simulate_run(spec, 0);
  PinholeCamera camera = campaign_camera(spec);
  FrameRenderer renderer{paint_background(camera, {}), {}};
  size_t k = 0;
  const cv::Mat& next_frame() {
    const cv::Mat& frame = renderer.render(frame_content(spec, camera, truth, k));
    k = (k + 1) % truth.frames.size();
    return frame;
  }
};

void BM_RenderFrame1080p(benchmark::State& state) {
  RenderedRun run;
  for (auto _ : state) benchmark::DoNotOptimize(run.next_frame().data);
  state.SetItemsProcessed(state.iterations());  // frames
}
BENCHMARK(BM_RenderFrame1080p)->Unit(benchmark::kMillisecond);

void BM_RenderAndEncodeFrame1080p(benchmark::State& state) {
  RenderedRun run;
  const std::string path =
      (std::filesystem::temp_directory_path() / "windbob_synth_bench.mp4").string();
  {
    VideoWriter video(path, run.camera.width_px, run.camera.height_px, 30, 1, run.spec.encoder);
    for (auto _ : state) video.write(run.next_frame());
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
