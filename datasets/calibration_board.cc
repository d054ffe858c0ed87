#include "datasets/calibration_board.h"

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace windbob::synth {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kGridCols = 5, kGridRows = 4;  // cells the board's centre visits in turn
constexpr double kMarginSquares = 0.75;      // white border around the squares (detectors need it)
constexpr double kEdgeMarginPx = 4;          // the whole board stays this far inside the frame
constexpr float kBlack = 30, kWhite = 220, kWall = 95;
constexpr double kViewFps = 2;

// The pixel of a camera-frame point through the lens.
Eigen::Vector2d image_of(const PinholeCamera& cam, const Eigen::Vector3d& c) {
  const Eigen::Vector2d xy(c.x() / c.z(), c.y() / c.z());
  return cam.principal_px + cam.focal_px * cam.distortion.distort(xy);
}

// Board-frame outline of the printed sheet (squares plus white border).
std::vector<Eigen::Vector3d> sheet_corners(const BoardSpec& s) {
  const double lo = -(1 + kMarginSquares) * s.square_m;
  const double hx = (s.inner_cols + kMarginSquares) * s.square_m;
  const double hy = (s.inner_rows + kMarginSquares) * s.square_m;
  std::vector<Eigen::Vector3d> out;
  // Points along every edge, not only the four corners: a distorted edge bows.
  for (int k = 0; k <= 16; ++k) {
    const double a = k / 16.0;
    out.emplace_back(lo + a * (hx - lo), lo, 0);
    out.emplace_back(lo + a * (hx - lo), hy, 0);
    out.emplace_back(lo, lo + a * (hy - lo), 0);
    out.emplace_back(hx, lo + a * (hy - lo), 0);
  }
  return out;
}

bool inside(const PinholeCamera& cam, const Eigen::Vector2d& px) {
  return px.x() >= kEdgeMarginPx && px.y() >= kEdgeMarginPx &&
         px.x() <= cam.width_px - 1 - kEdgeMarginPx && px.y() <= cam.height_px - 1 - kEdgeMarginPx;
}

// The grey level of the board at board-frame (u, v), or the wall beyond it.
float pattern_at(const BoardSpec& s, double u, double v) {
  const double a = std::floor(u / s.square_m), b = std::floor(v / s.square_m);
  const double lo = -1 - kMarginSquares;
  const double hx = s.inner_cols + kMarginSquares, hy = s.inner_rows + kMarginSquares;
  const double us = u / s.square_m, vs = v / s.square_m;
  if (us < lo || vs < lo || us > hx || vs > hy) return kWall;
  if (a < -1 || b < -1 || a > s.inner_cols - 1 || b > s.inner_rows - 1) return kWhite;
  return (static_cast<long>(a + b) % 2 == 0) ? kBlack : kWhite;
}

}  // namespace

std::vector<Eigen::Vector3d> BoardTruth::object_points_m() const {
  std::vector<Eigen::Vector3d> out;
  for (int j = 0; j < spec.inner_rows; ++j)
    for (int i = 0; i < spec.inner_cols; ++i)
      out.emplace_back(i * spec.square_m, j * spec.square_m, 0);
  return out;
}

