#include "pipeline/vision/tracker.h"

#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pipeline/video/frame_source.h"
#include "pipeline/video/test_clip.h"
#include "pipeline/video/test_files.h"
#include "pipeline/video/timeline.h"
#include "pipeline/vision/track_stage.h"

namespace windbob::vision {
namespace {

using video::testing::ClipSpec;
using video::testing::ClipTruth;
using video::testing::ScratchDir;

// A 640x360 swing (radius 14 px, up to ~36 px per frame at the bottom, shutter
// open half the frame: blurred) after 0.25 s at rest, clutter above the path.
ClipSpec swing(double amplitude_rad = 0.7, int n_frames = 75) {
  ClipSpec s;
  s.width = 640;
  s.height = 360;
  s.n_frames = n_frames;
  s.radius_px = 14;
  s.centre_px = video::testing::pendulum_path({320.3, -80.6}, 390.2, amplitude_rad, 1.6, 0.25);
  s.clutter_area = cv::Rect(0, 0, 640, 150);
  s.seed = 11;
  return s;
}

struct Errors {
  int visible = 0, detected_visible = 0, hidden = 0, ok_on_hidden = 0;
  double rms_px = 0, max_px = 0;
};

Errors compare(const TrackResult& r, const ClipTruth& truth) {
  Errors e;
  double sq = 0;
  int n = 0;
  for (size_t i = 0; i < truth.centre_px.size(); ++i) {
    const auto& d = r.detections[i];
    if (truth.hidden[i]) {
      ++e.hidden;
      e.ok_on_hidden += d.status == "ok";
      continue;
    }
    if (!truth.fully_visible[i]) continue;
    ++e.visible;
    if (d.status != "ok") continue;
    ++e.detected_visible;
    const double err = std::hypot(*d.cx_px - truth.centre_px[i].x, *d.cy_px - truth.centre_px[i].y);
    sq += err * err;
    ++n;
    e.max_px = std::max(e.max_px, err);
  }
  e.rms_px = n ? std::sqrt(sq / n) : 1e9;
  return e;
}

// The coverage-weighted centre, which these clips' subpixel bounds are for.
TrackOptions coverage_options() {
  TrackOptions o;
  o.params.coverage_weighted_centre = true;
  return o;
}

TrackResult track(const std::string& path, const std::optional<HsvRange>& range = {},
                  const TrackOptions& opt = coverage_options()) {
  const auto tl = video::read_timeline(path);
  return track_video(path, tl.frames, range, opt);
}

void report(const char* what, const Errors& e, const TrackResult& r) {
  std::printf(
      "[%s] visible %d, detected %d, hidden %d, ok on hidden %d, centre error rms %.3f px, "
      "max %.3f px, full-frame searches %lld, range H %.0f-%.0f S>=%.0f V>=%.0f\n",
      what, e.visible, e.detected_visible, e.hidden, e.ok_on_hidden, e.rms_px, e.max_px,
      static_cast<long long>(r.full_searches), r.range.low[0], r.range.high[0], r.range.low[1],
      r.range.low[2]);
}

TEST(TrackerTest, CentreAccuracyAgainstTruthWithMotionBlurAndCompression) {
  ScratchDir dir;
  const ClipTruth truth = video::testing::write_mp4(swing(), dir / "swing.mp4");
  const TrackResult r = track(dir / "swing.mp4");
  const Errors e = compare(r, truth);
  report("h264", e, r);
  EXPECT_EQ(e.detected_visible, e.visible);
  EXPECT_LT(e.rms_px, 0.35);
  EXPECT_LT(e.max_px, 1.0);
  EXPECT_EQ(r.full_searches, 0);  // the region of interest never lost it
  for (const auto& d : r.detections) EXPECT_NEAR(*d.radius_px, 14, 1.5) << d.frame;
  // The default (weighted centre calibrated on the still first frames) finds
  // every frame too, as exactly; the plain filled-mask centroid less so.
  const Errors e_cal = compare(track(dir / "swing.mp4", {}, TrackOptions{}), truth);
  report("h264, calibrated weighted centre", e_cal, r);
  EXPECT_EQ(e_cal.detected_visible, e_cal.visible);
  EXPECT_LT(e_cal.rms_px, 0.4);
  TrackOptions mask;
  mask.params.calibrated_centre = false;
  const Errors e_mask = compare(track(dir / "swing.mp4", {}, mask), truth);
  report("h264, mask centroid", e_mask, r);
  EXPECT_EQ(e_mask.detected_visible, e_mask.visible);
  EXPECT_LT(e_mask.rms_px, 1.0);
  EXPECT_LT(e_cal.rms_px, 0.8 * e_mask.rms_px);
}

TEST(TrackerTest, SubpixelCentreOnLosslessFramesIsUnbiasedByShadingAndBlur) {
  ScratchDir dir;
  ClipSpec s = swing();
  s.n_frames = 40;
  const ClipTruth truth = video::testing::write_png_sequence(s, dir / "seq");
  const TrackResult r = track(dir / "seq");
  const Errors e = compare(r, truth);
  report("png", e, r);
  EXPECT_EQ(r.settings.decoder, "opencv:image_sequence");
  EXPECT_EQ(e.detected_visible, e.visible);
  EXPECT_LT(e.rms_px, 0.25);
  // The mask centroid alone (no coverage model) is biased by shading x blur;
  // the default calibrated weighted centre is not.
  TrackOptions mask;
  mask.params.calibrated_centre = false;
  const Errors e_mask = compare(track(dir / "seq", {}, mask), truth);
  report("png, mask centroid", e_mask, r);
  EXPECT_LT(e.rms_px, 0.5 * e_mask.rms_px);
  const Errors e_cal = compare(track(dir / "seq", {}, TrackOptions{}), truth);
  report("png, calibrated weighted centre", e_cal, r);
  EXPECT_EQ(e_cal.detected_visible, e_cal.visible);
  EXPECT_LT(e_cal.rms_px, 0.35);
  EXPECT_LT(e_cal.rms_px, 0.5 * e_mask.rms_px);
}

// The centre's σ is the scatter pixel noise gives it: a ball held still in
// lossless frames, whose only change from frame to frame is the sensor noise,
// scatters by the σ the tracker states, and twice the noise doubles both.
TEST(TrackerTest, CentreSigmaIsTheScatterThePixelNoiseGives) {
  ScratchDir dir;
  double stated[2] = {0, 0}, scatter[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    ClipSpec s;
    s.n_frames = 60;
    s.radius_px = 14;
    s.centre_px = [](double) { return cv::Point2d(320.3, 200.6); };
    s.clutter = false;
    s.noise_sigma = k == 0 ? 2 : 4;
    s.seed = 5;
    const std::string seq = dir / ("still" + std::to_string(k));
    video::testing::write_png_sequence(s, seq);
    const TrackResult r = track(seq, {}, TrackOptions{});
    std::vector<double> x, y, sigma;
    for (const auto& d : r.detections) {
      ASSERT_EQ(d.status, "ok") << d.frame;
      ASSERT_TRUE(d.sigma_px) << "no σ at frame " << d.frame;
      x.push_back(*d.cx_px);
      y.push_back(*d.cy_px);
      sigma.push_back(*d.sigma_px);
    }
    const auto variance = [](const std::vector<double>& v) {
      double m = 0, q = 0;
      for (double a : v) m += a / v.size();
      for (double a : v) q += (a - m) * (a - m) / (v.size() - 1);
      return q;
    };
    double sq = 0;
    for (double a : sigma) sq += a * a / sigma.size();
    stated[k] = std::sqrt(sq);
    scatter[k] = std::sqrt(0.5 * (variance(x) + variance(y)));
    std::printf("[sigma] noise %.0f: stated σ %.4f px, scatter %.4f px (%zu frames)\n",
                s.noise_sigma, stated[k], scatter[k], x.size());
    // 60 frames give the scatter to about ±13 % (1σ, two axes pooled).
    EXPECT_GT(stated[k], 0.65 * scatter[k]);
    EXPECT_LT(stated[k], 1.5 * scatter[k]);
  }
  EXPECT_NEAR(stated[1] / stated[0], 2.0, 0.3);
}

TEST(TrackerTest, OccludedFramesAreFlaggedNeverInvented) {
  ScratchDir dir;
  ClipSpec s = swing();
  const cv::Rect post(395, 150, 40, 210);  // a post the ball swings behind
  s.occluder = post;
  const ClipTruth truth = video::testing::write_mp4(s, dir / "occ.mp4");
  const TrackResult r = track(dir / "occ.mp4");
  const Errors e = compare(r, truth);
  report("occluder", e, r);
  EXPECT_GE(e.detected_visible, e.visible - 1);
  EXPECT_LT(e.rms_px, 0.4);
  int mostly_hidden = 0, partly_ok = 0;
  double partly_max_px = 0;
  for (size_t i = 0; i < truth.hidden.size(); ++i) {
    if (!truth.hidden[i]) continue;
    const auto& d = r.detections[i];
    // More than half the ball behind the post at the frame time.
    const double inside_px =
        std::min(truth.centre_px[i].x - (post.x - 0.5), (post.br().x - 0.5) - truth.centre_px[i].x);
    if (inside_px > 0) {
      ++mostly_hidden;
      EXPECT_NE(d.status, "ok") << "frame " << i;
      EXPECT_FALSE(d.cx_px.has_value()) << "frame " << i;
    } else if (d.status == "ok") {
      // Known limit: a blurred ball with a sliver behind the post can pass.
      ++partly_ok;
      partly_max_px = std::max(partly_max_px, std::hypot(*d.cx_px - truth.centre_px[i].x,
                                                         *d.cy_px - truth.centre_px[i].y));
    }
  }
  std::printf("[occluder] mostly hidden %d, partly hidden but ok %d (max error %.2f px)\n",
              mostly_hidden, partly_ok, partly_max_px);
  EXPECT_GE(mostly_hidden, 3);
  EXPECT_LT(partly_max_px, 2.0);
}

TEST(TrackerTest, PinkDistractorAndOffPinkObjectsAreIgnored) {
  ScratchDir dir;
  ClipSpec s = swing();
  s.pink_distractor = true;                   // a pink bar, same colour as the ball
  s.clutter_area = cv::Rect(0, 0, 640, 200);  // red, orange, violet, skin objects nearer
  s.seed = 5;
  const ClipTruth truth = video::testing::write_mp4(s, dir / "distract.mp4");
  const TrackResult r = track(dir / "distract.mp4");
  const Errors e = compare(r, truth);
  report("distractor", e, r);
  EXPECT_GE(e.detected_visible, e.visible - 1);
  EXPECT_LT(e.max_px, 1.5);  // never on the bar or any object
}

TEST(TrackerTest, AutomaticColourRangeFitsTheBallAndMatchesAGivenRange) {
  ScratchDir dir;
  ClipSpec s = swing();
  s.n_frames = 30;
  s.clutter_area = cv::Rect(0, 0, 640, 200);
  const ClipTruth truth = video::testing::write_mp4(s, dir / "a.mp4");
  const TrackResult automatic = track(dir / "a.mp4");
  EXPECT_EQ(automatic.settings.colour_source, "auto");
  // The ball's hue (hot pink, H about 165) is inside; red (0), orange (15) and
  // violet (130) objects of the clutter are outside.
  const HsvRange& h = automatic.range;
  EXPECT_TRUE(h.contains(cv::Vec3b(165, 150, 230)));
  EXPECT_FALSE(h.contains(cv::Vec3b(0, 200, 200)));
  EXPECT_FALSE(h.contains(cv::Vec3b(15, 255, 255)));
  EXPECT_FALSE(h.contains(cv::Vec3b(130, 180, 200)));
  // A hand-given range (as a manifest would) finds the same centres.
  const TrackResult given = track(dir / "a.mp4", HsvRange{{150, 70, 60}, {179, 255, 255}});
  EXPECT_EQ(given.settings.colour_source, "manifest");
  const Errors ea = compare(automatic, truth), eg = compare(given, truth);
  EXPECT_EQ(ea.detected_visible, ea.visible);
  EXPECT_EQ(eg.detected_visible, eg.visible);
  EXPECT_LT(eg.rms_px, 0.35);
  for (size_t i = 0; i < truth.centre_px.size(); ++i)
    EXPECT_NEAR(*automatic.detections[i].cx_px, *given.detections[i].cx_px, 0.15) << i;
}

// A free swing starts held high (84°): a rounder pink disc hanging straight
// below the pivot must not win over the ball. With the string's length in ball
// radii, the ball is the candidate at the right distance from the pivot; the
// older "near the vertical" rule alone would take the disc.
TEST(TrackerTest, AcquisitionPicksTheBallAtTheStringsLengthNotTheDiscBelowThePivot) {
  ScratchDir dir;
  const cv::Point2d pivot(320, 40);
  const double r_ball = 12, length_radii = 30, angle = 84 * CV_PI / 180;
  const cv::Point2d ball =
      pivot + length_radii * r_ball * cv::Point2d(std::sin(angle), std::cos(angle));
  const cv::Point2d disc = pivot + cv::Point2d(0, 250);
  cv::Mat bgr(480, 720, CV_8UC3, cv::Scalar(170, 175, 180));
  cv::circle(bgr, cv::Point(cvRound(disc.x * 16), cvRound(disc.y * 16)), 20 * 16,
             cv::Scalar(170, 90, 240), cv::FILLED, cv::LINE_AA, 4);
  cv::circle(bgr, cv::Point(cvRound(ball.x * 16), cvRound(ball.y * 16)), cvRound(r_ball * 16),
             cv::Scalar(180, 105, 255), cv::FILLED, cv::LINE_AA, 4);
  const std::string png = dir / "held.png";
  ASSERT_TRUE(cv::imwrite(png, bgr));
  auto source = video::open_frame_source(png);
  video::YuvFrame frame;
  ASSERT_TRUE(source->next(frame));
  TrackerParams p;
  p.pivot_px = pivot;
  const auto vertical_rule = acquire_ball(frame, p.prior, p);
  ASSERT_TRUE(vertical_rule.has_value());
  EXPECT_LT(cv::norm(vertical_rule->ball.centre_px - disc), 3.0) << "the old rule's choice";
  p.length_in_ball_radii = length_radii;
  const auto length_rule = acquire_ball(frame, p.prior, p);
  ASSERT_TRUE(length_rule.has_value());
  EXPECT_LT(cv::norm(length_rule->ball.centre_px - ball), 3.0);
  ASSERT_EQ(length_rule->others_px.size(), 1u);
  EXPECT_LT(cv::norm(length_rule->others_px.front() - disc), 3.0);
}

}  // namespace
}  // namespace windbob::vision
