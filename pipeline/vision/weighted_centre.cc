#include "pipeline/vision/weighted_centre.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "pipeline/core/median.h"
#include "pipeline/vision/luma_outline.h"

namespace windbob::vision {

namespace {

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
// every residual's size too (for the limits of a second pass); with
// correlation, how alike neighbouring residuals are.
template <class Predict>
RingNoise ring_residuals(const cv::Mat& dist, double band, double ring, const cv::Mat& luma,
                         const cv::Mat& alpha, Predict&& predict, double lim_l, double lim_a,
                         std::vector<float>* res_l = nullptr, std::vector<float>* res_a = nullptr,
                         bool correlation = false) {
  double sq_l = 0, sq_a = 0, la = 0;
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
    la += dl * da;
    ++k;
  });
  const double n = std::max(1, k);
  RingNoise out{std::sqrt(sq_l / n), std::sqrt(sq_a / n), la / n};
  if (!correlation) return out;
  // Lag-one products of the ring's pairs of right and lower neighbours.
  const auto in_ring = [&](int x, int y) {
    if (x >= dist.cols || y >= dist.rows) return false;
    const float d = dist.at<float>(y, x);
    return d > band && d <= band + ring;
  };
  const auto residual = [&](int x, int y, cv::Vec2d* r) {
    const cv::Vec2d p = predict(x, y);
    *r = cv::Vec2d(luma.at<float>(y, x) - p[0], alpha.at<float>(y, x) - p[1]);
    return std::abs((*r)[0]) <= lim_l && std::abs((*r)[1]) <= lim_a;
  };
  double pl = 0, pa = 0;
  int pairs = 0;
  for_each_ring_pixel(dist, band, ring, [&](int x, int y) {
    cv::Vec2d r0, r1;
    if (!residual(x, y, &r0)) return;
    for (const cv::Point next : {cv::Point(x + 1, y), cv::Point(x, y + 1)})
      if (in_ring(next.x, next.y) && residual(next.x, next.y, &r1)) {
        pl += r0[0] * r1[0];
        pa += r0[1] * r1[1];
        ++pairs;
      }
  });
  if (pairs > 0 && sq_l > 0) out.rho_l = (pl / pairs) / (sq_l / n);
  if (pairs > 0 && sq_a > 0) out.rho_a = (pa / pairs) / (sq_a / n);
  return out;
}

// Robust spread of residuals: 1.4826 × their median absolute value (reorders v).
double mad(std::vector<float>& v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return 1.4826 * v[v.size() / 2];
}

}  // namespace

WeightedCentre::Result WeightedCentre::centre(const video::YuvFrame& frame, const Blob& b,
                                              double speed, double radius_px,
                                              const StaticBackground& scene) {
  const double r = radius_px > 0 ? radius_px : params_.min_radius_px;
  // Coverage (luma and chroma) where the background is smooth, else chroma
  // alone where its chroma is, else the mask's centroid.
  // An unblurred ball covers its mask's interior whole: only its rim needs
  // the coverage model (which glare and shading strain, the more so on a dark
  // background); each way has its own offset.
  const int rim = speed <= params_.rim_only_max_speed_radii * r ? 1 : 0;
  std::optional<cv::Point2d> c;
  double sigma_px = 0;
  ring_disturbed_ = false;
  if (centre_bias_[rim])
    if (const auto wc = raw(frame, b, speed, radius_px, scene, false, rim, &sigma_px))
      c = *wc - *centre_bias_[rim];
  if (!c && alpha_bias_[rim])
    if (const auto wc = raw(frame, b, speed, radius_px, scene, true, rim, &sigma_px))
      c = *wc - *alpha_bias_[rim];
  Result out;
  out.ring_disturbed = ring_disturbed_;
  if (c) {
    // It moves the mask's centroid by what shading x blur biased it, no more.
    if (distance_px(*c, b.centre_px) <= std::max(1.0, 0.04 * r) + 0.03 * speed) {
      out.centre_px = *c;
      out.sigma_px = sigma_px;
      ++frames_;
    } else {
      ++disagreed_;
    }
  } else {
    ++failed_;
  }
  return out;
}

void WeightedCentre::reset() {
  for (int rim = 0; rim < 2; ++rim) {
    centre_bias_[rim].reset();
    alpha_bias_[rim].reset();
  }
  calibrated_ = false;
}

