// The synthetic lens and the calibration board against OpenCV as the oracle:
// cv::projectPoints with the truth's K and distortion must land on the
// generator's own projections, cv::findChessboardCorners must find the rendered
// board's corners where the truth says, and without a lens nothing changes.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

#include "datasets/calibration_board.h"
#include "datasets/frame_renderer.h"
#include "datasets/generate.h"
#include "datasets/scene.h"

namespace windbob::synth {
namespace {

// A cheap webcam's lens at 640×360: strong barrel distortion.
LensDistortion webcam_lens() {
  LensDistortion d;
  d.k1 = -0.3;
  d.k2 = 0.1;
  d.p1 = 1e-3;
  d.p2 = 1e-3;
  return d;
}

CampaignSpec lens_spec() {
  CampaignSpec s;
  s.scale = 1.0 / 3.0;  // 640×360
  s.duration_s = 4;
  s.lens_distortion = webcam_lens();
  RunSpec wind;
  wind.id = "t70";
  wind.throttle_pct = 70;
  wind.wind_m_s = 6.7;
  s.runs = {CampaignSpec::default_runs().front(), wind};
  return s;
}

// K and the distortion vector as truth.json gives them.
void opencv_camera(const nlohmann::json& camera, cv::Mat& k, cv::Mat& dist) {
  k = cv::Mat::zeros(3, 3, CV_64F);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) k.at<double>(i, j) = camera["camera_matrix"][i][j].get<double>();
  const auto& d = camera["distortion"];
  dist = (cv::Mat_<double>(1, 5) << d["k1"].get<double>(), d["k2"].get<double>(),
          d["p1"].get<double>(), d["p2"].get<double>(), d["k3"].get<double>());
}

TEST(SynthLens, NoDistortionLeavesTheProjectionAndTheDiscAsThePinholeMadeThem) {
  CampaignSpec spec = lens_spec();
  spec.lens_distortion = {};
  const PinholeCamera cam = campaign_camera(spec);
  const RunTruth truth = simulate_run(spec, 1);
  for (const FrameTruth& f : truth.frames) {
    const Eigen::Vector3d c = cam.to_camera(f.p_m);
    // Bit for bit the pinhole formula the generator has always used.
    const Eigen::Vector2d pinhole =
        cam.principal_px + cam.focal_px * Eigen::Vector2d(c.x() / c.z(), c.y() / c.z());
    ASSERT_EQ(f.centre_px.x(), pinhole.x());
    ASSERT_EQ(f.centre_px.y(), pinhole.y());
    ASSERT_EQ(f.radius_px, cam.sphere_radius_px(f.p_m, 0.02));
  }
  EXPECT_EQ(cam.to_json()["model"], "pinhole, no distortion");
  EXPECT_FALSE(truth_to_json(spec, {truth})["runs"][0]["frames"].contains("ideal_cx_px"));
}

TEST(SynthLens, OpenCVProjectsTheBallWhereTheGeneratorDoes) {
  const CampaignSpec spec = lens_spec();
  std::vector<RunTruth> runs = {simulate_run(spec, 0), simulate_run(spec, 1)};
  const nlohmann::json truth = truth_to_json(spec, runs);
  cv::Mat k, dist;
  opencv_camera(truth["camera"], k, dist);
  const PinholeCamera cam = campaign_camera(spec);
  // World → camera as OpenCV's rvec/tvec: X_c = R X + t with t = −R·centre.
  cv::Mat r, rvec, tvec;
  cv::eigen2cv(cam.world_to_camera, r);
  cv::Rodrigues(r, rvec);
  const Eigen::Vector3d t = -cam.world_to_camera * cam.centre_m;
  tvec = (cv::Mat_<double>(3, 1) << t.x(), t.y(), t.z());
  double worst_px = 0, largest_shift_px = 0;
  for (size_t ri = 0; ri < runs.size(); ++ri) {
    const auto& fr = truth["runs"][ri]["frames"];
    std::vector<cv::Point3d> world;
    for (const FrameTruth& f : runs[ri].frames) world.emplace_back(f.p_m.x(), f.p_m.y(), f.p_m.z());
    std::vector<cv::Point2d> image;
    cv::projectPoints(world, rvec, tvec, k, dist, image);
    for (size_t i = 0; i < image.size(); ++i) {
      const double dx = image[i].x - fr["cx_px"][i].get<double>();
      const double dy = image[i].y - fr["cy_px"][i].get<double>();
      worst_px = std::max(worst_px, std::hypot(dx, dy));
      largest_shift_px =
          std::max(largest_shift_px,
                   std::hypot(fr["cx_px"][i].get<double>() - fr["ideal_cx_px"][i].get<double>(),
                              fr["cy_px"][i].get<double>() - fr["ideal_cy_px"][i].get<double>()));
    }
  }
  EXPECT_LE(worst_px, 1e-6);
  // And the lens matters here: the ball is moved by pixels, not hundredths.
  EXPECT_GT(largest_shift_px, 3.0);
}

TEST(SynthLens, OpenCVProjectsTheBoardCornersWhereTheGeneratorDoes) {
  const PinholeCamera cam = campaign_camera(lens_spec());
  BoardSpec board;
  board.views = 20;
  const BoardTruth truth = board_poses(cam, board);
  const nlohmann::json j = board_truth_to_json(truth);
  cv::Mat k, dist;
  opencv_camera(j["camera"], k, dist);
  std::vector<cv::Point3d> objects;
  for (const auto& p : j["object_points_m"])
    objects.emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
  double worst_px = 0;
  for (const auto& v : j["views"]) {
    cv::Mat r(3, 3, CV_64F), rvec;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) r.at<double>(a, b) = v["board_to_camera"][a][b].get<double>();
    cv::Rodrigues(r, rvec);
    const cv::Mat tvec = (cv::Mat_<double>(3, 1) << v["translation_m"][0].get<double>(),
                          v["translation_m"][1].get<double>(), v["translation_m"][2].get<double>());
    std::vector<cv::Point2d> image;
    cv::projectPoints(objects, rvec, tvec, k, dist, image);
    for (size_t i = 0; i < image.size(); ++i)
      worst_px = std::max(worst_px, std::hypot(image[i].x - v["corners_px"][i][0].get<double>(),
                                               image[i].y - v["corners_px"][i][1].get<double>()));
  }
  EXPECT_LE(worst_px, 1e-6);
  // Every pose is inside the frame and the poses reach its corners.
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (const BoardView& v : truth.views)
    for (const auto& p : v.corners_px) {
      min_x = std::min(min_x, p.x()), max_x = std::max(max_x, p.x());
      min_y = std::min(min_y, p.y()), max_y = std::max(max_y, p.y());
    }
  EXPECT_GE(min_x, 0);
  EXPECT_LE(max_x, cam.width_px - 1);
  EXPECT_LT(min_x, 0.08 * cam.width_px) << min_x;
  EXPECT_GT(max_x, 0.92 * cam.width_px) << max_x;
  EXPECT_LT(min_y, 0.12 * cam.height_px) << min_y;
  EXPECT_GT(max_y, 0.88 * cam.height_px) << max_y;
}

