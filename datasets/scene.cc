#include "datasets/scene.h"

#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

namespace windbob::synth {

namespace {

// Drawing in design coordinates (a 1920×1080 frame) at any scale, with
// sub-pixel precision through OpenCV's `shift` bits.
class Painter {
 public:
  Painter(cv::Mat3b& img, double scale) : img_(img), s_(scale) {}
  cv::Point P(double x, double y) const {
    return {static_cast<int>(std::lround(x * s_ * 16)), static_cast<int>(std::lround(y * s_ * 16))};
  }
  int len(double v) const { return std::max(1, static_cast<int>(std::lround(v * s_))); }
  void rect(double x0, double y0, double x1, double y1, cv::Scalar c) {
    cv::rectangle(img_, P(x0, y0), P(x1, y1), c, cv::FILLED, cv::LINE_AA, 4);
  }
  void frame(double x0, double y0, double x1, double y1, cv::Scalar c, double w) {
    cv::rectangle(img_, P(x0, y0), P(x1, y1), c, len(w), cv::LINE_AA, 4);
  }
  void circle(double x, double y, double r, cv::Scalar c) {
    cv::circle(img_, P(x, y), static_cast<int>(std::lround(r * s_ * 16)), c, cv::FILLED,
               cv::LINE_AA, 4);
  }
  void ellipse(double x, double y, double ax, double ay, double angle, cv::Scalar c) {
    cv::ellipse(img_, P(x, y),
                cv::Size(static_cast<int>(std::lround(ax * s_ * 16)),
                         static_cast<int>(std::lround(ay * s_ * 16))),
                angle, 0, 360, c, cv::FILLED, cv::LINE_AA, 4);
  }
  void line(double x0, double y0, double x1, double y1, cv::Scalar c, double w) {
    cv::line(img_, P(x0, y0), P(x1, y1), c, len(w), cv::LINE_AA, 4);
  }
  // Lines of "text": dark bars of random lengths.
  void text_lines(double x0, double y0, double width, int lines, double pitch, std::mt19937_64& rng,
                  cv::Scalar c) {
    std::uniform_real_distribution<double> u(0.45, 1.0);
    for (int i = 0; i < lines; ++i)
      rect(x0, y0 + i * pitch, x0 + width * u(rng), y0 + i * pitch + pitch * 0.45, c);
  }

 private:
  cv::Mat3b& img_;
  double s_;
};

cv::Scalar bgr(const cv::Vec3f& v) { return {v[0], v[1], v[2]}; }

// A shaded sphere (the distractor ball), drawn like the real one but static.
void shaded_ball(cv::Mat3b& img, double cx, double cy, double r) {
  const int x0 = std::max(0, static_cast<int>(cx - r - 2)),
            x1 = std::min(img.cols - 1, static_cast<int>(cx + r + 2));
  const int y0 = std::max(0, static_cast<int>(cy - r - 2)),
            y1 = std::min(img.rows - 1, static_cast<int>(cy + r + 2));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const double dx = (x - cx) / r, dy = (y - cy) / r, d2 = dx * dx + dy * dy;
      const double cov = std::clamp(r + 0.5 - std::sqrt(d2) * r, 0.0, 1.0);
      if (cov <= 0) continue;
      const double nz = std::sqrt(std::max(0.0, 1 - d2));
      const double diffuse = std::max(0.0, -0.45 * dx - 0.6 * dy + 0.66 * nz);
      const double shade = 0.45 + 0.6 * diffuse;
      for (int c = 0; c < 3; ++c) {
        const double v = std::min(255.0, kBallPinkBgr[c] * shade);
        img(y, x)[c] = cv::saturate_cast<uchar>(img(y, x)[c] * (1 - cov) + v * cov);
      }
    }
  }
}

// Low-frequency blotches, then vignetting.
void texture_wall(cv::Mat3b& img, uint64_t seed, double s) {
  const int W = img.cols, H = img.rows;
  cv::Mat1f blot(H, W);
  cv::RNG texture(seed * 131 + 7);  // seeded, not the global RNG
  texture.fill(blot, cv::RNG::NORMAL, 0, 1);
  cv::GaussianBlur(blot, blot, cv::Size(0, 0), 6 * s + 1);
  cv::Mat3f f;
  img.convertTo(f, CV_32F);
  const double cx = W / 2.0, cy = H / 2.0, r2 = cx * cx + cy * cy;
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      const double d2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / r2;
      const float g = static_cast<float>((1.0 - 0.22 * d2) * (1.0 + 0.25 * blot(y, x)));
      f(y, x) *= g;
    }
  }
  f.convertTo(img, CV_8U);
}

}  // namespace