bool WeightedCentre::calibrate(const std::vector<video::YuvFrame>& frames,
                               const std::vector<std::optional<Blob>>& balls, double radius_px,
                               const StaticBackground& scene) {
  reset();
  std::vector<double> d[2][2][2];  // [chroma_only][rim][x, y]
  std::vector<cv::Point2d> outline;
  int seen = 0;
  for (size_t i = 0; i < frames.size() && i < balls.size(); ++i) {
    if (!balls[i]) continue;
    const video::YuvFrame& f = frames[i];
    const Blob& ball = *balls[i];
    const auto lc = luma_circle_centre(f, ball.centre_px, radius_px);
    if (!lc) continue;
    ++seen;
    outline.push_back(*lc);
    for (int chroma_only = 0; chroma_only < 2; ++chroma_only)
      for (int rim = 0; rim < 2; ++rim)
        if (const auto wc = raw(f, ball, 0, radius_px, scene, chroma_only, rim)) {
          d[chroma_only][rim][0].push_back(wc->x - lc->x);
          d[chroma_only][rim][1].push_back(wc->y - lc->y);
        }
  }
  if (seen == 0 || seen < static_cast<int>(frames.size()) / 2) return false;
  // Still: the outline stays put (else the offsets mix motion in).
  for (const auto& p : outline)
    if (distance_px(p, outline.front()) > 0.3) return false;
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

void WeightedCentre::calibrate_in_flight(const video::YuvFrame& frame, const Blob& b, double speed,
                                         double radius_px, const StaticBackground& scene) {
  if (centre_bias_[1] || !params_.calibrated_centre || params_.coverage_weighted_centre ||
      scene.empty() || radius_px < params_.calibrated_centre_min_radius_px ||
      !(speed <= params_.in_flight_calibration_max_speed_px))
    return;
  const auto lc = luma_circle_centre(frame, b.centre_px, radius_px);
  if (!lc) return;
  const auto rim = raw(frame, b, speed, radius_px, scene, false, true);
  const auto whole = raw(frame, b, speed, radius_px, scene, false, false);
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

std::optional<cv::Point2d> WeightedCentre::raw(const video::YuvFrame& frame, const Blob& b,
                                               double speed, double radius_px,
                                               const StaticBackground& scene, bool chroma_only,
                                               bool rim_only, double* sigma_px) {
  const double r = radius_px > 0 ? radius_px : b.r_minor_px;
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
  const bool static_ok = static_background_under(outer, band, ring, w_raw_, scene);
  const bool from_static = !chroma_only && static_ok;
  if (!from_static && !background_planes(outer, band, ring, A, chroma_only)) return std::nullopt;
  // Coverage: luma contrast against the background plus, scaled by the ball's
  // luma per unit chroma coverage, the chroma coverage (shading darkens the one
  // and weakens the other alike), over the band; unclamped, so noise cancels.
  const double k = chroma_.luma_per_alpha > 0 ? params_.chroma_weight * chroma_.luma_per_alpha : 0;
  double m00 = 0, m10 = 0, m01 = 0;
  // Each pixel's coverage variance v from the ring's pixel noise, and its
  // moments: the centroid's variance is Σ v (x − x̄)² / m00² (unclamped
  // coverage is linear in the pixels, so their noise adds).
  double v0 = 0, v1x = 0, v2x = 0, v1y = 0, v2y = 0;
  // Neighbours whose noise is alike add it coherently: over a region much
  // larger than the correlation, exponential correlation ρ per pixel scales a
  // sum's variance by ((1 + ρ) / (1 − ρ))² (ρ capped at 0.6: 16×). A chroma
  // sample's noise is shared by the 2^(shift_x + shift_y) pixels it serves at
  // the least.
  const auto spread = [](double rho) {
    const double r = std::clamp(rho, 0.0, 0.6);
    return std::pow((1 + r) / (1 - r), 2);
  };
  const double f_l = spread(noise_.rho_l),
               f_a = std::max<double>(spread(noise_.rho_a),
                                      1 << (frame.chroma_shift_x + frame.chroma_shift_y));
  const double var_l = noise_.rms_l * noise_.rms_l * f_l, var_a = noise_.rms_a * noise_.rms_a * f_a,
               cov_la = noise_.cov_la * std::sqrt(f_l * f_a);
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
      double v = var_a;
      if (ip[x]) {
        w = 1;
        v = 0;
      } else if (!chroma_only) {
        const double den = B - k * aB;
        if (den >= 10) {
          w = (B - lp[x] + k * w) / den;
          v = (var_l + k * k * var_a - 2 * k * cov_la) / (den * den);
        } else if (from_static && std::abs(pBp[x]) >= 8) {
          // Luma cannot tell the ball from this background (nor its chroma
          // along the ball's): off the ball's chroma line, where the ball has
          // none, perp = (1 - c) pB, whatever the shading.
          w = 1 - pp[x] / pBp[x];
          v = var_l / (pBp[x] * pBp[x]);  // perp's noise taken as luma's
        } else if (from_static && 1 - aB >= 0.3) {
          w /= 1 - aB;  // alpha = c + (1 - c) aB (the rim's shading aside)
          v /= (1 - aB) * (1 - aB);
        } else {
          return std::nullopt;  // the ball barely stands out from this background
        }
      }
      m00 += w;
      m10 += w * (x - cx);
      m01 += w * (y - cy);
      v0 += v;
      v1x += v * (x - cx);
      v2x += v * (x - cx) * (x - cx);
      v1y += v * (y - cy);
      v2y += v * (y - cy) * (y - cy);
    }
  }
  if (m00 < (chroma_only ? 0.1 : 0.2) * CV_PI * r * r) return std::nullopt;
  const double xm = m10 / m00, ym = m01 / m00;
  if (sigma_px) {
    const double var_x = (v2x - 2 * xm * v1x + xm * xm * v0) / (m00 * m00);
    const double var_y = (v2y - 2 * ym * v1y + ym * ym * v0) / (m00 * m00);
    *sigma_px = std::sqrt(std::max(0.0, 0.5 * (var_x + var_y)));
  }
  return cv::Point2d(outer.x + cx + xm, outer.y + cy + ym);
}