// The rendered pixels: OpenCV's own chessboard detector with sub-pixel
// refinement must find the corners where the truth projects them.
TEST(SynthLens, ChessboardDetectorFindsTheRenderedCornersAtTheTruth) {
  const PinholeCamera cam = campaign_camera(lens_spec());
  BoardSpec board;
  board.views = 6;
  const BoardTruth truth = board_poses(cam, board);
  const auto rays = board_rays(cam, board.supersample);
  double sum_sq = 0;
  int n = 0;
  for (const BoardView& v : truth.views) {
    const cv::Mat1b img = render_board_view(cam, board, v, rays);
    std::vector<cv::Point2f> found;
    ASSERT_TRUE(
        cv::findChessboardCorners(img, {board.inner_cols, board.inner_rows}, found,
                                  cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
        << "view " << (&v - truth.views.data());
    cv::cornerSubPix(img, found, {5, 5}, {-1, -1},
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4));
    ASSERT_EQ(found.size(), v.corners_px.size());
    // The detector may start at either end of the board.
    const bool reversed =
        std::hypot(found[0].x - v.corners_px[0].x(), found[0].y - v.corners_px[0].y()) >
        std::hypot(found.back().x - v.corners_px[0].x(), found.back().y - v.corners_px[0].y());
    for (size_t i = 0; i < found.size(); ++i) {
      const auto& t = v.corners_px[reversed ? found.size() - 1 - i : i];
      sum_sq += std::pow(found[i].x - t.x(), 2) + std::pow(found[i].y - t.y(), 2);
      ++n;
    }
  }
  EXPECT_LE(std::sqrt(sum_sq / n), 0.1);
}

// The ball through the lens: the rendered mask's centroid is the distorted
// centre, and the disc approximation (camera.h, drawn_radius_px) is bounded by
// distorting the pinhole outline exactly and taking its area centroid.
TEST(SynthLens, DistortedDiscStaysOnTheDistortedCentre) {
  const CampaignSpec spec = lens_spec();
  const PinholeCamera cam = campaign_camera(spec);
  double worst_outline_px = 0;
  for (double u = 20; u < cam.width_px; u += 60) {
    for (double v = 20; v < cam.height_px; v += 40) {
      // A ball in the swing plane imaged (through the lens) at about (u, v).
      const Eigen::Vector2d xy =
          cam.distortion.undistort((Eigen::Vector2d(u, v) - cam.principal_px) / cam.focal_px);
      const double depth = std::abs(cam.centre_m.y());
      const Eigen::Vector3d c_cam(xy.x() * depth, xy.y() * depth, depth);
      const Eigen::Vector3d p = cam.world_to_camera.transpose() * c_cam + cam.centre_m;
      const Eigen::Vector2d ideal = cam.project_ideal(p);
      const double r = cam.sphere_radius_px(p, 0.02);
      // Polygon area centroid of the distorted outline.
      const int n = 720;
      std::vector<Eigen::Vector2d> q;
      for (int i = 0; i < n; ++i) {
        const double a = 2 * std::numbers::pi * i / n;
        const Eigen::Vector2d e = ideal + r * Eigen::Vector2d(std::cos(a), std::sin(a));
        q.push_back(cam.principal_px +
                    cam.focal_px * cam.distortion.distort((e - cam.principal_px) / cam.focal_px));
      }
      double area = 0;
      Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
      for (int i = 0; i < n; ++i) {
        const auto& a = q[i];
        const auto& b = q[(i + 1) % n];
        const double cross = a.x() * b.y() - b.x() * a.y();
        area += cross / 2;
        centroid += (a + b) * cross / 6;
      }
      centroid /= area;
      worst_outline_px = std::max(worst_outline_px, (centroid - cam.project(p)).norm());
      EXPECT_NEAR(std::sqrt(std::abs(area) / std::numbers::pi), cam.drawn_radius_px(p, 0.02),
                  0.01 * r);
    }
  }
  EXPECT_LE(worst_outline_px, 0.05);

  const RunTruth truth = simulate_run(spec, 0);
  FrameRenderer renderer(paint_background(cam, {}), {});
  double worst = 0;
  for (size_t k = 0; k < truth.frames.size(); k += 3) {
    renderer.render(frame_content(spec, cam, truth, k));
    worst =
        std::max(worst, (alpha_centroid_px(renderer.ball()) - truth.frames[k].centre_px).norm());
  }
  EXPECT_LE(worst, 0.2);
}

}  // namespace
}  // namespace windbob::synth
