#include "datasets/frame_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "datasets/scene.h"

namespace windbob::synth {

namespace {

constexpr int kNoiseBank = 8;
constexpr int kNoiseSlack = 32;  // spare rows: each frame reads the bank at a random offset

cv::Rect even_outward(const cv::Rect& r, const cv::Size& size) {
  int x0 = std::max(0, r.x & ~1), y0 = std::max(0, r.y & ~1);
  int x1 = std::min(size.width, (r.x + r.width + 1) & ~1);
  int y1 = std::min(size.height, (r.y + r.height + 1) & ~1);
  if (x1 <= x0 || y1 <= y0) return {};
  return {x0, y0, x1 - x0, y1 - y0};
}

cv::Rect box_around(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double pad) {
  const int x0 = static_cast<int>(std::floor(std::min(a.x(), b.x()) - pad));
  const int y0 = static_cast<int>(std::floor(std::min(a.y(), b.y()) - pad));
  const int x1 = static_cast<int>(std::ceil(std::max(a.x(), b.x()) + pad));
  const int y1 = static_cast<int>(std::ceil(std::max(a.y(), b.y()) + pad));
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

cv::Rect unite(const cv::Rect& a, const cv::Rect& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return a | b;
}

cv::Point fixed(const Eigen::Vector2d& p) {  // 4 fractional bits for OpenCV drawing
  return {static_cast<int>(std::lround(p.x() * 16)), static_cast<int>(std::lround(p.y() * 16))};
}

// Hand geometry in design pixels (1080p), palm centre at the origin: palm,
// four fingers, a thumb, and the forearm reaching down out of the frame.
cv::Rect hand_box(const FrameContent& c, const cv::Size& size) {
  const double s = c.hand_scale;
  const cv::Rect r(static_cast<int>(c.hand_px.x() - 110 * s),
                   static_cast<int>(c.hand_px.y() - 170 * s), static_cast<int>(220 * s) + 2,
                   static_cast<int>(620 * s) + 2);
  return r & cv::Rect(0, 0, size.width, size.height);
}

}  // namespace

FrameRenderer::FrameRenderer(cv::Mat3b background_bgr, const SensorOptions& sensor)
    : background_bgr_(std::move(background_bgr)),
      rng_(sensor.seed),
      sensor_(sensor),
      ball_bgr_(kBallPinkBgr) {
  frame_bgr_ = background_bgr_.clone();
  cv::cvtColor(background_bgr_, background_i420_, cv::COLOR_BGR2YUV_I420);
  clean_i420_ = background_i420_.clone();
  out_i420_ = background_i420_.clone();
  const int W = background_bgr_.cols, H = background_bgr_.rows;
  for (int i = 0; i < kNoiseBank; ++i) {
    cv::Mat y(H + kNoiseSlack, W + kNoiseSlack, CV_32F),
        uv(H / 2 + kNoiseSlack, W + kNoiseSlack, CV_32F);
    cv::RNG noise(sensor.seed * 977 + static_cast<uint64_t>(i) + 1);  // seeded, not the global RNG
    noise.fill(y, cv::RNG::NORMAL, 0, sensor.noise_y);
    noise.fill(uv, cv::RNG::NORMAL, 0, sensor.noise_uv);
    cv::Mat yi, uvi;
    y.convertTo(yi, CV_8S);
    uv.convertTo(uvi, CV_8S);
    noise_bank_.push_back(yi);
    noise_bank_.push_back(uvi);
  }
  std::uniform_real_distribution<double> phase(0, 2 * std::numbers::pi);
  flicker_phase_ = phase(rng_);
}

void FrameRenderer::set_ball_colour(const cv::Vec3f& bgr, bool two_tone) {
  ball_bgr_ = bgr;
  two_tone_ = two_tone;
}

cv::Vec3f FrameRenderer::ball_colour_at(double dx, double dy, const Eigen::Vector2d& away) const {
  if (!two_tone_) return ball_bgr_;
  // The coloured half is the one hanging away from the pivot, with a pixel-wide
  // edge; the other is nearly white.
  const float k = static_cast<float>(std::clamp(0.5 + dx * away.x() + dy * away.y(), 0.0, 1.0));
  const cv::Vec3f white{236, 238, 240};
  return k * ball_bgr_ + (1 - k) * white;
}

const cv::Mat& FrameRenderer::render(const FrameContent& c) {
  const cv::Size size = frame_bgr_.size();
  const cv::Rect previous = dirty_;
  if (!dirty_.empty()) background_bgr_(dirty_).copyTo(frame_bgr_(dirty_));

  const Eigen::Vector2d& mid = c.ball_centres_px[c.ball_centres_px.size() / 2];
  cv::Rect region = box_around(c.pivot_px, mid, 3);
  for (const auto& p : c.ball_centres_px)
    region = unite(region, box_around(p, p, c.ball_radius_px + 3));
  cv::Rect hbox;
  if (c.hand) {
    hbox = hand_box(c, size);
    region = unite(region, hbox);
  }
  region = even_outward(region & cv::Rect(0, 0, size.width, size.height), size);

  draw_string(c, region);
  draw_ball(c);
  occluded_fraction_ = 0;
  if (c.hand && !hbox.empty()) draw_hand(c, hbox);

  dirty_ = region;
  update_yuv(even_outward(unite(previous, region), size));
  apply_sensor(c.time_s);
  return out_i420_;
}

void FrameRenderer::draw_string(const FrameContent& c, const cv::Rect& region) {
  // The string runs from the pivot to the ball's centre (its end hides under the
  // ball). A thread blurs into near invisibility when it moves fast.
  const Eigen::Vector2d& first = c.ball_centres_px.front();
  const Eigen::Vector2d& last = c.ball_centres_px.back();
  const Eigen::Vector2d& mid = c.ball_centres_px[c.ball_centres_px.size() / 2];
  const double blur_px = 0.5 * (last - first).norm();  // motion of the string's midpoint
  const double opacity = 0.8 / (1.0 + blur_px / 3.0);
  const cv::Rect box = box_around(c.pivot_px, mid, 2) & region;
  if (box.empty()) return;
  cv::Mat3b roi = frame_bgr_(box);
  cv::Mat3b drawn = roi.clone();
  const Eigen::Vector2d o(box.x, box.y);
  cv::line(drawn, fixed(c.pivot_px - o), fixed(mid - o),
           cv::Scalar(kStringBgr[0], kStringBgr[1], kStringBgr[2]), 1, cv::LINE_AA, 4);
  cv::addWeighted(drawn, opacity, roi, 1.0 - opacity, 0, roi);
}

void FrameRenderer::draw_ball(const FrameContent& c) {
  const auto& centres = c.ball_centres_px;
  const double r = c.ball_radius_px;
  double path_px = 0;
  for (size_t i = 1; i < centres.size(); ++i) path_px += (centres[i] - centres[i - 1]).norm();
  // Enough discs that consecutive ones overlap to within ~0.7 px: smooth blur.
  const int discs = std::clamp(static_cast<int>(std::ceil(path_px / 0.7)), 1, 160);

  cv::Rect box;
  for (const auto& p : centres) box = unite(box, box_around(p, p, r + 2));
  box &= cv::Rect(0, 0, frame_bgr_.cols, frame_bgr_.rows);
  ball_.roi = box;
  ball_.alpha = cv::Mat1f::zeros(box.size());
  ball_.premultiplied_bgr = cv::Mat3f::zeros(box.size());
  if (box.empty()) return;

  // Light from the upper left, in front; Blinn–Phong highlight towards the camera.
  const Eigen::Vector3d light = Eigen::Vector3d(-0.45, -0.6, 0.66).normalized();
  const Eigen::Vector3d half = (light + Eigen::Vector3d(0, 0, 1)).normalized();
  const float w = 1.0f / static_cast<float>(discs);
  const double span = static_cast<double>(centres.size() - 1);
  for (int d = 0; d < discs; ++d) {
    // Position at the disc's time, uniform over the exposure, interpolated
    // between the simulated sub-exposure samples.
    Eigen::Vector2d p = centres.front();
    if (centres.size() > 1) {
      const double u = (d + 0.5) / discs * span;
      const size_t i = std::min(static_cast<size_t>(u), centres.size() - 2);
      const double f = u - static_cast<double>(i);
      p = (1 - f) * centres[i] + f * centres[i + 1];
    }
    const Eigen::Vector2d away = (p - c.pivot_px).normalized();
    const int x0 = std::max(box.x, static_cast<int>(std::floor(p.x() - r - 1)));
    const int x1 = std::min(box.x + box.width - 1, static_cast<int>(std::ceil(p.x() + r + 1)));
    const int y0 = std::max(box.y, static_cast<int>(std::floor(p.y() - r - 1)));
    const int y1 = std::min(box.y + box.height - 1, static_cast<int>(std::ceil(p.y() + r + 1)));
    for (int y = y0; y <= y1; ++y) {
      float* a = ball_.alpha.ptr<float>(y - box.y);
      cv::Vec3f* col = ball_.premultiplied_bgr.ptr<cv::Vec3f>(y - box.y);
      const double dy = y - p.y();
      for (int x = x0; x <= x1; ++x) {
        const double dx = x - p.x();
        const double dist = std::sqrt(dx * dx + dy * dy);
        const double cov = std::clamp(r + 0.5 - dist, 0.0, 1.0);
        if (cov <= 0) continue;
        const double nx = dx / r, ny = dy / r;
        const double nz = std::sqrt(std::max(0.0, 1.0 - nx * nx - ny * ny));
        const double diffuse = std::max(0.0, light.x() * nx + light.y() * ny + light.z() * nz);
        double spec = std::max(0.0, half.x() * nx + half.y() * ny + half.z() * nz);
        spec *= spec;                               // ^2
        spec *= spec;                               // ^4
        spec *= spec;                               // ^8
        spec *= spec;                               // ^16
        spec *= spec;                               // ^32: a tight glare spot
        const double shade = 0.45 + 0.6 * diffuse;  // room light fills the shadow side
        const float k = static_cast<float>(cov) * w;
        const int xi = x - box.x;
        const cv::Vec3f colour = ball_colour_at(dx, dy, away);
        a[xi] += k;
        for (int ch = 0; ch < 3; ++ch)
          col[xi][ch] += k * static_cast<float>(std::min(255.0, colour[ch] * shade + 240.0 * spec));
      }
    }
  }
  cv::Mat3b roi = frame_bgr_(box);
  for (int y = 0; y < box.height; ++y) {
    const float* a = ball_.alpha.ptr<float>(y);
    const cv::Vec3f* col = ball_.premultiplied_bgr.ptr<cv::Vec3f>(y);
    cv::Vec3b* px = roi.ptr<cv::Vec3b>(y);
    for (int x = 0; x < box.width; ++x) {
      if (a[x] <= 0) continue;
      for (int ch = 0; ch < 3; ++ch)
        px[x][ch] = cv::saturate_cast<uchar>(px[x][ch] * (1.0f - a[x]) + col[x][ch]);
    }
  }
}

void FrameRenderer::draw_hand(const FrameContent& c, const cv::Rect& box) {
  cv::Mat1b mask = cv::Mat1b::zeros(box.size());
  const double s = c.hand_scale;
  const Eigen::Vector2d o = c.hand_px - Eigen::Vector2d(box.x, box.y);
  auto at = [&](double dx, double dy) { return fixed(o + s * Eigen::Vector2d(dx, dy)); };
  auto axes = [&](double ax, double ay) {
    return cv::Size(static_cast<int>(std::lround(ax * s * 16)),
                    static_cast<int>(std::lround(ay * s * 16)));
  };
  cv::ellipse(mask, at(0, 0), axes(58, 68), 0, 0, 360, 255, cv::FILLED, cv::LINE_AA, 4);
  const double fingers[4][3] = {{-38, -78, -8}, {-13, -92, -3}, {13, -90, 3}, {37, -76, 9}};
  for (const auto& f : fingers)
    cv::ellipse(mask, at(f[0], f[1]), axes(13, 44), f[2], 0, 360, 255, cv::FILLED, cv::LINE_AA, 4);
  cv::ellipse(mask, at(-66, -10), axes(14, 40), -40, 0, 360, 255, cv::FILLED, cv::LINE_AA, 4);
  const cv::Point arm[] = {at(-44, 30), at(46, 30), at(58, 460), at(-52, 460)};
  cv::fillConvexPoly(mask, arm, 4, 255, cv::LINE_AA, 4);

  // Occluded fraction: the ball's coverage under the hand.
  double covered = 0, total = 0;
  for (int y = 0; y < ball_.roi.height; ++y) {
    for (int x = 0; x < ball_.roi.width; ++x) {
      const float a = ball_.alpha(y, x);
      if (a <= 0) continue;
      total += a;
      const cv::Point q(ball_.roi.x + x - box.x, ball_.roi.y + y - box.y);
      if (q.x >= 0 && q.y >= 0 && q.x < box.width && q.y < box.height)
        covered += a * mask(q) / 255.0;
    }
  }
  occluded_fraction_ = total > 0 ? covered / total : 0;

  cv::Mat3b roi = frame_bgr_(box);
  for (int y = 0; y < box.height; ++y) {
    // Lit from above: a little darker towards the wrist.
    const double shade = 1.0 - 0.25 * std::clamp((y - o.y()) / (400 * s), 0.0, 1.0);
    for (int x = 0; x < box.width; ++x) {
      const float a = mask(y, x) / 255.0f;
      if (a <= 0) continue;
      for (int ch = 0; ch < 3; ++ch)
        roi(y, x)[ch] =
            cv::saturate_cast<uchar>(roi(y, x)[ch] * (1 - a) + a * kSkinBgr[ch] * shade);
    }
  }
}

void FrameRenderer::update_yuv(const cv::Rect& region) {
  if (region.empty()) return;
  cv::Mat part;
  cv::cvtColor(frame_bgr_(region), part, cv::COLOR_BGR2YUV_I420);
  const int W = frame_bgr_.cols, H = frame_bgr_.rows;
  const int w = region.width, h = region.height;
  uint8_t* dst = clean_i420_.data;
  const uint8_t* src = part.data;
  for (int y = 0; y < h; ++y) std::memcpy(dst + (region.y + y) * W + region.x, src + y * w, w);
  for (int p = 0; p < 2; ++p) {
    uint8_t* plane = dst + W * H + p * (W / 2) * (H / 2);
    const uint8_t* sp = src + w * h + p * (w / 2) * (h / 2);
    for (int y = 0; y < h / 2; ++y)
      std::memcpy(plane + (region.y / 2 + y) * (W / 2) + region.x / 2, sp + y * (w / 2), w / 2);
  }
}

void FrameRenderer::apply_sensor(double t) {
  // Lamps on 50 Hz mains flicker at 100 Hz, which a 30 fps webcam aliases to a
  // 10 Hz shimmer; plus a slow drift of the auto exposure.
  const double g =
      1.0 + sensor_.flicker * (0.6 * std::sin(2 * std::numbers::pi * 100.0 * t + flicker_phase_) +
                               0.4 * std::sin(2 * std::numbers::pi * 0.23 * t));
  const int gain = static_cast<int>(std::lround(g * 1024));
  const int W = clean_i420_.cols, H = clean_i420_.rows * 2 / 3;
  std::uniform_int_distribution<int> bank(0, kNoiseBank - 1), offset(0, kNoiseSlack - 1);
  const cv::Mat& ny = noise_bank_[2 * bank(rng_)];
  const cv::Mat& nuv = noise_bank_[2 * bank(rng_) + 1];
  const int oy = offset(rng_), ouv = offset(rng_);
  const int shift = offset(rng_);  // also shift columns so no two frames align
  for (int y = 0; y < H; ++y) {
    const uint8_t* in = clean_i420_.ptr<uint8_t>(y);
    const int8_t* n = ny.ptr<int8_t>(y + oy) + shift;
    uint8_t* out = out_i420_.ptr<uint8_t>(y);
    for (int x = 0; x < W; ++x) {
      const int v = ((in[x] * gain) >> 10) + n[x];
      out[x] = static_cast<uint8_t>(std::clamp(v, 0, 255));
    }
  }
  for (int y = H; y < clean_i420_.rows; ++y) {
    const uint8_t* in = clean_i420_.ptr<uint8_t>(y);
    const int8_t* n = nuv.ptr<int8_t>(y - H + ouv) + shift;
    uint8_t* out = out_i420_.ptr<uint8_t>(y);
    for (int x = 0; x < W; ++x) out[x] = static_cast<uint8_t>(std::clamp(in[x] + n[x], 0, 255));
  }
}

Eigen::Vector2d alpha_centroid_px(const BallLayer& layer) {
  double sx = 0, sy = 0, s = 0;
  for (int y = 0; y < layer.alpha.rows; ++y)
    for (int x = 0; x < layer.alpha.cols; ++x) {
      const double a = layer.alpha(y, x);
      sx += a * (layer.roi.x + x);
      sy += a * (layer.roi.y + y);
      s += a;
    }
  return s > 0 ? Eigen::Vector2d(sx / s, sy / s) : Eigen::Vector2d(NAN, NAN);
}

}  // namespace windbob::synth
