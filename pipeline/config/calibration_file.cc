#include "pipeline/config/calibration_file.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <opencv2/core.hpp>

#include "pipeline/core/error.h"

namespace windbob::campaign {

double CameraCalibration::square_focal_px() const { return std::sqrt(fx_px * fy_px); }

bool CameraCalibration::has_distortion() const {
  for (double d : distortion)
    if (d != 0) return true;
  return false;
}

std::string distortion_length_problem(size_t n, bool fisheye) {
  if (fisheye)
    return n == 4 ? "" : "a fisheye model has 4 coefficients (k1..k4), got " + std::to_string(n);
  if (n == 4 || n == 5 || n == 8 || n == 12 || n == 14) return "";
  return "expected 4, 5, 8, 12 or 14 coefficients (k1, k2, p1, p2[, k3, ...]), got " +
         std::to_string(n);
}

namespace {

cv::Mat read_matrix(const cv::FileStorage& fs, const std::string& path, const std::string& key) {
  const cv::FileNode node = fs[key];
  if (node.empty()) throw InputError(path, key, "missing");
  cv::Mat m;
  try {
    node >> m;
  } catch (const cv::Exception&) {
    m.release();
  }
  if (m.empty())
    throw InputError(path, key,
                     "expected an OpenCV matrix (!!opencv-matrix with rows, cols, dt, data)");
  m.convertTo(m, CV_64F);
  return m;
}

int read_size(const cv::FileStorage& fs, const std::string& path, const std::string& key) {
  const cv::FileNode node = fs[key];
  if (node.empty()) throw InputError(path, key, "missing");
  if (!node.isInt() || static_cast<int>(node) <= 0)
    throw InputError(path, key, "expected a positive integer");
  return static_cast<int>(node);
}

}  // namespace

CameraCalibration read_calibration_file(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw InputError(path, "", "calibration file not found");
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw InputError(path, "",
                     std::string("not an OpenCV calibration file (YAML or XML): ") + e.what());
  }
  if (!fs.isOpened()) throw InputError(path, "", "not an OpenCV calibration file (YAML or XML)");
  CameraCalibration c;
  c.image_width_px = read_size(fs, path, "image_width");
  c.image_height_px = read_size(fs, path, "image_height");
  const cv::Mat k = read_matrix(fs, path, "camera_matrix");
  if (k.rows != 3 || k.cols != 3) throw InputError(path, "camera_matrix", "expected a 3×3 matrix");
  c.fx_px = k.at<double>(0, 0);
  c.fy_px = k.at<double>(1, 1);
  c.cx_px = k.at<double>(0, 2);
  c.cy_px = k.at<double>(1, 2);
  if (!(c.fx_px > 0 && c.fy_px > 0))
    throw InputError(path, "camera_matrix",
                     "expected positive focal lengths fx, fy on the diagonal");
  if (k.at<double>(0, 1) != 0 || k.at<double>(1, 0) != 0 || k.at<double>(2, 0) != 0 ||
      k.at<double>(2, 1) != 0 || k.at<double>(2, 2) != 1)
    throw InputError(path, "camera_matrix", "expected [fx 0 cx; 0 fy cy; 0 0 1] (no skew)");
  const cv::FileNode model = fs["distortion_model"];
  if (!model.empty()) {
    const std::string m = model.isString() ? static_cast<std::string>(model) : "";
    if (m != "pinhole" && m != "fisheye")
      throw InputError(path, "distortion_model", "expected \"pinhole\" or \"fisheye\"");
    c.fisheye = m == "fisheye";
  }
  const cv::Mat d = read_matrix(fs, path, "distortion_coefficients");
  if (d.rows != 1 && d.cols != 1)
    throw InputError(path, "distortion_coefficients", "expected a 1×N or N×1 matrix");
  for (int i = 0; i < static_cast<int>(d.total()); ++i) c.distortion.push_back(d.at<double>(i));
  if (const std::string p = distortion_length_problem(c.distortion.size(), c.fisheye); !p.empty())
    throw InputError(path, "distortion_coefficients", p);
  for (double v : c.distortion)
    if (!std::isfinite(v)) throw InputError(path, "distortion_coefficients", "not a finite number");
  const cv::FileNode rms = fs["avg_reprojection_error"];
  if (!rms.empty() && rms.isReal()) c.rms_px = static_cast<double>(rms);
  return c;
}

void write_calibration_file(const std::string& path, const CameraCalibration& c) {
  cv::FileStorage fs(path, cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw std::runtime_error(path + ": cannot open for writing");
  fs << "image_width" << c.image_width_px;
  fs << "image_height" << c.image_height_px;
  const cv::Mat k = (cv::Mat_<double>(3, 3) << c.fx_px, 0, c.cx_px, 0, c.fy_px, c.cy_px, 0, 0, 1);
  fs << "camera_matrix" << k;
  fs << "distortion_model" << (c.fisheye ? "fisheye" : "pinhole");
  fs << "distortion_coefficients" << cv::Mat(c.distortion, true).reshape(1, 1);
  if (c.rms_px) fs << "avg_reprojection_error" << *c.rms_px;
  fs.release();
}

}  // namespace windbob::campaign
