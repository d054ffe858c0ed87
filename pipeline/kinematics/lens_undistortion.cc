#include "pipeline/kinematics/lens_undistortion.h"

#include <opencv2/calib3d.hpp>

namespace windbob::kinematics {

namespace {
// OpenCV's default stops after 5 fixed-point steps: at a 640×360 frame's corner
// with k1 = −0.3 that leaves ~1e-2 px. Iterate to a far smaller error instead.
const cv::TermCriteria kCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-12);
}  // namespace

LensUndistortion::LensUndistortion(const campaign::CameraCalibration& camera) : camera_(camera) {
  ideal_.focal_px = camera.square_focal_px();
  ideal_.principal_px = {camera.cx_px, camera.cy_px};
}

std::vector<Eigen::Vector2d> LensUndistortion::undistort_all(
    const std::vector<Eigen::Vector2d>& px) const {
  if (px.empty()) return {};
  std::vector<cv::Point2d> in, out;
  in.reserve(px.size());
  for (const auto& p : px) in.emplace_back(p.x(), p.y());
  const cv::Mat k = (cv::Mat_<double>(3, 3) << camera_.fx_px, 0, camera_.cx_px, 0, camera_.fy_px,
                     camera_.cy_px, 0, 0, 1);
  const cv::Mat p = (cv::Mat_<double>(3, 3) << ideal_.focal_px, 0, camera_.cx_px, 0,
                     ideal_.focal_px, camera_.cy_px, 0, 0, 1);
  const cv::Mat d(camera_.distortion, true);
  if (camera_.fisheye)
    cv::fisheye::undistortPoints(in, out, k, d, cv::noArray(), p);
  else
    cv::undistortPoints(in, out, k, d, cv::noArray(), p, kCriteria);
  std::vector<Eigen::Vector2d> r;
  r.reserve(out.size());
  for (const auto& q : out) r.emplace_back(q.x, q.y);
  return r;
}

Eigen::Vector2d LensUndistortion::undistort(const Eigen::Vector2d& px) const {
  return undistort_all({px}).front();
}

void LensUndistortion::undistort_track(RunTrack& track) const {
  // Per seen sample: its centre, a point one radius further out radially, and
  // one a radius aside (tangentially), all mapped in one call.
  std::vector<Eigen::Vector2d> pts;
  const Eigen::Vector2d c0 = ideal_.principal_px;
  for (const BallSample& s : track.samples) {
    if (!s.seen) continue;
    const Eigen::Vector2d c(s.x_px, s.y_px);
    const Eigen::Vector2d off = c - c0;
    const Eigen::Vector2d radial =
        off.norm() > 1e-9 ? Eigen::Vector2d(off.normalized()) : Eigen::Vector2d(1, 0);
    const Eigen::Vector2d tangential(-radial.y(), radial.x());
    pts.push_back(c);
    pts.push_back(c + s.radius_px * radial);
    pts.push_back(c + s.radius_px * tangential);
  }
  const auto mapped = undistort_all(pts);
  size_t i = 0;
  for (BallSample& s : track.samples) {
    if (!s.seen) continue;
    const Eigen::Vector2d& c = mapped[i];
    if (s.radius_px > 0)
      s.radius_px = 0.5 * ((mapped[i + 1] - c).norm() + (mapped[i + 2] - c).norm());
    s.x_px = c.x();
    s.y_px = c.y();
    i += 3;
  }
}

}  // namespace windbob::kinematics
