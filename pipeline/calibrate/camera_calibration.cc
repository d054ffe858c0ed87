#include "pipeline/calibrate/camera_calibration.h"

#include <cmath>
#include <stdexcept>

#include <opencv2/calib3d.hpp>

namespace windbob::calibrate {

namespace {

double rms(const std::vector<cv::Point2f>& seen, const std::vector<cv::Point2d>& projected) {
  double sq = 0;
  for (size_t i = 0; i < seen.size(); ++i)
    sq += std::pow(seen[i].x - projected[i].x, 2) + std::pow(seen[i].y - projected[i].y, 2);
  return std::sqrt(sq / static_cast<double>(seen.size()));
}

}  // namespace

CameraCalibrationResult calibrate_camera(const std::vector<BoardView>& views,
                                         const BoardGeometry& board, cv::Size image_size,
                                         const CalibrationOptions& options) {
  if (views.size() < 3)
    throw std::runtime_error("calibration needs the whole board in at least 3 views, found it in " +
                             std::to_string(views.size()));
  const std::vector<cv::Point3f> object = board.object_points_m();
  std::vector<std::vector<cv::Point3f>> objects(views.size(), object);
  std::vector<std::vector<cv::Point2f>> images;
  for (const BoardView& v : views) images.push_back(v.corners_px);

  CameraCalibrationResult out;
  campaign::CameraCalibration& c = out.camera;
  c.image_width_px = image_size.width;
  c.image_height_px = image_size.height;
  c.fisheye = options.fisheye;
  cv::Mat k, d;
  std::vector<cv::Mat> rvecs, tvecs;
  const auto criteria =
      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 200, 1e-12);
  double total_rms = 0;
  if (options.fisheye) {
    std::vector<cv::Mat> r, t;
    total_rms =
        cv::fisheye::calibrate(objects, images, image_size, k, d, r, t,
                               cv::fisheye::CALIB_RECOMPUTE_EXTRINSIC | cv::fisheye::CALIB_FIX_SKEW,
                               criteria);
    rvecs = r;
    tvecs = t;
  } else {
    const int flags = options.estimate_k3 ? 0 : cv::CALIB_FIX_K3;
    total_rms =
        cv::calibrateCamera(objects, images, image_size, k, d, rvecs, tvecs, flags, criteria);
  }
  c.fx_px = k.at<double>(0, 0);
  c.fy_px = k.at<double>(1, 1);
  c.cx_px = k.at<double>(0, 2);
  c.cy_px = k.at<double>(1, 2);
  for (int i = 0; i < static_cast<int>(d.total()); ++i) c.distortion.push_back(d.at<double>(i));
  if (!options.fisheye)
    c.distortion.resize(options.estimate_k3 ? 5 : 4);  // k3 fixed at 0: not written
  c.rms_px = total_rms;
  const std::vector<cv::Point3d> object_d(object.begin(), object.end());
  for (size_t i = 0; i < views.size(); ++i) {
    std::vector<cv::Point2d> projected;
    if (options.fisheye)
      cv::fisheye::projectPoints(object_d, projected, rvecs[i], tvecs[i], k, d);
    else
      cv::projectPoints(object_d, rvecs[i], tvecs[i], k, d, projected);
    out.view_rms_px.push_back(rms(views[i].corners_px, projected));
  }
  return out;
}

}  // namespace windbob::calibrate
