#include "pipeline/video/test_clip.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace windbob::video::testing {

namespace {

cv::Mat make_background(const ClipSpec& s, cv::RNG& rng) {
  cv::Mat bg(s.height, s.width, CV_32FC3);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const float g = 90.f + 60.f * x / s.width + 30.f * y / s.height;
      bg.at<cv::Vec3f>(y, x) = cv::Vec3f(g * 0.95f, g, g * 1.02f);
    }
  if (s.clutter) {
    // Off-pink objects: red, orange, purple, skin, brown, blue, green.
    const cv::Scalar colours[] = {{30, 30, 200}, {0, 140, 255},  {150, 40, 110}, {140, 170, 220},
                                  {40, 70, 120}, {200, 120, 40}, {60, 160, 60},  {200, 60, 110}};
    const cv::Rect area =
        s.clutter_area.empty() ? cv::Rect(0, 0, s.width, s.height) : s.clutter_area;
    for (int i = 0; i < 14; ++i) {
      const cv::Scalar c = colours[i % 8];
      const cv::Point p(area.x + rng.uniform(0, area.width), area.y + rng.uniform(0, area.height));
      if (i % 2) {
        cv::circle(bg, p, rng.uniform(8, 30), c, cv::FILLED, cv::LINE_AA);
      } else {
        cv::rectangle(bg, cv::Rect(p.x, p.y, rng.uniform(15, 80), rng.uniform(15, 80)), c,
                      cv::FILLED);
      }
    }
  }
  if (s.pink_distractor) {
    const int w = std::max(12, s.width / 10), h = std::max(6, s.height / 40);
    cv::rectangle(bg, cv::Rect(s.width / 12, s.height / 8, w, h), s.ball_bgr, cv::FILLED);
  }
  return bg;
}

// Colour of the ball's surface at (dx, dy) from its centre, in units of r:
// Lambertian shading lit from the upper left plus a white specular glare.
cv::Vec3f ball_colour(const cv::Scalar& base, double dx, double dy) {
  const double dz = std::sqrt(std::max(0.0, 1 - dx * dx - dy * dy));
  const double lx = -0.45, ly = -0.55, lz = 0.70;  // unit light direction (approximately)
  const double lambert = std::max(0.0, dx * lx + dy * ly + dz * lz);
  const double shade = 0.55 + 0.45 * lambert;
  const double gx = dx + 0.35, gy = dy + 0.4;
  const double glare = std::exp(-(gx * gx + gy * gy) / (2 * 0.08 * 0.08));
  cv::Vec3f c;
  for (int k = 0; k < 3; ++k)
    c[k] = static_cast<float>(base[k] * shade * (1 - glare) + 250 * glare);
  return c;
}

// 14 cells of kCodeCell px in a row: a white and a black marker, then 12 bits
// (most significant first) white for 1.
constexpr int kCodeCell = 6, kCodeBits = 12, kCodeX = 3, kCodeY = 3;

void draw_frame_code(cv::Mat& bgr, int k) {
  for (int c = 0; c < kCodeBits + 2; ++c) {
    const bool white = c == 0 || (c >= 2 && ((k >> (kCodeBits - 1 - (c - 2))) & 1));
    cv::rectangle(bgr, cv::Rect(kCodeX + c * kCodeCell, kCodeY, kCodeCell, kCodeCell),
                  white ? cv::Scalar(255, 255, 255) : cv::Scalar(0, 0, 0), cv::FILLED);
  }
}

}  // namespace

int read_frame_code(const cv::Mat& y) {
  if (y.cols < kCodeX + (kCodeBits + 2) * kCodeCell || y.rows < kCodeY + kCodeCell) return -1;
  const auto cell = [&](int c) {
    return cv::mean(
        y(cv::Rect(kCodeX + c * kCodeCell + 1, kCodeY + 1, kCodeCell - 2, kCodeCell - 2)))[0];
  };
  const double white = cell(0), black = cell(1);
  if (white - black < 100) return -1;
  int k = 0;
  for (int c = 2; c < kCodeBits + 2; ++c) {
    const double v = cell(c);
    // Each cell near one of the markers, or it is not a code.
    if (std::min(std::abs(v - white), std::abs(v - black)) > 0.25 * (white - black)) return -1;
    k = 2 * k + (v > 0.5 * (white + black));
  }
  return k;
}

