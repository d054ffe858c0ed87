#include "pipeline/vision/motion_search.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "pipeline/core/median.h"
#include "pipeline/vision/blobs.h"
#include "pipeline/vision/calibration.h"
#include "pipeline/vision/colour.h"
#include "pipeline/vision/temporal_median.h"

namespace windbob::vision {

namespace {

struct Candidate {
  int frame = 0;
  Blob blob;
  double hue_rad = 0;  // direction of its mean chroma offset
};

// The direction of the blob's mean chroma offset (U − 128, V − 128).
double chroma_direction(const Blob& b, const cv::Mat& u, const cv::Mat& v) {
  const cv::Rect box(static_cast<int>(std::lround((b.bbox.x) / b.scale)),
                     static_cast<int>(std::lround((b.bbox.y) / b.scale)), b.filled.cols,
                     b.filled.rows);
  const cv::Scalar mu = cv::mean(u(box), b.filled), mv = cv::mean(v(box), b.filled);
  return std::atan2(mv[0] - 128, mu[0] - 128);
}

double angle_between(double a, double b) { return std::abs(std::remainder(a - b, 2 * CV_PI)); }

}  // namespace

std::optional<SwingingObject> find_swinging_object(const std::vector<video::YuvFrame>& frames,
                                                   const TrackerParams& p) {
  if (frames.size() < 5) return std::nullopt;
  std::vector<cv::Mat> us, vs;
  for (const auto& f : frames) {
    cv::Mat u, v;
    half_chroma(f, u, v);
    us.push_back(u);
    vs.push_back(v);
  }
  const cv::Mat u_scene = temporal_median(us, {}, 1), v_scene = temporal_median(vs, {}, 1);

  // Per frame, the compact components of what differs in chroma from the scene.
  const double r_min = p.min_radius_px, r_max = p.max_radius_fraction * frames.front().height();
  std::vector<Candidate> cands;
  cv::Mat du, dv, d, mask;
  for (size_t k = 0; k < frames.size(); ++k) {
    cv::absdiff(us[k], u_scene, du);
    cv::absdiff(vs[k], v_scene, dv);
    cv::add(du, dv, d);
    cv::compare(d, p.motion_chroma_threshold, mask, cv::CMP_GT);
    for (Blob& b : find_blobs(mask, 0.5 * CV_PI * (r_min / 2) * (r_min / 2), {0, 0}, 2)) {
      if (b.touches_edge || b.solidity < p.motion_min_solidity || b.r_major_px < r_min ||
          b.r_major_px > r_max || b.elongation() > p.motion_max_elongation)
        continue;
      if (p.pivot_px) {
        // Where a bob on this string can be: below the pivot and, with the
        // length known in ball radii, that far from it (r_major is the
        // bob's radius also for a coloured half, and grows with blur).
        const cv::Point2d off = b.centre_px - *p.pivot_px;
        if (off.y <= 0) continue;
        if (p.length_in_ball_radii &&
            std::abs(std::hypot(off.x, off.y) / (*p.length_in_ball_radii * b.r_major_px) - 1) > 0.4)
          continue;
      }
      cands.push_back({static_cast<int>(k), b, chroma_direction(b, us[k], vs[k])});
    }
  }
  if (cands.empty()) return std::nullopt;

  // The object: the candidate whose size and hue recur in the most frames.
  const auto alike = [](const Candidate& a, const Candidate& b) {
    return std::abs(std::log(a.blob.r_major_px / b.blob.r_major_px)) < 0.3 &&
           angle_between(a.hue_rad, b.hue_rad) < 20 * CV_PI / 180;
  };
  size_t best = 0;
  int best_support = -1;
  for (size_t i = 0; i < cands.size(); ++i) {
    std::vector<char> seen(frames.size(), 0);
    for (const auto& c : cands)
      if (alike(cands[i], c)) seen[static_cast<size_t>(c.frame)] = 1;
    const int support = static_cast<int>(std::count(seen.begin(), seen.end(), 1));
    if (support > best_support ||
        (support == best_support && cands[i].blob.elongation() < cands[best].blob.elongation())) {
      best = i;
      best_support = support;
    }
  }
  const int need = std::max(3, static_cast<int>(frames.size()) / 5);
  if (best_support < need) return std::nullopt;

  // One member per frame: the one most like the chosen candidate in size.
  std::vector<const Candidate*> member(frames.size(), nullptr);
  for (const auto& c : cands) {
    if (!alike(cands[best], c)) continue;
    const Candidate*& m = member[static_cast<size_t>(c.frame)];
    const auto size_gap = [&](const Candidate* x) {
      return std::abs(std::log(x->blob.r_major_px / cands[best].blob.r_major_px));
    };
    if (!m || size_gap(&c) < size_gap(m)) m = &c;
  }
  SwingingObject out;
  out.centres_px.resize(frames.size());
  std::vector<const Candidate*> by_sharpness;
  for (size_t k = 0; k < frames.size(); ++k) {
    if (!member[k]) continue;
    out.centres_px[k] = member[k]->blob.centre_px;
    by_sharpness.push_back(member[k]);
  }
  out.n_seen = static_cast<int>(by_sharpness.size());
  // Sharpest first (least elongated: near the turning points): its shape and
  // colour are the bob's own, not its blur's.
  std::sort(by_sharpness.begin(), by_sharpness.end(), [](const Candidate* a, const Candidate* b) {
    return a->blob.elongation() < b->blob.elongation();
  });
  const size_t n_sharp = std::max<size_t>(1, by_sharpness.size() / 4);
  std::vector<double> radii, elong;
  for (size_t i = 0; i < n_sharp; ++i) {
    radii.push_back(by_sharpness[i]->blob.r_area_px());
    elong.push_back(by_sharpness[i]->blob.elongation());
  }
  out.radius_px = median(radii);
  out.elongation = median(elong);
  out.round = out.elongation < p.motion_round_elongation;
  out.sharpest = by_sharpness.front()->frame;

  // Its colour: the interior of the sharper half of its appearances.
  std::vector<cv::Vec3b> pixels;
  static const cv::Mat k3 = cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3});
  cv::Mat bgr, hsv, inner;
  for (size_t i = 0; i < std::max<size_t>(1, by_sharpness.size() / 2); ++i) {
    const Candidate& c = *by_sharpness[i];
    yuv_frame_to_bgr_half(frames[static_cast<size_t>(c.frame)], bgr);
    const cv::Rect box(static_cast<int>(std::lround(c.blob.bbox.x / c.blob.scale)),
                       static_cast<int>(std::lround(c.blob.bbox.y / c.blob.scale)),
                       c.blob.filled.cols, c.blob.filled.rows);
    cv::cvtColor(bgr(box), hsv, cv::COLOR_BGR2HSV);
    cv::erode(c.blob.filled, inner, k3);
    for (int y = 0; y < hsv.rows; ++y)
      for (int x = 0; x < hsv.cols; ++x)
        if (inner.at<uchar>(y, x)) pixels.push_back(hsv.at<cv::Vec3b>(y, x));
  }
  const auto fit = fit_hsv_range(pixels);
  if (!fit) return std::nullopt;
  out.range = fit->range;
  out.n_pixels = fit->n_pixels;
  return out;
}

}  // namespace windbob::vision
