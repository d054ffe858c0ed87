// windbob_video_bench: decode + track wall time against `ffmpeg -i VIDEO -f null -`
// on the same 1080p video, side by side (alternating, best of each), with peak
// memory for the first half and the whole video (it must be flat in length) and,
// given the generator's truth, centre and angle errors. Without --video it makes
// a 1080p swinging-ball clip itself. Run by scripts/bench.sh.
//
//   windbob_video_bench [--video V.mp4 [--truth truth.json --run ID --manifest manifest.json]]

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "pipeline/store/detections.h"
#include "pipeline/store/runs.h"
#include "pipeline/video/decode_stage.h"
#include "pipeline/video/test_clip.h"
#include "pipeline/vision/track_stage.h"

namespace fs = std::filesystem;
using namespace windbob;

namespace {

struct Run {
  double wall_s = 0;
  long max_rss_kb = 0;
  int status = 0;
};

// Runs f in a child process: wall time and the child's peak resident memory.
template <typename F>
Run in_child(F f) {
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) _exit(f());
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  Run r;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.max_rss_kb = ru.ru_maxrss;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
  return r;
}

int decode_and_track(const std::string& video, const std::string& store_path,
                     const std::optional<cv::Point2d>& pivot) {
  try {
    fs::remove(store_path);
    store::Database db = store::Database::open(store_path);
    store::put_run(db, store::RunRecord{"bench", "free_swing", {}, video, {}, {}, {}, {}});
    video::run_decode(db, "bench");
    vision::TrackOptions opt;
    opt.params.pivot_px = pivot;
    const auto s = vision::run_track(db, "bench", opt);
    fmt::print(stderr, "  track: {}\n", s.message);
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "  failed: {}\n", e.what());
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string video, truth_path, run_id = "free", manifest_path;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--video" && i + 1 < argc)
      video = argv[++i];
    else if (a == "--truth" && i + 1 < argc)
      truth_path = argv[++i];
    else if (a == "--run" && i + 1 < argc)
      run_id = argv[++i];
    else if (a == "--manifest" && i + 1 < argc)
      manifest_path = argv[++i];
    // --benchmark_* (from scripts/bench.sh) and anything else: ignored.
  }
  const fs::path work =
      fs::temp_directory_path() / ("windbob_video_bench_" + std::to_string(getpid()));
  fs::create_directories(work);
  if (video.empty()) {
    video = (work / "swing1080.mp4").string();
    fmt::print("making a 1080p test clip (10 s, ball radius 26 px, up to ~100 px/frame)...\n");
    video::testing::ClipSpec s;
    s.width = 1920;
    s.height = 1080;
    s.n_frames = 300;
    s.radius_px = 26;
    s.centre_px = video::testing::pendulum_path({960, 92}, 780, 1.2, 2.0, 0.5);
    s.clutter_area = cv::Rect(0, 0, 1920, 300);
    video::testing::write_mp4(s, video, 23);
  }
  std::optional<cv::Point2d> pivot;
  if (!manifest_path.empty()) {
    const auto m = nlohmann::json::parse(std::ifstream(manifest_path));
    if (m.contains("camera") && m["camera"].contains("pivot_px"))
      pivot = cv::Point2d(m["camera"]["pivot_px"][0].get<double>(),
                          m["camera"]["pivot_px"][1].get<double>());
  }
  const std::string half = (work / "half.mp4").string();
  const std::string cut = "ffmpeg -hide_banner -loglevel error -y -i '" + video + "' -t " +
                          std::to_string(video::read_timeline(video).info.duration_s / 2) +
                          " -c copy '" + half + "'";
  if (std::system(cut.c_str()) != 0) fmt::print(stderr, "cannot cut the half video\n");

  const std::string ffmpeg = "ffmpeg -hide_banner -loglevel error -i '" + video + "' -f null -";
  double best_ffmpeg = 1e9, best_ours = 1e9;
  long rss_full = 0;
  for (int rep = 0; rep < 2; ++rep) {
    const Run f = in_child([&] { return std::system(ffmpeg.c_str()) == 0 ? 0 : 1; });
    const Run o =
        in_child([&] { return decode_and_track(video, (work / "s.sqlite").string(), pivot); });
    if (f.status || o.status) {
      fmt::print("FAILED (ffmpeg status {}, windbob status {})\n", f.status, o.status);
      return 1;
    }
    best_ffmpeg = std::min(best_ffmpeg, f.wall_s);
    best_ours = std::min(best_ours, o.wall_s);
    rss_full = std::max(rss_full, o.max_rss_kb);
  }
  const auto tl = video::read_timeline(video);
  fmt::print("video: {} ({}x{}, {} frames)\n", video, tl.info.width, tl.info.height,
             static_cast<long long>(tl.info.n_frames));
  fmt::print("ffmpeg -f null:        {:7.2f} s  ({:.0f} frames/s)\n", best_ffmpeg,
             tl.info.n_frames / best_ffmpeg);
  fmt::print("windbob decode+track:  {:7.2f} s  ({:.0f} frames/s)\n", best_ours,
             tl.info.n_frames / best_ours);
  fmt::print("ratio decode+track / ffmpeg = {:.3f}  (target <= 1.3)\n", best_ours / best_ffmpeg);
  const Run h =
      in_child([&] { return decode_and_track(half, (work / "h.sqlite").string(), pivot); });
  fmt::print("peak memory: half video {:.1f} MB, whole video {:.1f} MB (flat: ratio {:.3f})\n",
             h.max_rss_kb / 1024.0, rss_full / 1024.0,
             static_cast<double>(rss_full) / std::max(1L, h.max_rss_kb));

  if (!truth_path.empty()) {
    // Centre and angle errors against the generator's truth.
    const auto truth = nlohmann::json::parse(std::ifstream(truth_path));
    const nlohmann::json* run = nullptr;
    for (const auto& r : truth["runs"])
      if (r["id"] == run_id) run = &r;
    if (!run) {
      fmt::print("no run {} in {}\n", run_id, truth_path);
      return 1;
    }
    decode_and_track(video, (work / "s.sqlite").string(), pivot);
    store::Database db = store::Database::open((work / "s.sqlite").string());
    const auto dets = store::get_detections(db, "bench");
    const auto& fr = (*run)["frames"];
    long visible = 0, found = 0, ok_on_occluded = 0, occluded = 0;
    double sq = 0, sq_theta = 0, max_px = 0;
    for (size_t i = 0; i < dets.size() && i < fr["cx_px"].size(); ++i) {
      const bool occ = fr["occluded"][i].get<bool>();
      const double tx = fr["cx_px"][i], ty = fr["cy_px"][i], tr = fr["radius_px"][i];
      const bool inside =
          tx - tr >= 0 && ty - tr >= 0 && tx + tr < tl.info.width && ty + tr < tl.info.height;
      if (occ) {
        ++occluded;
        ok_on_occluded += dets[i].status == "ok";
        continue;
      }
      if (!inside) continue;
      ++visible;
      if (dets[i].status != "ok") continue;
      ++found;
      const double e = std::hypot(*dets[i].cx_px - tx, *dets[i].cy_px - ty);
      sq += e * e;
      max_px = std::max(max_px, e);
      if (pivot) {
        const double tm = std::atan2(*dets[i].cx_px - pivot->x, *dets[i].cy_px - pivot->y);
        const double tt = std::atan2(tx - pivot->x, ty - pivot->y);
        sq_theta += (tm - tt) * (tm - tt);
      }
    }
    fmt::print(
        "run {}: detected {} of {} visible frames ({:.3f}%, target >= 99.5%), {} ok on {} "
        "occluded (target 0)\n",
        run_id, found, visible, 100.0 * found / std::max(1L, visible), ok_on_occluded, occluded);
    fmt::print("run {}: centre error rms {:.3f} px, max {:.3f} px", run_id,
               std::sqrt(sq / std::max(1L, found)), max_px);
    if (pivot)
      fmt::print("; angle error from tracking alone (true pivot) rms {:.4f} deg",
                 std::sqrt(sq_theta / std::max(1L, found)) * 180 / M_PI);
    fmt::print("\n");
  }
  fs::remove_all(work);
  return 0;
}