ClipTruth render_clip(const ClipSpec& s, const std::function<void(int, const cv::Mat&)>& sink) {
  cv::RNG rng(s.seed);
  const cv::Mat background = make_background(s, rng);
  ClipTruth truth;
  const double r = s.radius_px;
  const int ss = 4;  // supersamples per axis
  cv::Mat frame, out;
  for (int k = 0; k < s.n_frames; ++k) {
    const double t =
        s.frame_times_s.empty() ? k / s.fps : s.frame_times_s.at(static_cast<size_t>(k));
    const cv::Point2d c = s.centre_px(t);
    truth.t_s.push_back(t);
    truth.centre_px.push_back(c);
    // Motion blur: sub-exposure positions around the frame time.
    const int n_sub = 9;
    std::vector<cv::Point2d> pos;
    for (int j = 0; j < n_sub; ++j) {
      const double tau = (j + 0.5) / n_sub - 0.5;
      pos.push_back(s.centre_px(t + tau * s.exposure_fraction / s.fps));
    }
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (const auto& p : pos) {
      x0 = std::min(x0, p.x - r - 2);
      y0 = std::min(y0, p.y - r - 2);
      x1 = std::max(x1, p.x + r + 2);
      y1 = std::max(y1, p.y + r + 2);
    }
    frame = background.clone();
    const cv::Rect box =
        cv::Rect(cv::Point(static_cast<int>(std::floor(x0)), static_cast<int>(std::floor(y0))),
                 cv::Point(static_cast<int>(std::ceil(x1)), static_cast<int>(std::ceil(y1)))) &
        cv::Rect(0, 0, s.width, s.height);
    for (int y = box.y; y < box.br().y; ++y)
      for (int x = box.x; x < box.br().x; ++x) {
        cv::Vec3f acc(0, 0, 0);
        double cover = 0;
        for (const auto& p : pos)
          for (int sy = 0; sy < ss; ++sy)
            for (int sx = 0; sx < ss; ++sx) {
              // Pixel (x, y) covers [x - 0.5, x + 0.5): OpenCV's pixel-centre convention.
              const double px = x - 0.5 + (sx + 0.5) / ss, py = y - 0.5 + (sy + 0.5) / ss;
              const double dx = (px - p.x) / r, dy = (py - p.y) / r;
              if (dx * dx + dy * dy < 1) {
                acc += ball_colour(s.ball_bgr, dx, dy);
                cover += 1;
              }
            }
        if (cover > 0) {
          const double n = static_cast<double>(pos.size()) * ss * ss;
          cv::Vec3f& px = frame.at<cv::Vec3f>(y, x);
          px = px * static_cast<float>(1 - cover / n) + acc * static_cast<float>(1 / n);
        }
      }
    const bool inside = c.x - r >= 0 && c.y - r >= 0 && c.x + r < s.width && c.y + r < s.height;
    bool behind = false;
    if (!s.occluder.empty()) {
      cv::rectangle(frame, s.occluder, cv::Scalar(70, 75, 80), cv::FILLED);
      // Any part of the ball, at any moment of the exposure, behind the post.
      const cv::Rect2d o(s.occluder.x - 0.5, s.occluder.y - 0.5, s.occluder.width,
                         s.occluder.height);
      for (const auto& p : pos) {
        const double nx = std::clamp(p.x, o.x, o.x + o.width),
                     ny = std::clamp(p.y, o.y, o.y + o.height);
        behind = behind || std::hypot(p.x - nx, p.y - ny) < r;
      }
    }
    truth.fully_visible.push_back(inside && !behind);
    truth.hidden.push_back(!inside || behind);
    cv::Mat noise(frame.size(), CV_32FC3);
    rng.fill(noise, cv::RNG::NORMAL, 0, s.noise_sigma);
    frame += noise;
    frame.convertTo(out, CV_8UC3);
    if (s.frame_code) draw_frame_code(out, k);
    sink(k, out);
  }
  return truth;
}

