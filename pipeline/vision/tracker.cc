#include "pipeline/vision/tracker.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "pipeline/core/median.h"

namespace windbob::vision {

namespace {

double distance(cv::Point2d a, cv::Point2d b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Calls f(x, y) for each pixel of the ring (band, band + ring] px from the mask.
template <class F>
void for_each_ring_pixel(const cv::Mat& dist, double band, double ring, F&& f) {
  for (int y = 0; y < dist.rows; ++y) {
    const float* dp = dist.ptr<float>(y);
    for (int x = 0; x < dist.cols; ++x)
      if (dp[x] > band && dp[x] <= band + ring) f(x, y);
  }
}

// The ring's luma and alpha about a background model (predict(x, y) → their
// values there): RMS of the residuals within the limits; with res_l and res_a,
// every residual's size too (for the limits of a second pass).
struct RingResiduals {
  double rms_l = 0, rms_a = 0;
};
template <class Predict>
RingResiduals ring_residuals(const cv::Mat& dist, double band, double ring, const cv::Mat& luma,
                             const cv::Mat& alpha, Predict&& predict, double lim_l, double lim_a,
                             std::vector<float>* res_l = nullptr,
                             std::vector<float>* res_a = nullptr) {
  double sq_l = 0, sq_a = 0;
  int k = 0;
  if (res_l) res_l->clear();
  if (res_a) res_a->clear();
  for_each_ring_pixel(dist, band, ring, [&](int x, int y) {
    const cv::Vec2d p = predict(x, y);
    const double dl = luma.at<float>(y, x) - p[0], da = alpha.at<float>(y, x) - p[1];
    if (res_l) res_l->push_back(static_cast<float>(std::abs(dl)));
    if (res_a) res_a->push_back(static_cast<float>(std::abs(da)));
    if (std::abs(dl) > lim_l || std::abs(da) > lim_a) return;
    sq_l += dl * dl;
    sq_a += da * da;
    ++k;
  });
  return {std::sqrt(sq_l / std::max(1, k)), std::sqrt(sq_a / std::max(1, k))};
}

// Robust spread of residuals: 1.4826 × their median absolute value (reorders v).
double mad(std::vector<float>& v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return 1.4826 * v[v.size() / 2];
}

double max_radius(const TrackerParams& p, const video::YuvFrame& f) {
  return p.max_radius_fraction * f.height();
}

// Mean hue of a blob's pixels, circular (0..180), from the half-res HSV image.
double blob_hue(const cv::Mat& hsv_half, const Blob& b, cv::Point2d offset) {
  double sx = 0, sy = 0;
  const cv::Rect box(static_cast<int>((b.bbox.x - offset.x) / b.scale),
                     static_cast<int>((b.bbox.y - offset.y) / b.scale), b.filled.cols,
                     b.filled.rows);
  for (int y = 0; y < b.filled.rows; ++y)
    for (int x = 0; x < b.filled.cols; ++x) {
      if (!b.filled.at<uchar>(y, x)) continue;
      const int hy = box.y + y, hx = box.x + x;
      if (hy < 0 || hx < 0 || hy >= hsv_half.rows || hx >= hsv_half.cols) continue;
      const double h = hsv_half.at<cv::Vec3b>(hy, hx)[0] * CV_PI / 90;
      sx += std::cos(h);
      sy += std::sin(h);
    }
  double h = std::atan2(sy, sx) * 90 / CV_PI;
  return h < 0 ? h + 180 : h;
}

// RMS deviation of the outline from a circle about the blob's centre (a chord
// cut by an occluder shows up here long before it shows in the area).
double radial_spread_px(const Blob& b) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(b.filled.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return 1e9;
  const auto& c =
      *std::max_element(contours.begin(), contours.end(),
                        [](const auto& a, const auto& z) { return a.size() < z.size(); });
  std::vector<double> d;
  for (const auto& p : c)
    d.push_back(std::hypot(b.bbox.x + p.x * b.scale - b.centre_px.x,
                           b.bbox.y + p.y * b.scale - b.centre_px.y));
  double mean = 0, sq = 0;
  for (double v : d) mean += v;
  mean /= d.size();
  for (double v : d) sq += (v - mean) * (v - mean);
  return std::sqrt(sq / d.size());
}

// How far a blob is from central symmetry: the fraction of its area that does
// not overlap its own copy turned 180° about the centroid. A ball, blurred or
// not, is symmetric (disc, stadium); one partly hidden is not, and then its
// centroid is not its centre.
double asymmetry(const Blob& b) {
  const int pad = 3;
  cv::Mat m;
  cv::copyMakeBorder(b.filled, m, pad, pad, pad, pad, cv::BORDER_CONSTANT, cv::Scalar(0));
  const double cx = (b.centre_px.x - b.bbox.x - (b.scale - 1) / 2) / b.scale + pad;
  const double cy = (b.centre_px.y - b.bbox.y - (b.scale - 1) / 2) / b.scale + pad;
  // p -> 2c - p.
  const cv::Matx23d turn(-1, 0, 2 * cx, 0, -1, 2 * cy);
  cv::Mat turned;
  cv::warpAffine(m, turned, turn, m.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat a = m > 127, t = turned > 127;
  const double area = cv::countNonZero(a);
  return area > 0 ? cv::countNonZero(a ^ t) / (2 * area) : 1;
}

}  // namespace

std::optional<Acquisition> acquire_ball(const video::YuvFrame& frame, const HsvRange& range,
                                        const TrackerParams& p) {
  cv::Mat bgr, hsv, mask;
  yuv_frame_to_bgr_half(frame, bgr);
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  hsv_mask(hsv, range, mask);
  const double r_min = p.min_radius_px, r_max = max_radius(p, frame);
  const auto blobs = find_blobs(mask, 0.5 * CV_PI * (r_min / 2) * (r_min / 2), {0, 0}, 2);
  std::optional<Acquisition> best;
  double best_score = -1e9;
  std::vector<cv::Point2d> round;
  for (const Blob& b : blobs) {
    if (b.r_minor_px < r_min || b.r_major_px > r_max || b.solidity < p.min_solidity ||
        b.elongation() > 1.3 || b.touches_edge)
      continue;
    const auto c = hough_circle(b, 0.75 * b.r_minor_px, 1.25 * b.r_major_px + 1);
    if (!c || distance({(*c)[0], (*c)[1]}, b.centre_px) > std::max(2.0, 0.2 * b.r_minor_px))
      continue;
    round.push_back(b.centre_px);
    double dh = std::abs(blob_hue(hsv, b, {0, 0}) - p.prior_hue);
    dh = std::min(dh, 180 - dh);
    // Round (area of the circle through the major axis), close to pink, and
    // where a ball on this string can be when the pivot is known: below it, at
    // the string's length (in the blob's own radii, so no scale is needed), or
    // else near the vertical.
    double score = b.area_px / (CV_PI * b.r_major_px * b.r_major_px) - dh / 30;
    if (p.pivot_px) {
      const cv::Point2d d = b.centre_px - *p.pivot_px;
      if (d.y <= 0)
        score -= 10;
      else if (p.length_in_ball_radii)
        score -=
            10 * std::abs(std::hypot(d.x, d.y) / (*p.length_in_ball_radii * b.r_area_px()) - 1);
      else
        score -= 5 * std::abs(std::atan2(d.x, d.y));
    }
    if (score > best_score) {
      best_score = score;
      best = Acquisition{b, {}};
    }
  }
  if (best)
    for (const auto& c : round)
      if (distance(c, best->ball.centre_px) > 1) best->others_px.push_back(c);
  return best;
}

std::optional<cv::Point2d> luma_circle_centre(const video::YuvFrame& frame, cv::Point2d c0,
                                              double r, double* radius_px) {
  const cv::Mat& Y = frame.y;
  const auto sample = [&](cv::Point2d p) {
    const int x0 = static_cast<int>(std::floor(p.x)), y0 = static_cast<int>(std::floor(p.y));
    if (x0 < 0 || y0 < 0 || x0 + 1 >= Y.cols || y0 + 1 >= Y.rows) return std::nan("");
    const double fx = p.x - x0, fy = p.y - y0;
    const uchar* a = Y.ptr<uchar>(y0);
    const uchar* b = Y.ptr<uchar>(y0 + 1);
    return (1 - fy) * ((1 - fx) * a[x0] + fx * a[x0 + 1]) +
           fy * ((1 - fx) * b[x0] + fx * b[x0 + 1]);
  };
  // Levels a little inside and outside the edge; the edge is searched between.
  const double a = std::clamp(0.15 * r, 1.0, 3.0), step = 0.25;
  const int n = std::max(24, static_cast<int>(2 * CV_PI * r / 1.5));
  std::vector<cv::Point2d> pts;
  for (int k = 0; k < n; ++k) {
    const double phi = 2 * CV_PI * k / n;
    const cv::Point2d d(std::cos(phi), std::sin(phi));
    double in = 0, out = 0;
    for (int i = 0; i < 3; ++i) {
      in += sample(c0 + d * (r - 2 * a + 0.5 * a * i)) / 3;
      out += sample(c0 + d * (r + a + 0.5 * a * i)) / 3;
    }
    if (!(std::abs(out - in) >= 12)) continue;  // no edge (or NaN: outside the image)
    const double level = (in + out) / 2;
    double rho = r - a, prev = sample(c0 + d * rho) - level;
    for (double q = rho + step; q <= r + a + 1e-9; q += step) {
      const double v = sample(c0 + d * q) - level;
      if ((prev < 0) != (v < 0)) {
        pts.push_back(c0 + d * (q - step + step * prev / (prev - v)));
        break;
      }
      prev = v;
    }
  }
  if (static_cast<int>(pts.size()) < n / 2) return std::nullopt;
  // Least-squares circle (Gauss-Newton on |p - c| - R), outliers out after a few steps.
  cv::Point2d c = c0;
  double R = r;
  std::vector<char> use(pts.size(), 1);
  for (int it = 0; it < 10; ++it) {
    if (it == 4 || it == 7) {
      double sq = 0;
      int m = 0;
      for (size_t i = 0; i < pts.size(); ++i)
        if (use[i]) {
          const double e = distance(pts[i], c) - R;
          sq += e * e;
          ++m;
        }
      const double lim = std::max(0.3, 3 * std::sqrt(sq / std::max(1, m)));
      for (size_t i = 0; i < pts.size(); ++i) use[i] = std::abs(distance(pts[i], c) - R) <= lim;
    }
    cv::Matx33d jtj = cv::Matx33d::zeros();
    cv::Vec3d jte(0, 0, 0);
    int m = 0;
    for (size_t i = 0; i < pts.size(); ++i) {
      if (!use[i]) continue;
      const double dist = std::max(1e-6, distance(pts[i], c));
      const cv::Vec3d j(-(pts[i].x - c.x) / dist, -(pts[i].y - c.y) / dist, -1);
      jtj += j * j.t();
      jte += j * (dist - R);
      ++m;
    }
    if (m < n / 2) return std::nullopt;
    cv::Vec3d delta;
    if (!cv::solve(jtj, -jte, delta, cv::DECOMP_CHOLESKY)) return std::nullopt;
    c += cv::Point2d(delta[0], delta[1]);
    R += delta[2];
  }
  if (distance(c, c0) > 0.3 * r + 2 || std::abs(R - r) > 0.3 * r + 2) return std::nullopt;
  if (radius_px) *radius_px = R;
  return c;
}

BallTracker::BallTracker(const HsvRange& range, const ChromaModel& chroma,
                         const TrackerParams& params)
    : range_(range), chroma_(chroma), params_(params) {}

void BallTracker::seed(std::int64_t frame, cv::Point2d centre, double radius,
                       std::vector<cv::Point2d> distractors) {
  history_ = {{frame - 1, centre}};
  radius_px_ = radius;
  distractors_ = std::move(distractors);
  missed_ = 0;
}

std::optional<cv::Point2d> BallTracker::predict(std::int64_t frame, double* speed) const {
  *speed = 0;
  if (history_.empty()) return std::nullopt;
  const size_t n = history_.size();
  const Seen& a = history_[n - 1];
  if (n == 1 || frame - history_[n - 2].frame > 6) return a.centre;
  const Seen& b = history_[n - 2];
  *speed = distance(a.centre, b.centre) / static_cast<double>(a.frame - b.frame);
  const double t = static_cast<double>(frame);
  if (n >= 3 && b.frame - history_[n - 3].frame <= 6) {
    // Quadratic through the last three (Lagrange): the pendulum accelerates.
    const Seen& c = history_[n - 3];
    const double ta = a.frame, tb = b.frame, tc = c.frame;
    const double la = (t - tb) * (t - tc) / ((ta - tb) * (ta - tc));
    const double lb = (t - ta) * (t - tc) / ((tb - ta) * (tb - tc));
    const double lc = (t - ta) * (t - tb) / ((tc - ta) * (tc - tb));
    return a.centre * la + b.centre * lb + c.centre * lc;
  }
  const double k = (t - a.frame) / static_cast<double>(a.frame - b.frame);
  return a.centre + (a.centre - b.centre) * k;
}

bool BallTracker::near_distractor(cv::Point2d p) const {
  for (const auto& d : distractors_)
    if (distance(p, d) < std::max(3.0, 0.5 * radius_px_)) return true;
  return false;
}

BallTracker::Found BallTracker::judge(const Blob& b, const video::YuvFrame& frame,
                                      double speed) const {
  Found f;
  f.blob = b;
  const double r = radius_px_ > 0 ? radius_px_ : b.r_minor_px;
  const cv::Rect image(0, 0, frame.width(), frame.height());
  // Part of the ball outside the image: its centroid is not the centre.
  if (b.bbox.x <= 0 || b.bbox.y <= 0 || b.bbox.br().x >= image.width ||
      b.bbox.br().y >= image.height) {
    f.kind = Found::kPartial;
    return f;
  }
  if (b.solidity < (speed > 0.5 * r ? 0.75 : params_.min_solidity)) {
    f.kind = Found::kRejected;
    return f;
  }
  const double full_area = CV_PI * r * r;
  // A small ball's measured radius is noisier (whole pixels at its edge).
  const double tol = std::max(params_.radius_tolerance, 1.0 / r);
  // Blur stretches the ball by at most the distance travelled in a frame.
  const double max_area = full_area + 2 * r * (1.5 * last_speed_ + 2 * r);
  if (b.area_px > max_area || b.r_minor_px > r * (1 + 2 * tol)) {
    f.kind = Found::kRejected;  // merged with something ball-coloured
    return f;
  }
  // Motion blur spreads the ball thin: its strongly covered core shrinks.
  // (Then the total coverage, checked after refinement, decides.)
  const bool blurred = b.elongation() >= params_.blur_elongation || speed > 0.5 * r;
  const double min_area = blurred ? 0.3 : params_.min_area_fraction;
  const double min_r = blurred ? 0.5 : 1 - tol;
  if (b.area_px < min_area * full_area || b.r_minor_px < min_r * r ||
      b.r_minor_px > (1 + (blurred ? 2 : 1) * tol) * r) {
    f.kind = Found::kPartial;
    return f;
  }
  if (!blurred && asymmetry(b) > params_.max_asymmetry) {
    f.kind = Found::kPartial;
    return f;
  }
  // (Less than blur_elongation of blur still makes the outline an ellipse,
  // whose radial spread is about 0.35 of its axes' difference.)
  if (!blurred && radial_spread_px(b) > std::max(0.6, params_.max_radial_spread_radii * r) +
                                            0.35 * (b.r_major_px - b.r_minor_px)) {
    f.kind = Found::kPartial;  // the outline is not a circle: partly hidden
    return f;
  }
  f.kind = Found::kBall;
  return f;
}

BallTracker::Found BallTracker::search_roi(const video::YuvFrame& frame, cv::Rect roi,
                                           cv::Point2d predicted, bool may_grow) {
  const cv::Rect image(0, 0, frame.width(), frame.height());
  roi &= image;
  Found none;
  if (roi.width < 3 || roi.height < 3) return none;
  chroma_alpha(frame, roi, chroma_, alpha_, mask_, params_.siting, &raw_alpha_);
  // A background with some of the ball's chroma (brown, purple) would widen
  // the mask on its side.
  if (params_.static_background)
    background_.unmix(roi, chroma_.alpha_threshold, raw_alpha_, alpha_, mask_);
  const double r = radius_px_ > 0 ? radius_px_ : params_.min_radius_px;
  auto blobs = find_blobs(mask_, 0.25 * CV_PI * r * r,
                          {static_cast<double>(roi.x), static_cast<double>(roi.y)}, 1);
  const Blob* best = nullptr;
  for (const Blob& b : blobs) {
    if (near_distractor(b.centre_px)) continue;
    if (!best || distance(b.centre_px, predicted) < distance(best->centre_px, predicted)) best = &b;
  }
  if (!best) return none;
  // Cut by the region's edge (not the image's): look again with room around it.
  const bool at_roi_edge = best->touches_edge;
  if (at_roi_edge && may_grow) {
    const int m = static_cast<int>(std::ceil(2 * r)) + 4;
    const cv::Rect grown(best->bbox.x - m, best->bbox.y - m, best->bbox.width + 2 * m,
                         best->bbox.height + 2 * m);
    return search_roi(frame, grown | roi, best->centre_px, false);
  }
  // How fast the ball moves: from the track, or from this blob's jump (a
  // release from rest has no track speed yet).
  double speed = last_speed_;
  if (!history_.empty())
    speed = std::max(speed, distance(best->centre_px, history_.back().centre) /
                                std::max<std::int64_t>(1, frame.index - history_.back().frame));
  Found f = judge(*best, frame, speed);
  if (f.kind == Found::kBall) calibrate_in_flight(frame, *best, speed);
  if (f.kind == Found::kBall && !params_.coverage_weighted_centre && calibrated_) {
    // Coverage (luma and chroma) where the background is smooth, else chroma
    // alone where its chroma is, else the mask's centroid.
    // An unblurred ball covers its mask's interior whole: only its rim needs
    // the coverage model (which glare and shading strain, the more so on a dark
    // background); each way has its own offset.
    const int rim = speed <= params_.rim_only_max_speed_radii * r ? 1 : 0;
    std::optional<cv::Point2d> c;
    ring_disturbed_ = false;
    if (centre_bias_[rim])
      if (const auto wc = weighted_centre(frame, *best, speed, false, rim))
        c = *wc - *centre_bias_[rim];
    if (!c && alpha_bias_[rim])
      if (const auto wc = weighted_centre(frame, *best, speed, true, rim))
        c = *wc - *alpha_bias_[rim];
    if (c) {
      // It moves the mask's centroid by what shading x blur biased it, no more.
      if (distance(*c, best->centre_px) <= std::max(1.0, 0.04 * r) + 0.03 * speed) {
        f.blob.centre_px = *c;
        ++weighted_frames_;
      } else {
        ++weighted_disagreed_;
      }
    } else {
      ++weighted_failed_;
    }
    if (ring_disturbed_) f.kind = Found::kPartial;
  }
  if (f.kind == Found::kBall && params_.coverage_weighted_centre) {
    f.blob = refine(*best, roi, frame, speed);
    // Motion blur spreads the ball's coverage but keeps its total: less than
    // π r² means part of it is hidden, more that something else joined it.
    if (f.blob.coverage_area && radius_px_ > 0) {
      const double full = CV_PI * radius_px_ * radius_px_;
      if (f.blob.area_px < params_.min_coverage_fraction * full) f.kind = Found::kPartial;
      if (f.blob.area_px > (2 - params_.min_coverage_fraction) * full) f.kind = Found::kRejected;
    } else if (asymmetry(*best) > params_.max_asymmetry) {
      f.kind = Found::kPartial;  // no coverage model here: the mask's shape must do
    }
  }
  return f;
}

Blob BallTracker::refine(const Blob& b, const cv::Rect& roi, const video::YuvFrame& frame,
                         double speed) const {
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
    const float* ap = raw_alpha_.ptr<float>(y);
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
  const double k = chroma_.luma_per_alpha;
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
    if (std::sqrt(sq_l / n_ring) > params_.max_background_luma_rms ||
        std::sqrt(sq_a / n_ring) > params_.max_background_alpha_rms)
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
    if (model_ok) w = 1.0 - (luma - raw_alpha_ * k) / den;
  }
  if (!model_ok) {
    const double a_ref = std::max(chroma_.alpha_threshold, cv::mean(alpha_, interior & mask_)[0]);
    w = alpha_ * (1.0 / a_ref);
  }
  // No clamping to [0, 1]: noise and a background gradient then cancel across
  // the band instead of piling up on one side.
  cv::min(w, 1.5, w);
  cv::max(w, -0.5, w);
  w.setTo(0, ~band);
  w.setTo(1, filled & ~mask_);  // glare holes: covered by the ball
  const cv::Moments m = cv::moments(w, false);
  Blob out = b;
  if (m.m00 > 0) {
    const cv::Point2d c(roi.x + m.m10 / m.m00, roi.y + m.m01 / m.m00);
    // The refinement moves the centre by a fraction of a pixel (more when the
    // blur has biased the mask), never by much.
    if (distance(c, b.centre_px) <= std::max(1.5, 0.1 * b.r_minor_px) + 0.06 * speed) {
      out.centre_px = c;
      if (model_ok) {
        out.area_px = m.m00;
        out.coverage_area = true;
      }
    }
  }
  return out;
}

bool BallTracker::background_planes(const cv::Rect& outer, double band, double ring,
                                    const cv::Mat& A, bool chroma_only) {
  // Background luma and chroma coverage: planes fitted to the ring, twice (the
  // second time without what the first fit leaves far off: an edge in the
  // background, the string).
  cv::Vec3d pl(0, 0, 0), pa(0, 0, 0);
  const auto planes = [&](int x, int y) {
    return cv::Vec2d(pl[0] + pl[1] * x + pl[2] * y, pa[0] + pa[1] * x + pa[2] * y);
  };
  double lim_l = 1e9, lim_a = 1e9;
  for (int pass = 0; pass < 2; ++pass) {
    cv::Matx33d ata = cv::Matx33d::zeros();
    cv::Vec3d bl(0, 0, 0), ba(0, 0, 0);
    int n = 0, n_ring = 0;
    for_each_ring_pixel(w_dist_, band, ring, [&](int x, int y) {
      ++n_ring;
      const float l = w_luma_.at<float>(y, x), a = A.at<float>(y, x);
      const cv::Vec2d p = planes(x, y);
      if (std::abs(l - p[0]) > lim_l || std::abs(a - p[1]) > lim_a) return;
      const cv::Vec3d v(1, x, y);
      ata += v * v.t();
      bl += v * static_cast<double>(l);
      ba += v * static_cast<double>(a);
      ++n;
    });
    if (n < 20 || !cv::solve(ata, bl, pl, cv::DECOMP_CHOLESKY) ||
        !cv::solve(ata, ba, pa, cv::DECOMP_CHOLESKY))
      return false;
    const RingResiduals res =
        ring_residuals(w_dist_, band, ring, w_luma_, A, planes, lim_l, lim_a,
                       pass == 0 ? &res_l_ : nullptr, pass == 0 ? &res_a_ : nullptr);
    if (pass == 1) {
      // Cluttered: the planes say nothing about what is under the ball.
      if (n < 0.8 * n_ring || (!chroma_only && res.rms_l > params_.max_background_luma_rms) ||
          res.rms_a > params_.max_background_alpha_rms)
        return false;
    } else {
      // Outliers by the median absolute residual (an rms is dragged by them).
      lim_l = chroma_only ? 1e9 : std::max(6.0, 3 * mad(res_l_));
      lim_a = std::max(0.05, 3 * mad(res_a_));
    }
  }
  w_bl_.create(outer.size(), CV_32F);
  w_ba_.create(outer.size(), CV_32F);
  for (int y = 0; y < outer.height; ++y) {
    float* lp = w_bl_.ptr<float>(y);
    float* ap = w_ba_.ptr<float>(y);
    for (int x = 0; x < outer.width; ++x) {
      const cv::Vec2d p = planes(x, y);
      lp[x] = static_cast<float>(p[0]);
      ap[x] = static_cast<float>(p[1]);
    }
  }
  return true;
}

bool BallTracker::static_background_under(const cv::Rect& outer, double band, double ring,
                                          const cv::Mat& A) {
  if (!params_.static_background || !background_.known(outer)) return false;
  background_.at(outer, w_bl_, w_ba_, w_bp_);
  // One gain for the frame's lighting (flicker scales luma above black and the
  // chroma offsets alike), fitted to the ring twice like the planes; then the
  // ring must match the still frames' scene (else something moved in: a
  // shadow, an occluder).
  double g = 1, lim_l = 1e9, lim_a = 1e9;
  const auto scene = [&](int x, int y) {
    return cv::Vec2d(g * w_bl_.at<float>(y, x), g * w_ba_.at<float>(y, x));
  };
  for (int pass = 0; pass < 2; ++pass) {
    double s_lb = 0, s_bb = 0;
    int n = 0, n_ring = 0, n_benign = 0;
    for_each_ring_pixel(w_dist_, band, ring, [&](int x, int y) {
      ++n_ring;
      const double l = w_luma_.at<float>(y, x), b = w_bl_.at<float>(y, x);
      const cv::Vec2d p = scene(x, y);
      const double dl = l - p[0], da = A.at<float>(y, x) - p[1];
      if (std::abs(dl) > lim_l || std::abs(da) > lim_a) {
        // Unlike the scene, but not something else beside the ball: a mix of
        // ball and scene (its blur's tail, the codec's chroma bleeding past
        // the mask), with the luma of that mix at the coverage c its chroma
        // gives and no other hue — a hand's skin has neither; or the scene
        // darker with its chroma unchanged (the ball's shadow on the wall).
        const double dperp = w_perp_.at<float>(y, x) - g * w_bp_.at<float>(y, x);
        const double c = da / std::max(0.3, 1 - p[1]);
        const double mix_luma = p[0] - c * (p[0] - chroma_.luma_per_alpha);
        const bool ball_spill = chroma_.luma_per_alpha > 0 && c > 0 && c <= 1 &&
                                std::abs(l - mix_luma) <= lim_l &&
                                std::abs(dperp) <= chroma_.perp_tolerance;
        const bool shadow =
            std::abs(da) <= lim_a && dl < 0 && l > 0.4 * p[0] && std::abs(dperp) <= 3;
        n_benign += ball_spill || shadow;
        return;
      }
      s_lb += l * b;
      s_bb += b * b;
      ++n;
    });
    if (pass == 1 && n + n_benign < 0.8 * n_ring) {
      // A fifth of the ring unlike the still scene: something is beside the
      // ball that was not there (a hand), and may hide part of it.
      ring_disturbed_ = true;
      return false;
    }
    if (n < 20 || !(s_bb > 0)) return false;
    g = s_lb / s_bb;
    const RingResiduals res =
        ring_residuals(w_dist_, band, ring, w_luma_, A, scene, lim_l, lim_a,
                       pass == 0 ? &res_l_ : nullptr, pass == 0 ? &res_a_ : nullptr);
    if (pass == 1) {
      if (res.rms_l > params_.max_background_luma_rms ||
          res.rms_a > params_.max_background_alpha_rms) {
        ring_disturbed_ = true;  // (most of the ring, even, unlike the still scene)
        return false;
      }
    } else {
      lim_l = std::max(6.0, 3 * mad(res_l_));
      lim_a = std::max(0.05, 3 * mad(res_a_));
    }
  }
  w_bl_ *= g;
  w_ba_ *= g;
  w_bp_ *= g;
  ++static_background_frames_;
  return true;
}

std::optional<cv::Point2d> BallTracker::weighted_centre(const video::YuvFrame& frame, const Blob& b,
                                                        double speed, bool chroma_only,
                                                        bool rim_only) {
  const double r = radius_px_ > 0 ? radius_px_ : b.r_minor_px;
  // A band around the mask: the mask's threshold cuts a blurred ball's faint
  // ends, so the band reaches past them; a ring around it for the background.
  const double band = 1.5 + 0.05 * r + std::min(1.5 * r, 0.3 * speed);
  const double ring = std::max(2.0, 0.15 * r);
  const int m = static_cast<int>(std::ceil(band + ring)) + 1;
  const cv::Rect outer(b.bbox.x - m, b.bbox.y - m, b.bbox.width + 2 * m, b.bbox.height + 2 * m);
  if ((outer & cv::Rect(0, 0, frame.width(), frame.height())) != outer) return std::nullopt;
  chroma_alpha(frame, outer, chroma_, w_alpha_, w_mask_, params_.siting, &w_raw_, &w_perp_);
  frame.y(outer).convertTo(w_luma_, CV_32F, 1, -black_luma(frame));
  // Chroma alone: other hues (coral, purple) count as no ball.
  const cv::Mat& A = chroma_only ? w_alpha_ : w_raw_;
  cv::Mat filled = cv::Mat::zeros(outer.size(), CV_8UC1);
  if (b.scale != 1) return std::nullopt;
  b.filled.copyTo(
      filled(cv::Rect(b.bbox.x - outer.x, b.bbox.y - outer.y, b.filled.cols, b.filled.rows)));
  cv::distanceTransform(~filled, w_dist_, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  // The background under the ball, luma and chroma coverage (w_bl_, w_ba_): the
  // static one where the still first frames saw all of it, else planes fitted
  // to the ring.
  const bool static_ok = static_background_under(outer, band, ring, w_raw_);
  const bool from_static = !chroma_only && static_ok;
  if (!from_static && !background_planes(outer, band, ring, A, chroma_only)) return std::nullopt;
  // Coverage: luma contrast against the background plus, scaled by the ball's
  // luma per unit chroma coverage, the chroma coverage (shading darkens the one
  // and weakens the other alike), over the band; unclamped, so noise cancels.
  const double k = chroma_.luma_per_alpha > 0 ? params_.chroma_weight * chroma_.luma_per_alpha : 0;
  double m00 = 0, m10 = 0, m01 = 0;
  const double cx = outer.width / 2.0, cy = outer.height / 2.0;
  // Rim only: the mask's interior, 2 px in from its edge, counts as covered.
  static const cv::Mat k5 = cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5});
  if (rim_only)
    cv::erode(filled, w_inner_, k5);
  else
    w_inner_ = cv::Mat::zeros(outer.size(), CV_8U);
  for (int y = 0; y < outer.height; ++y) {
    const float* lp = w_luma_.ptr<float>(y);
    const float* ap = A.ptr<float>(y);
    const float* dp = w_dist_.ptr<float>(y);
    const float* blp = w_bl_.ptr<float>(y);
    const float* bap = w_ba_.ptr<float>(y);
    const uchar* ip = w_inner_.ptr<uchar>(y);
    const float* pp = w_perp_.ptr<float>(y);
    const float* pBp = from_static ? w_bp_.ptr<float>(y) : pp;
    for (int x = 0; x < outer.width; ++x) {
      if (dp[x] > band) continue;
      const double B = blp[x], aB = bap[x];
      double w = ap[x] - aB;  // chroma alone: luma's background is cluttered
      if (ip[x])
        w = 1;
      else if (!chroma_only) {
        const double den = B - k * aB;
        if (den >= 10) {
          w = (B - lp[x] + k * w) / den;
        } else if (from_static && std::abs(pBp[x]) >= 8) {
          // Luma cannot tell the ball from this background (nor its chroma
          // along the ball's): off the ball's chroma line, where the ball has
          // none, perp = (1 - c) pB, whatever the shading.
          w = 1 - pp[x] / pBp[x];
        } else if (from_static && 1 - aB >= 0.3) {
          w /= 1 - aB;  // alpha = c + (1 - c) aB (the rim's shading aside)
        } else {
          return std::nullopt;  // the ball barely stands out from this background
        }
      }
      m00 += w;
      m10 += w * (x - cx);
      m01 += w * (y - cy);
    }
  }
  if (m00 < (chroma_only ? 0.1 : 0.2) * CV_PI * r * r) return std::nullopt;
  return cv::Point2d(outer.x + cx + m10 / m00, outer.y + cy + m01 / m00);
}

bool BallTracker::calibrate_centre(const std::vector<video::YuvFrame>& frames) {
  for (int rim = 0; rim < 2; ++rim) {
    centre_bias_[rim].reset();
    alpha_bias_[rim].reset();
  }
  calibrated_ = false;
  if (!params_.calibrated_centre || params_.coverage_weighted_centre || history_.empty() ||
      radius_px_ < params_.calibrated_centre_min_radius_px)
    return false;
  in_calibration_ = true;
  struct Done {
    bool& flag;
    ~Done() { flag = false; }
  } done{in_calibration_};
  const cv::Point2d c0 = history_.back().centre;
  std::vector<double> d[2][2][2];  // [chroma_only][rim][x, y]
  std::vector<cv::Point2d> outline;
  int seen = 0;
  for (const auto& f : frames) {
    const double half = 2 * radius_px_ + 8;
    const cv::Rect roi(static_cast<int>(std::floor(c0.x - half)),
                       static_cast<int>(std::floor(c0.y - half)),
                       static_cast<int>(std::ceil(2 * half)) + 1,
                       static_cast<int>(std::ceil(2 * half)) + 1);
    const Found found = search_roi(f, roi, c0, true);
    if (found.kind != Found::kBall) continue;
    const auto lc = luma_circle_centre(f, found.blob.centre_px, radius_px_);
    if (!lc) continue;
    ++seen;
    outline.push_back(*lc);
    for (int chroma_only = 0; chroma_only < 2; ++chroma_only)
      for (int rim = 0; rim < 2; ++rim)
        if (const auto wc = weighted_centre(f, found.blob, 0, chroma_only, rim)) {
          d[chroma_only][rim][0].push_back(wc->x - lc->x);
          d[chroma_only][rim][1].push_back(wc->y - lc->y);
        }
  }
  if (seen == 0 || seen < static_cast<int>(frames.size()) / 2) return false;
  // Still: the outline stays put (else the offsets mix motion in).
  for (const auto& p : outline)
    if (distance(p, outline.front()) > 0.3) return false;
  const size_t need = std::max<size_t>(1, static_cast<size_t>(seen / 2));
  for (int rim = 0; rim < 2; ++rim) {
    if (d[0][rim][0].size() >= need)
      centre_bias_[rim] = cv::Point2d(median(d[0][rim][0]), median(d[0][rim][1]));
    if (d[1][rim][0].size() >= need)
      alpha_bias_[rim] = cv::Point2d(median(d[1][rim][0]), median(d[1][rim][1]));
    calibrated_ = calibrated_ || centre_bias_[rim] || alpha_bias_[rim];
  }
  return calibrated_;
}

void BallTracker::calibrate_in_flight(const video::YuvFrame& frame, const Blob& b, double speed) {
  // The still start could not calibrate the coverage centre (the ball held
  // beside clutter, say) but the scene it swings through is learnt: calibrate
  // it at the turning points, where the ball is momentarily sharp, against its
  // luma outline, as on still frames.
  if (in_calibration_ || centre_bias_[1] || !params_.calibrated_centre ||
      params_.coverage_weighted_centre || background_.empty() ||
      radius_px_ < params_.calibrated_centre_min_radius_px ||
      !(speed <= params_.in_flight_calibration_max_speed_px))
    return;
  const auto lc = luma_circle_centre(frame, b.centre_px, radius_px_);
  if (!lc) return;
  const auto rim = weighted_centre(frame, b, speed, false, true);
  const auto whole = weighted_centre(frame, b, speed, false, false);
  if (!rim || !whole) return;
  flight_offsets_[1].push_back(*rim - *lc);
  flight_offsets_[0].push_back(*whole - *lc);
  if (static_cast<int>(flight_offsets_[1].size()) < params_.in_flight_calibration_frames) return;
  for (int k = 0; k < 2; ++k) {
    std::vector<double> x, y;
    for (const auto& o : flight_offsets_[k]) {
      x.push_back(o.x);
      y.push_back(o.y);
    }
    centre_bias_[k] = cv::Point2d(median(x), median(y));
  }
  calibrated_ = true;
}

bool BallTracker::learn_background(const std::vector<video::YuvFrame>& frames) {
  if (!params_.static_background || history_.empty() || radius_px_ <= 0) return false;
  // The still ball and a margin for compression's ringing around it are left
  // out, and its string when the pivot is known.
  background_.init(frames, chroma_, params_.siting, history_.back().centre, 1.2 * radius_px_ + 6,
                   params_.pivot_px);
  return !background_.empty();
}

bool BallTracker::learn_background_moving(const std::vector<video::YuvFrame>& frames,
                                          const std::vector<std::optional<cv::Point2d>>& ball_px) {
  if (!params_.static_background || radius_px_ <= 0) return false;
  // A wider margin than for a still ball: a moving one is blurred along its path.
  background_.init_moving(frames, chroma_, params_.siting, ball_px, 2 * radius_px_ + 6,
                          params_.pivot_px);
  return !background_.empty();
}

store::Detection BallTracker::accept(std::int64_t frame, const Blob& b) {
  store::Detection d;
  d.status = "ok";
  d.cx_px = b.centre_px.x;
  d.cy_px = b.centre_px.y;
  const bool blurred = b.elongation() >= params_.blur_elongation;
  d.radius_px = blurred ? b.r_minor_px : std::sqrt(b.mask_area_px / CV_PI);
  if (radius_px_ <= 0) {
    radius_px_ = *d.radius_px;
  } else if (!blurred) {
    radius_px_ += 0.1 * (*d.radius_px - radius_px_);  // slow: the ball's size barely changes
  }
  const double fill = b.mask_area_px / (CV_PI * radius_px_ * radius_px_);
  d.score = std::clamp((1 - std::abs(1 - fill)) * b.solidity, 0.0, 1.0);
  if (!history_.empty())
    last_speed_ = distance(b.centre_px, history_.back().centre) /
                  std::max<std::int64_t>(1, frame - history_.back().frame);
  history_.push_back({frame, b.centre_px});
  if (history_.size() > 3) history_.erase(history_.begin());
  missed_ = 0;
  return d;
}

store::Detection BallTracker::process(const video::YuvFrame& frame) {
  const cv::Rect image(0, 0, frame.width(), frame.height());
  double speed = 0;
  const auto predicted = predict(frame.index, &speed);
  if (predicted) {
    last_speed_ = std::max(last_speed_, 0.0);
    const double half = params_.roi_radii * radius_px_ * (1 + 0.25 * missed_) +
                        params_.roi_speed_factor * std::max(speed, last_speed_) * (1 + missed_) +
                        params_.roi_extra_px * (1 + missed_);
    const cv::Rect roi(static_cast<int>(std::floor(predicted->x - half)),
                       static_cast<int>(std::floor(predicted->y - half)),
                       static_cast<int>(std::ceil(2 * half)) + 1,
                       static_cast<int>(std::ceil(2 * half)) + 1);
    const Found f = search_roi(frame, roi, *predicted, true);
    if (f.kind == Found::kBall) return accept(frame.index, f.blob);
    // Not a credible ball near the prediction: say why, unless this has gone on
    // for a few frames (then it may be something else there: search everywhere).
    if (f.kind != Found::kNothing && missed_ < 2) {
      if (++missed_ > params_.max_missed_frames) history_.clear();
      store::Detection d;
      d.status = f.kind == Found::kRejected ? "rejected" : "occluded";
      if (f.kind == Found::kPartial && (f.blob.bbox & image) != f.blob.bbox) d.status = "lost";
      return d;
    }
  }
  // Nothing near the prediction: search the whole frame, nearest credible first.
  ++full_searches_;
  cv::Mat bgr, hsv, mask;
  yuv_frame_to_bgr_half(frame, bgr);
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  hsv_mask(hsv, range_, mask);
  const double r = radius_px_ > 0 ? radius_px_ : params_.min_radius_px;
  auto blobs = find_blobs(mask, 0.3 * CV_PI * (r / 2) * (r / 2), {0, 0}, 2);
  const bool tracking = predicted && missed_ < params_.max_missed_frames;
  std::vector<const Blob*> order;
  for (const Blob& b : blobs) {
    if (near_distractor(b.centre_px)) continue;
    if (radius_px_ > 0 && (b.r_minor_px < 0.6 * radius_px_ || b.r_minor_px > 1.5 * radius_px_))
      continue;
    if (radius_px_ <= 0 &&
        (b.r_minor_px < params_.min_radius_px || b.r_major_px > max_radius(params_, frame)))
      continue;
    if (tracking) {
      const double gate = 4 * radius_px_ + 2 * std::max(speed, last_speed_) * (missed_ + 1) + 20;
      if (distance(b.centre_px, *predicted) > gate) continue;
    }
    order.push_back(&b);
  }
  const cv::Point2d ref =
      predicted ? *predicted : cv::Point2d(frame.width() / 2.0, frame.height() / 2.0);
  std::sort(order.begin(), order.end(), [&](const Blob* a, const Blob* b) {
    return distance(a->centre_px, ref) < distance(b->centre_px, ref);
  });
  for (const Blob* b : order) {
    const double m = 1.5 * std::max(r, b->r_minor_px) + 6;
    const cv::Rect roi(static_cast<int>(b->bbox.x - m), static_cast<int>(b->bbox.y - m),
                       static_cast<int>(b->bbox.width + 2 * m),
                       static_cast<int>(b->bbox.height + 2 * m));
    const Found f = search_roi(frame, roi, b->centre_px, true);
    if (f.kind == Found::kBall) {
      if (!tracking) history_.clear();  // a new track: old motion says nothing
      return accept(frame.index, f.blob);
    }
  }
  ++missed_;
  if (missed_ > params_.max_missed_frames) history_.clear();
  store::Detection d;
  const bool expected_inside = predicted && missed_ <= params_.max_missed_frames &&
                               predicted->x - radius_px_ >= 0 && predicted->y - radius_px_ >= 0 &&
                               predicted->x + radius_px_ < frame.width() &&
                               predicted->y + radius_px_ < frame.height();
  d.status = expected_inside ? "occluded" : "lost";
  return d;
}

}  // namespace windbob::vision
