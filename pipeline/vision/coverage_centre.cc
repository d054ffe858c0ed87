#include "pipeline/vision/coverage_centre.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace windbob::vision {

Blob coverage_centre(const Blob& b, const cv::Rect& roi, const video::YuvFrame& frame, double speed,
                     const RoiChroma& roi_chroma, const ChromaModel& chroma,
                     const TrackerParams& params) {
  const cv::Mat &alpha = roi_chroma.alpha, &raw_alpha = roi_chroma.raw_alpha,
                &mask = roi_chroma.mask;
  // Subpixel: moments of each pixel's estimated coverage by the ball over the
  // blob and a band around it (glare holes count as covered). The coverage
  // model (below) uses luma and chroma together, so neither the ball's shading
  // nor motion blur biases it, as they bias any threshold. A blurred ball's
  // faint tails reach further: the band grows with the speed.
  static const cv::Mat k5 = cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5});
  const double band_px = 2 + std::min(40.0, 0.6 * speed);
  cv::Mat filled = cv::Mat::zeros(roi.size(), CV_8UC1);
  const cv::Rect at(b.bbox.x - roi.x, b.bbox.y - roi.y, b.filled.cols, b.filled.rows);
  b.filled.copyTo(filled(at));
  // Distance from the blob (linear time, whatever the band's width).
  cv::Mat dist;
  cv::distanceTransform(~filled, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::Mat interior, band = dist <= band_px, outer = dist <= band_px + 3;
  cv::erode(filled, interior, k5);  // for the fallback's reference alpha
  cv::Mat luma;
  frame.y(roi).convertTo(luma, CV_32F, 1, -black_luma(frame));
  // The background under the ball — its luma B and its own alpha a_B (a
  // coloured background object projects onto the ball's chroma too) — as planes
  // fitted to a ring around the band (a gradient left as a constant would pull
  // the centre towards one side). With alpha = c s + (1 - c) a_B and
  // luma = k c s + (1 - c) B: c = 1 - (luma - k alpha) / (B - k a_B).
  struct RingSample {
    int x, y;
    double luma, alpha;
  };
  std::vector<RingSample> ring;
  const cv::Mat ring_mask = outer & ~band;
  for (int y = 0; y < ring_mask.rows; ++y) {
    const uchar* rp = ring_mask.ptr<uchar>(y);
    const float* lp = luma.ptr<float>(y);
    const float* ap = raw_alpha.ptr<float>(y);
    for (int x = 0; x < ring_mask.cols; ++x)
      if (rp[x]) ring.push_back({x, y, lp[x], ap[x]});
  }
  const int n_ring = static_cast<int>(ring.size());
  cv::Matx33d ata = cv::Matx33d::zeros();
  cv::Vec3d atb_luma(0, 0, 0), atb_alpha(0, 0, 0);
  for (const RingSample& s : ring) {
    const cv::Vec3d row(1, s.x, s.y);
    ata += row * row.t();
    atb_luma += row * s.luma;
    atb_alpha += row * s.alpha;
  }
  cv::Vec3d pl(0, 0, 0), pa(0, 0, 0);
  const double k = chroma.luma_per_alpha;
  bool model_ok = k > 0 && n_ring > 20 && cv::solve(ata, atb_luma, pl, cv::DECOMP_CHOLESKY) &&
                  cv::solve(ata, atb_alpha, pa, cv::DECOMP_CHOLESKY);
  if (model_ok) {
    // A cluttered ring (other objects next to the ball) breaks the planes: then
    // the filled mask's own centroid is the safer estimate.
    double sq_l = 0, sq_a = 0;
    for (const RingSample& s : ring) {
      const double dl = s.luma - (pl[0] + pl[1] * s.x + pl[2] * s.y);
      const double da = s.alpha - (pa[0] + pa[1] * s.x + pa[2] * s.y);
      sq_l += dl * dl;
      sq_a += da * da;
    }
    if (std::sqrt(sq_l / n_ring) > params.max_background_luma_rms ||
        std::sqrt(sq_a / n_ring) > params.max_background_alpha_rms)
      return b;
  }
  cv::Mat w;
  if (model_ok) {
    cv::Mat den(roi.size(), CV_32F);
    double den_min = 1e9;
    for (int y = 0; y < den.rows; ++y) {
      float* dp = den.ptr<float>(y);
      for (int x = 0; x < den.cols; ++x) {
        dp[x] =
            static_cast<float>(pl[0] + pl[1] * x + pl[2] * y - k * (pa[0] + pa[1] * x + pa[2] * y));
        den_min = std::min(den_min, static_cast<double>(dp[x]));
      }
    }
    // A background the ball barely stands out from: fall back to alpha alone.
    model_ok = den_min > 15;
    if (model_ok) w = 1.0 - (luma - raw_alpha * k) / den;
  }
  if (!model_ok) {
    const double a_ref = std::max(chroma.alpha_threshold, cv::mean(alpha, interior & mask)[0]);
    w = alpha * (1.0 / a_ref);
  }
  // No clamping to [0, 1]: noise and a background gradient then cancel across
  // the band instead of piling up on one side.
  cv::min(w, 1.5, w);
  cv::max(w, -0.5, w);
  w.setTo(0, ~band);
  w.setTo(1, filled & ~mask);  // glare holes: covered by the ball
  const cv::Moments m = cv::moments(w, false);
  Blob out = b;
  if (m.m00 > 0) {
    const cv::Point2d c(roi.x + m.m10 / m.m00, roi.y + m.m01 / m.m00);
    // The refinement moves the centre by a fraction of a pixel (more when the
    // blur has biased the mask), never by much.
    if (distance_px(c, b.centre_px) <= std::max(1.5, 0.1 * b.r_minor_px) + 0.06 * speed) {
      out.centre_px = c;
      if (model_ok) {
        out.area_px = m.m00;
        out.coverage_area = true;
      }
    }
  }
  return out;
}

}  // namespace windbob::vision