ClipTruth write_mp4(const ClipSpec& s, const std::string& path, int crf, bool faststart) {
  const std::string cmd = "ffmpeg -loglevel error -y -f rawvideo -pix_fmt bgr24 -s " +
                          std::to_string(s.width) + "x" + std::to_string(s.height) + " -r " +
                          std::to_string(s.fps) + " -i - -c:v libx264 -preset veryfast -crf " +
                          std::to_string(crf) + " -pix_fmt yuv420p " +
                          (faststart ? "-movflags +faststart " : "") + "'" + path + "'";
  FILE* pipe = popen(cmd.c_str(), "w");
  if (!pipe) throw std::runtime_error("cannot run ffmpeg");
  const ClipTruth truth = render_clip(s, [&](int, const cv::Mat& bgr) {
    for (int y = 0; y < bgr.rows; ++y) std::fwrite(bgr.ptr(y), 1, bgr.cols * 3, pipe);
  });
  if (pclose(pipe) != 0) throw std::runtime_error("ffmpeg failed encoding " + path);
  return truth;
}

ClipTruth write_video(const ClipSpec& s, const std::string& path,
                      const synth::EncoderOptions& options) {
  const int rot = options.display_rotation_cw_deg;
  const bool quarter = rot == 90 || rot == 270;
  const int stored_w = quarter ? s.height : s.width, stored_h = quarter ? s.width : s.height;
  // Rational nominal rate: 30 -> 30/1, 29.97 -> 30000/1001.
  const int fps_den = std::abs(s.fps - std::round(s.fps)) < 1e-9 ? 1 : 1001;
  const int fps_num = static_cast<int>(std::lround(s.fps * fps_den));
  synth::VideoWriter writer(path, stored_w, stored_h, fps_num, fps_den, options);
  cv::Mat stored, i420;
  const ClipTruth truth = render_clip(s, [&](int k, const cv::Mat& bgr) {
    // What the sensor recorded: the shown picture turned back.
    if (rot == 90)
      cv::rotate(bgr, stored, cv::ROTATE_90_COUNTERCLOCKWISE);
    else if (rot == 180)
      cv::rotate(bgr, stored, cv::ROTATE_180);
    else if (rot == 270)
      cv::rotate(bgr, stored, cv::ROTATE_90_CLOCKWISE);
    else
      stored = bgr;
    cv::cvtColor(stored, i420, cv::COLOR_BGR2YUV_I420);
    if (s.frame_times_s.empty())
      writer.write(i420);
    else
      writer.write_at(i420, s.frame_times_s.at(static_cast<size_t>(k)) - s.frame_times_s.front());
  });
  writer.finish();
  return truth;
}

ClipTruth write_png_sequence(const ClipSpec& s, const std::string& dir) {
  std::filesystem::create_directories(dir);
  return render_clip(s, [&](int k, const cv::Mat& bgr) {
    cv::imwrite(dir + fmt::format("/frame_{:05}.png", k), bgr);
  });
}

std::function<cv::Point2d(double)> pendulum_path(cv::Point2d pivot, double length_px,
                                                 double amplitude_rad, double period_s,
                                                 double rest_s) {
  return [=](double t) {
    const double theta =
        t < rest_s ? 0.0 : amplitude_rad * std::sin(2 * M_PI * (t - rest_s) / period_s);
    return cv::Point2d(pivot.x + length_px * std::sin(theta),
                       pivot.y + length_px * std::cos(theta));
  };
}

}  // namespace windbob::video::testing

#include <fstream>
#include <random>

#include "pipeline/video/test_files.h"

namespace windbob::video::testing {

void truncate_copy(const std::string& from, const std::string& to, double fraction) {
  std::ifstream in(from, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream out(to, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size() * fraction));
}

void write_garbage(const std::string& path, size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  for (size_t i = 0; i < n; ++i) out.put(static_cast<char>(rng() & 0xff));
}

}  // namespace windbob::video::testing