cv::Mat3b paint_background(const PinholeCamera& camera, const SceneOptions& options) {
  const int W = camera.width_px, H = camera.height_px;
  const double s = W / 1920.0;
  std::mt19937_64 rng(options.seed * 7919 + 17);
  cv::Mat3b img(H, W);
  // Wall: warm off-white, lighter towards the top (the ceiling light).
  for (int y = 0; y < H; ++y) {
    const double f = 1.0 - 0.12 * y / H;
    img.row(y).setTo(cv::Scalar(188 * f, 204 * f, 214 * f));
  }
  if (options.plain_wall) {
    texture_wall(img, options.seed, s);
    return img;  // (turning a bare wall by the roll would change next to nothing)
  }
  Painter p(img, s);
  // Poster A (left): title, a salmon disc (off-pink), text.
  p.rect(118, 198, 522, 642, {170, 175, 178});
  p.rect(120, 200, 520, 640, {236, 238, 240});
  p.rect(140, 220, 500, 262, {120, 70, 40});
  p.circle(250, 380, 80, {105, 125, 240});  // salmon: hue ≈ 8°
  p.circle(250, 380, 40, {90, 160, 250});
  std::mt19937_64 trng(options.seed + 3);
  p.text_lines(350, 310, 150, 8, 22, trng, {70, 70, 70});
  p.text_lines(140, 490, 360, 6, 22, trng, {80, 80, 80});
  // Poster B (right): a bar chart with a magenta-purple bar (off-pink, hue ≈ 290°).
  p.rect(1378, 158, 1762, 602, {165, 168, 172});
  p.rect(1380, 160, 1760, 600, {240, 240, 238});
  p.line(1420, 560, 1730, 560, {40, 40, 40}, 3);
  p.line(1420, 560, 1420, 220, {40, 40, 40}, 3);
  const cv::Scalar bars[] = {
      {180, 110, 40}, {50, 140, 240}, {190, 60, 165}, {80, 160, 60}, {60, 60, 200}};
  const double heights[] = {210, 150, 290, 120, 240};
  for (int i = 0; i < 5; ++i) p.rect(1445 + i * 58, 560 - heights[i], 1485 + i * 58, 559, bars[i]);
  p.text_lines(1440, 180, 280, 1, 26, trng, {60, 60, 60});
  // Wall clock.
  p.circle(1180, 300, 62, {60, 60, 60});
  p.circle(1180, 300, 56, {235, 235, 235});
  p.line(1180, 300, 1180, 258, {30, 30, 30}, 4);
  p.line(1180, 300, 1212, 312, {30, 30, 30}, 4);
  // Bookshelf (right) with books, some off-pink (salmon, maroon, purple).
  p.rect(1290, 690, 1810, 962, {50, 75, 105});
  p.rect(1305, 705, 1795, 955, {70, 100, 135});
  const cv::Scalar books[] = {{150, 80, 40},  {40, 40, 150},  {100, 120, 230}, {60, 130, 60},
                              {160, 60, 150}, {40, 160, 200}, {90, 90, 90},    {200, 170, 120},
                              {50, 50, 120},  {120, 60, 40}};
  std::uniform_int_distribution<int> pick(0, 9);
  std::uniform_real_distribution<double> bw(22, 42), bh(130, 200);
  for (double x = 1310; x < 1780;) {
    const double w = bw(rng), h = bh(rng);
    p.rect(x, 950 - h, x + w, 950, books[pick(rng)]);
    x += w + 2;
  }
  // Plant (left): pot and leaves.
  p.rect(430, 860, 540, 960, {60, 90, 150});
  std::normal_distribution<double> leaf(0, 40);
  for (int i = 0; i < 14; ++i)
    p.ellipse(485 + leaf(rng), 800 + 0.8 * leaf(rng), 34, 14, 180 * std::abs(leaf(rng)) / 40,
              {40 + i * 3.0, 120 + i * 4.0, 50});
  // Blower (left): body, nozzle facing downwind at the ball's height, cable.
  p.rect(30, 790, 290, 960, {95, 100, 105});
  p.rect(40, 800, 280, 950, {120, 125, 130});
  p.rect(280, 822, 330, 922, {50, 52, 55});
  p.ellipse(330, 872, 14, 48, 0, {25, 25, 25});
  p.line(60, 955, 200, 1075, {30, 30, 30}, 6);
  // Desk.
  p.rect(0, 958, 1920, 1080, {95, 120, 140});
  p.rect(0, 958, 1920, 972, {120, 145, 165});
  // Mug on the desk (coral, off-pink, hue ≈ 10°).
  p.rect(1010, 890, 1080, 962, {90, 110, 225});
  p.ellipse(1090, 925, 18, 24, 0, {90, 110, 225});
  p.ellipse(1090, 925, 9, 14, 0, {95, 120, 140});
  // Stand and plank; the pivot (world origin) sits at the plank's lower edge.
  const Eigen::Vector2d pivot_unrolled =
      camera.principal_px +
      camera.focal_px * Eigen::Vector2d(0, camera.centre_m.z() / -camera.centre_m.y());
  const double px = pivot_unrolled.x() / s, py = pivot_unrolled.y() / s;  // design units
  p.rect(1828, py - 44, 1852, 960, {150, 150, 155});
  p.rect(1815, py - 52, 1865, py - 20, {70, 70, 75});
  p.rect(240, py - 42, 1860, py - 2, {55, 110, 165});
  for (int i = 0; i < 6; ++i)
    p.line(250, py - 36 + i * 6.5, 1850, py - 34 + i * 6.0, {45 + i * 3.0, 95 + i * 2.0, 150}, 1);
  p.rect(250, py - 4, 1850, py - 1, {40, 80, 125});
  p.rect(px - 9, py - 14, px + 9, py + 4, {200, 205, 205});  // tape over the pivot
  if (options.distractor) {
    shaded_ball(img, 700 * s, 936 * s, 26 * s);
    p.rect(430, 230, 492, 292, bgr(kBallPinkBgr) * 0.95);  // a pink sticky note
  }
  texture_wall(img, options.seed, s);
  if (camera.roll_deg != 0) {
    cv::Mat m(2, 3, CV_64F);
    const auto a = camera.roll_affine();
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 3; ++j) m.at<double>(i, j) = a(i, j);
    cv::Mat3b rolled;
    cv::warpAffine(img, rolled, m, img.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
    img = rolled;
  }
  return img;
}

}  // namespace windbob::synth