BoardTruth board_poses(const PinholeCamera& camera, const BoardSpec& spec) {
  if (spec.inner_cols < 3 || spec.inner_rows < 3 || spec.square_m <= 0 || spec.views < 1 ||
      spec.supersample < 1 ||
      !(spec.min_distance_m > 0 && spec.max_distance_m >= spec.min_distance_m))
    throw std::invalid_argument(
        "calibration board: impossible spec (at least 3×3 inner corners, "
        "square_m > 0, views ≥ 1, supersample ≥ 1, 0 < min ≤ max distance)");
  BoardTruth truth;
  truth.spec = spec;
  truth.camera = camera;
  std::mt19937_64 rng(spec.seed);
  std::uniform_real_distribution<double> unit(0, 1);
  const Eigen::Vector3d centre_b((spec.inner_cols - 1) * spec.square_m / 2,
                                 (spec.inner_rows - 1) * spec.square_m / 2, 0);
  const auto sheet = sheet_corners(spec);
  const auto objects = truth.object_points_m();
  for (int v = 0; v < spec.views; ++v) {
    const int cell = v % (kGridCols * kGridRows);
    bool placed = false;
    for (int attempt = 0; attempt < 500 && !placed; ++attempt) {
      // Later attempts move the target towards the middle: a corner cell
      // may only fit a far, flat board.
      const double shrink = 1.0 - 0.8 * attempt / 500.0;
      const double gx = (cell % kGridCols + unit(rng)) / kGridCols;
      const double gy = (cell / kGridCols + unit(rng)) / kGridRows;
      const Eigen::Vector2d target_px(camera.width_px * (0.5 + (gx - 0.5) * shrink),
                                      camera.height_px * (0.5 + (gy - 0.5) * shrink));
      const double depth_m =
          spec.min_distance_m + (spec.max_distance_m - spec.min_distance_m) * unit(rng);
      const double tx = (2 * unit(rng) - 1) * spec.max_tilt_deg * kDeg;
      const double ty = (2 * unit(rng) - 1) * spec.max_tilt_deg * kDeg;
      const double rz = (2 * unit(rng) - 1) * 20 * kDeg;
      const Eigen::Matrix3d r = (Eigen::AngleAxisd(rz, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(ty, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(tx, Eigen::Vector3d::UnitX()))
                                    .toRotationMatrix();
      const Eigen::Vector2d ray =
          camera.distortion.undistort((target_px - camera.principal_px) / camera.focal_px);
      const Eigen::Vector3d t = depth_m * Eigen::Vector3d(ray.x(), ray.y(), 1) - r * centre_b;
      bool ok = true;
      for (const auto& p : sheet) {
        const Eigen::Vector3d c = r * p + t;
        if (c.z() <= 0.05 || !inside(camera, image_of(camera, c))) {
          ok = false;
          break;
        }
      }
      if (!ok) continue;
      BoardView view;
      view.board_to_camera = r;
      view.translation_m = t;
      for (const auto& p : objects) view.corners_px.push_back(image_of(camera, r * p + t));
      truth.views.push_back(std::move(view));
      placed = true;
    }
    if (!placed)
      throw std::invalid_argument("calibration board: no pose of the board fits the " +
                                  std::to_string(camera.width_px) + "×" +
                                  std::to_string(camera.height_px) +
                                  " frame (make the board smaller or min_distance_m larger)");
  }
  return truth;
}

std::vector<Eigen::Vector2f> board_rays(const PinholeCamera& camera, int S) {
  std::vector<Eigen::Vector2f> rays;
  rays.reserve(static_cast<size_t>(camera.width_px) * camera.height_px * S * S);
  for (int y = 0; y < camera.height_px; ++y)
    for (int x = 0; x < camera.width_px; ++x)
      for (int sy = 0; sy < S; ++sy)
        for (int sx = 0; sx < S; ++sx) {
          // Pixel centres at integers: sub-pixel centres at (k + ½)/S − ½.
          const Eigen::Vector2d px(x + (sx + 0.5) / S - 0.5, y + (sy + 0.5) / S - 0.5);
          rays.push_back(camera.distortion.undistort((px - camera.principal_px) / camera.focal_px)
                             .cast<float>());
        }
  return rays;
}

cv::Mat1b render_board_view(const PinholeCamera& camera, const BoardSpec& spec,
                            const BoardView& view, const std::vector<Eigen::Vector2f>& rays) {
  const int S = spec.supersample;
  if (rays.size() != static_cast<size_t>(camera.width_px) * camera.height_px * S * S)
    throw std::invalid_argument(
        "render_board_view: the ray table is for another camera or supersampling");
  const Eigen::Vector2f* ray = rays.data();
  const Eigen::Vector3d n = view.board_to_camera.col(2);
  const double n_dot_t = n.dot(view.translation_m);
  const Eigen::Matrix3d to_board = view.board_to_camera.transpose();
  cv::Mat1b out(camera.height_px, camera.width_px);
  for (int y = 0; y < camera.height_px; ++y) {
    for (int x = 0; x < camera.width_px; ++x) {
      float sum = 0;
      for (int k = 0; k < S * S; ++k, ++ray) {
        {
          const Eigen::Vector3d d(ray->x(), ray->y(), 1);
          const double s = n_dot_t / n.dot(d);
          if (!(s > 0)) {
            sum += kWall;
            continue;
          }
          const Eigen::Vector3d b = to_board * (s * d - view.translation_m);
          sum += pattern_at(spec, b.x(), b.y());
        }
      }
      out(y, x) = cv::saturate_cast<uchar>(sum / (S * S));
    }
  }
  return out;
}

BoardTruth render_board_video(const PinholeCamera& camera, const BoardSpec& spec,
                              const std::string& video_path, const EncoderOptions& encoder) {
  BoardTruth truth = board_poses(camera, spec);
  VideoWriter video(video_path, camera.width_px, camera.height_px, static_cast<int>(kViewFps), 1,
                    encoder);
  std::mt19937_64 rng(spec.seed ^ 0xb0a4dULL);
  std::normal_distribution<float> noise(0, static_cast<float>(spec.sensor_noise));
  cv::Mat bgr, i420;
  const auto rays = board_rays(camera, spec.supersample);
  for (const BoardView& view : truth.views) {
    cv::Mat1b grey = render_board_view(camera, spec, view, rays);
    if (spec.sensor_noise > 0)
      for (auto& p : grey) p = cv::saturate_cast<uchar>(p + noise(rng));
    cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
    cv::cvtColor(bgr, i420, cv::COLOR_BGR2YUV_I420);
    video.write(i420);
  }
  video.finish();
  return truth;
}

nlohmann::json board_truth_to_json(const BoardTruth& t) {
  using nlohmann::json;
  json views = json::array();
  for (const BoardView& v : t.views) {
    json r = json::array(), c = json::array();
    for (int i = 0; i < 3; ++i)
      r.push_back({v.board_to_camera(i, 0), v.board_to_camera(i, 1), v.board_to_camera(i, 2)});
    for (const auto& p : v.corners_px) c.push_back({p.x(), p.y()});
    views.push_back(
        {{"board_to_camera", r},
         {"translation_m", {v.translation_m.x(), v.translation_m.y(), v.translation_m.z()}},
         {"corners_px", c}});
  }
  json objects = json::array();
  for (const auto& p : t.object_points_m()) objects.push_back({p.x(), p.y(), p.z()});
  return {{"format", "windbob-synth calibration board truth"},
          {"format_version", 1},
          {"board",
           {{"pattern", "chessboard"},
            {"inner_cols", t.spec.inner_cols},
            {"inner_rows", t.spec.inner_rows},
            {"square_m", t.spec.square_m},
            {"supersample", t.spec.supersample},
            {"seed", t.spec.seed}}},
          {"camera", t.camera.to_json()},
          {"object_points_m", objects},
          {"frame_per_view", true},
          {"image_convention", "pixel (0, 0) is the centre of the top-left pixel; x right, y down"},
          {"views", views}};
}

void write_board_truth(const BoardTruth& truth, const std::string& path) {
  std::ofstream f(path);
  f << board_truth_to_json(truth).dump() << '\n';
  if (!f.flush()) throw std::runtime_error(path + ": cannot write the board truth");
}

}  // namespace windbob::synth
