// Chroma siting read from the stream: one rendered scene, its 4:2:0 chroma
// sampled at two different sites and each video saying where, gives the same
// ball centre against the generator's truth; forcing the wrong siting biases
// it by about the sites' distance.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "datasets/generate.h"
#include "pipeline/video/frame_source.h"
#include "pipeline/video/test_files.h"
#include "pipeline/video/timeline.h"
#include "pipeline/vision/track_stage.h"

namespace windbob {
namespace {

struct CentreError {
  Eigen::Vector2d mean_px = Eigen::Vector2d::Zero();
  double rms_px = 0;
  int frames = 0;
};

CentreError centre_error(const std::string& video, const synth::RunTruth& truth,
                         const vision::TrackOptions& opt) {
  const auto timeline = video::read_timeline(video);
  const auto res = vision::track_video(video, timeline.frames, std::nullopt, opt);
  CentreError e;
  double sq = 0;
  for (size_t i = 0; i < res.detections.size() && i < truth.frames.size(); ++i) {
    const auto& d = res.detections[i];
    if (d.status != "ok") continue;
    const Eigen::Vector2d err = Eigen::Vector2d(*d.cx_px, *d.cy_px) - truth.frames[i].centre_px;
    e.mean_px += err;
    sq += err.squaredNorm();
    ++e.frames;
  }
  if (e.frames) {
    e.mean_px /= e.frames;
    e.rms_px = std::sqrt(sq / e.frames);
  }
  return e;
}

video::ChromaLocation declared_siting(const std::string& video) {
  auto src = video::open_libav_source(video, {});
  video::YuvFrame f;
  EXPECT_TRUE(src->next(f));
  return f.chroma_location;
}

TEST(ChromaSiting, SameCentreWhicheverSitingTheStreamDeclares) {
  const video::testing::ScratchDir scratch;
  synth::CampaignSpec spec;
  spec.scale = 0.5;  // radius ≈ 13 px: the chroma grid is coarse against the ball
  spec.duration_s = 5;
  // The ball still for 3 s, then blown out to 12° (slow: little blur).
  synth::RunSpec run;
  run.id = "t40";
  run.throttle_pct = 40;
  run.wind_m_s = 3.3;
  spec.runs = {run};
  spec.encoder.chroma_location = video::ChromaLocation::kTopLeft;
  const auto top_left = synth::generate_campaign(spec, scratch / "top_left");
  spec.encoder.chroma_location = video::ChromaLocation::kBottom;
  const auto bottom = synth::generate_campaign(spec, scratch / "bottom");
  ASSERT_EQ(declared_siting(top_left.videos[0]), video::ChromaLocation::kTopLeft);
  ASSERT_EQ(declared_siting(bottom.videos[0]), video::ChromaLocation::kBottom);

  for (const bool calibrated : {true, false}) {
    vision::TrackOptions opt;
    opt.params.calibrated_centre = calibrated;  // false: the chroma mask's centroid
    const CentreError a = centre_error(top_left.videos[0], top_left.runs[0], opt);
    const CentreError b = centre_error(bottom.videos[0], bottom.runs[0], opt);
    // The bottom-sited video read as if sited top-left: its chroma taken
    // (0.5, 1) px up and left of where it was sampled.
    opt.params.siting = vision::ChromaSiting{0, 0};
    const CentreError wrong = centre_error(bottom.videos[0], bottom.runs[0], opt);
    std::printf("calibrated %d: top-left mean %+.3f %+.3f rms %.3f px (%d frames); bottom %+.3f %+.3f rms %.3f "
                "(%d); bottom read as top-left %+.3f %+.3f rms %.3f (%d)\n",
                calibrated, a.mean_px.x(), a.mean_px.y(), a.rms_px, a.frames, b.mean_px.x(), b.mean_px.y(),
                b.rms_px, b.frames, wrong.mean_px.x(), wrong.mean_px.y(), wrong.rms_px, wrong.frames);
    const int n = static_cast<int>(top_left.runs[0].frames.size());
    EXPECT_GE(a.frames, n - 2);
    EXPECT_GE(b.frames, n - 2);
    EXPECT_LT((a.mean_px - b.mean_px).norm(), 0.1) << calibrated;
    const double bound_px = calibrated ? 0.2 : 0.6;  // the mask's threshold is biased by shading
    EXPECT_LT(a.rms_px, bound_px) << calibrated;
    EXPECT_LT(b.rms_px, bound_px) << calibrated;
    if (calibrated) {
      // The still ball's calibration absorbs most of the shift (it is fixed),
      // not where blur and the learnt scene change the weighting.
      EXPECT_GT(wrong.rms_px, b.rms_px + 0.05);
    } else {
      // Chroma read (0.5, 1) px up-left of where it was sampled: the mask follows it.
      const Eigen::Vector2d shift = wrong.mean_px - b.mean_px;
      EXPECT_LT(shift.y(), -0.6);
      EXPECT_LT(shift.x(), -0.25);
      EXPECT_GT(wrong.rms_px, 2 * b.rms_px);
    }
  }
}

}  // namespace
}  // namespace windbob
