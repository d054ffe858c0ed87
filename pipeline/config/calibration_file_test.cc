// OpenCV calibration files: what OpenCV itself writes is read back (the oracle
// is cv::FileStorage writing the sample's keys), windbob's writer round-trips,
// a malformed file names the file and the key, and the manifest takes its
// intrinsics from one.

#include "pipeline/config/calibration_file.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "pipeline/config/manifest.h"
#include "pipeline/core/error.h"

namespace windbob::campaign {
namespace {

namespace fs = std::filesystem;

class CalibrationFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("windbob_calfile_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "free.mp4") << "x";
  }
  void TearDown() override { fs::remove_all(dir_); }
  // What OpenCV's calibration sample writes (its keys, its matrix types).
  std::string opencv_file(const std::string& name, const cv::Mat& k, const cv::Mat& d) const {
    const std::string path = (dir_ / name).string();
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    fs << "calibration_time"
       << "Wed Dec 16 2026";
    fs << "image_width" << 1280 << "image_height" << 720;
    fs << "camera_matrix" << k << "distortion_coefficients" << d;
    fs << "avg_reprojection_error" << 0.21;
    return path;
  }
  // The error reading `path`; fails the test when there is none.
  InputError error_of(const std::string& path) const {
    try {
      read_calibration_file(path);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      return e;
    }
    ADD_FAILURE() << "no error for " << path;
    return InputError("", "", "");
  }
  fs::path dir_;
};

const cv::Mat kK = (cv::Mat_<double>(3, 3) << 1000.5, 0, 641.25, 0, 1002.0, 358.75, 0, 0, 1);
const cv::Mat kD = (cv::Mat_<double>(5, 1) << -0.28, 0.09, 1e-3, -2e-3, -0.01);

TEST_F(CalibrationFileTest, ReadsWhatOpenCVWritesInYamlAndXml) {
  for (const char* name : {"cam.yml", "cam.xml"}) {
    const CameraCalibration c = read_calibration_file(opencv_file(name, kK, kD));
    EXPECT_EQ(c.image_width_px, 1280);
    EXPECT_EQ(c.image_height_px, 720);
    EXPECT_DOUBLE_EQ(c.fx_px, 1000.5);
    EXPECT_DOUBLE_EQ(c.fy_px, 1002.0);
    EXPECT_DOUBLE_EQ(c.cx_px, 641.25);
    EXPECT_DOUBLE_EQ(c.cy_px, 358.75);
    EXPECT_EQ(c.distortion, (std::vector<double>{-0.28, 0.09, 1e-3, -2e-3, -0.01}));
    EXPECT_FALSE(c.fisheye);
    EXPECT_DOUBLE_EQ(*c.rms_px, 0.21);
    EXPECT_DOUBLE_EQ(c.square_focal_px(), std::sqrt(1000.5 * 1002.0));
  }
}

TEST_F(CalibrationFileTest, WritesWhatItReads) {
  CameraCalibration c;
  c.image_width_px = 640;
  c.image_height_px = 360;
  c.fx_px = 554.1;
  c.fy_px = 554.3;
  c.cx_px = 320.2;
  c.cy_px = 179.8;
  c.distortion = {0.01, -0.002, 0.0003, 0.0004};
  c.fisheye = true;
  c.rms_px = 0.08;
  const std::string path = (dir_ / "fish.yaml").string();
  write_calibration_file(path, c);
  const CameraCalibration b = read_calibration_file(path);
  EXPECT_EQ(b.distortion, c.distortion);
  EXPECT_TRUE(b.fisheye);
  EXPECT_DOUBLE_EQ(b.fy_px, 554.3);
  EXPECT_DOUBLE_EQ(*b.rms_px, 0.08);
}

TEST_F(CalibrationFileTest, AMalformedFileNamesTheFileAndTheKey) {
  EXPECT_EQ(error_of((dir_ / "none.yml").string()).problem(), "calibration file not found");
  {
    const std::string p = (dir_ / "text.yml").string();
    std::ofstream(p) << "just some words\n";
    error_of(p);
  }
  {
    const std::string p = (dir_ / "nok.yml").string();
    cv::FileStorage fs(p, cv::FileStorage::WRITE);
    fs << "image_width" << 640 << "image_height" << 360 << "distortion_coefficients" << kD;
    fs.release();
    const InputError e = error_of(p);
    EXPECT_EQ(e.where(), "camera_matrix");
    EXPECT_EQ(e.problem(), "missing");
  }
  {
    const std::string p = (dir_ / "k2x2.yml").string();
    cv::FileStorage fs(p, cv::FileStorage::WRITE);
    fs << "image_width" << 640 << "image_height" << 360 << "camera_matrix"
       << cv::Mat(cv::Mat::eye(2, 2, CV_64F)) << "distortion_coefficients" << kD;
    fs.release();
    EXPECT_EQ(error_of(p).where(), "camera_matrix");
  }
  {
    const std::string p = (dir_ / "d3.yml").string();
    cv::FileStorage fs(p, cv::FileStorage::WRITE);
    fs << "image_width" << 640 << "image_height" << -2 << "camera_matrix" << kK
       << "distortion_coefficients" << kD;
    fs.release();
    EXPECT_EQ(error_of(p).where(), "image_height");
  }
  {
    const std::string p = opencv_file("three.yml", kK, cv::Mat(cv::Mat::zeros(1, 3, CV_64F)));
    const InputError e = error_of(p);
    EXPECT_EQ(e.where(), "distortion_coefficients");
    EXPECT_NE(e.problem().find("got 3"), std::string::npos) << e.problem();
  }
}

nlohmann::json manifest_doc() {
  return {{"campaign", "c"},
          {"apparatus", {{"string_length_m", 0.58}}},
          {"runs", {{{"id", "free"}, {"kind", "free_swing"}, {"video", "free.mp4"}}}}};
}

TEST_F(CalibrationFileTest, TheManifestReadsItAndRefusesAContradiction) {
  opencv_file("cam.yml", kK, kD);
  nlohmann::json doc = manifest_doc();
  doc["camera"]["calibration_file"] = "cam.yml";
  const std::string path = (dir_ / "manifest.json").string();
  std::ofstream(path) << doc.dump();
  const Manifest m = read_manifest(path);
  ASSERT_TRUE(m.camera.calibration);
  EXPECT_DOUBLE_EQ(m.camera.calibration->cy_px, 358.75);
  EXPECT_EQ(m.camera.calibration->distortion.size(), 5u);

  doc["camera"]["focal_px"] = 1200.0;
  std::ofstream(path) << doc.dump();
  try {
    read_manifest(path);
    FAIL() << "a focal length contradicting the calibration file must be an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "/camera/focal_px");
    EXPECT_NE(e.problem().find("cam.yml"), std::string::npos) << e.what();
  }

  // A broken calibration file is reported as itself, not as the manifest.
  std::ofstream(dir_ / "cam.yml") << "%YAML:1.0\nimage_width: 10\n";
  doc["camera"].erase("focal_px");
  std::ofstream(path) << doc.dump();
  try {
    read_manifest(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir_ / "cam.yml").string());
    EXPECT_EQ(e.where(), "image_height");
  }
}

TEST_F(CalibrationFileTest, DistortionTypedInNeedsAFocalLengthAndRoundTrips) {
  nlohmann::json doc = manifest_doc();
  doc["camera"]["distortion"] = {{"k1", -0.3}, {"k2", 0.1}};
  const std::string path = (dir_ / "manifest.json").string();
  std::ofstream(path) << doc.dump();
  try {
    read_manifest(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "/camera/distortion");
  }
  doc["camera"]["focal_px"] = 554.7;
  doc["camera"]["distortion"]["p9"] = 1;
  std::ofstream(path) << doc.dump();
  EXPECT_THROW(read_manifest(path), InputError);
  doc["camera"]["distortion"].erase("p9");
  std::ofstream(path) << doc.dump();
  const Manifest m = read_manifest(path);
  EXPECT_EQ(*m.camera.distortion, (std::array<double, 5>{-0.3, 0.1, 0, 0, 0}));
  write_manifest(m, (dir_ / "copy.json").string());
  EXPECT_EQ(*read_manifest((dir_ / "copy.json").string()).camera.distortion, *m.camera.distortion);
}

}  // namespace
}  // namespace windbob::campaign