bool WeightedCentre::static_background_under(const cv::Rect& outer, double band, double ring,
                                             const cv::Mat& A, const StaticBackground& scene) {
  if (!params_.static_background || !scene.known(outer)) return false;
  scene.at(outer, w_bl_, w_ba_, w_bp_);
  // One gain for the frame's lighting (flicker scales luma above black and the
  // chroma offsets alike), fitted to the ring twice like the planes; then the
  // ring must match the still frames' scene (else something moved in: a
  // shadow, an occluder).
  double g = 1, lim_l = 1e9, lim_a = 1e9;
  const auto model = [&](int x, int y) {
    return cv::Vec2d(g * w_bl_.at<float>(y, x), g * w_ba_.at<float>(y, x));
  };
  for (int pass = 0; pass < 2; ++pass) {
    double s_lb = 0, s_bb = 0;
    int n = 0, n_ring = 0, n_benign = 0;
    for_each_ring_pixel(w_dist_, band, ring, [&](int x, int y) {
      ++n_ring;
      const double l = w_luma_.at<float>(y, x), b = w_bl_.at<float>(y, x);
      const cv::Vec2d p = model(x, y);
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
    const RingNoise res =
        ring_residuals(w_dist_, band, ring, w_luma_, A, model, lim_l, lim_a,
                       pass == 0 ? &res_l_ : nullptr, pass == 0 ? &res_a_ : nullptr, pass == 1);
    if (pass == 1) {
      if (res.rms_l > params_.max_background_luma_rms ||
          res.rms_a > params_.max_background_alpha_rms) {
        ring_disturbed_ = true;  // (most of the ring, even, unlike the still scene)
        return false;
      }
      noise_ = res;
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

bool WeightedCentre::background_planes(const cv::Rect& outer, double band, double ring,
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
    const RingNoise res =
        ring_residuals(w_dist_, band, ring, w_luma_, A, planes, lim_l, lim_a,
                       pass == 0 ? &res_l_ : nullptr, pass == 0 ? &res_a_ : nullptr, pass == 1);
    if (pass == 1) {
      // Cluttered: the planes say nothing about what is under the ball.
      if (n < 0.8 * n_ring || (!chroma_only && res.rms_l > params_.max_background_luma_rms) ||
          res.rms_a > params_.max_background_alpha_rms)
        return false;
      noise_ = res;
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

}  // namespace windbob::vision
