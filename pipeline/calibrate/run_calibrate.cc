#include "pipeline/calibrate/run_calibrate.h"

#include <chrono>
#include <ctime>
#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "pipeline/calibrate/board_frames.h"
#include "pipeline/store/camera.h"
#include "pipeline/store/database.h"

namespace windbob::calibrate {

namespace {

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string default_output(const std::string& input) {
  std::filesystem::path p(input);
  if (std::filesystem::is_directory(p)) return (p / "calibration.yml").string();
  return p.replace_extension(".calibration.yml").string();
}

}  // namespace

CalibrateOutcome run_calibrate(const CalibrateOptions& options) {
  CalibrateOutcome out;
  cv::Size size;
  out.frames_read =
      for_each_board_frame(options.input, options.every,
                           [&](const std::string& name, const cv::Mat& grey) {
                             size = grey.size();
                             if (auto corners = find_board_corners(grey, options.board))
                               out.views.push_back({name, std::move(*corners)});
                           });
  if (out.views.size() < 3)
    throw std::runtime_error(options.input + ": the " + std::to_string(options.board.inner_cols) +
                             "×" + std::to_string(options.board.inner_rows) +
                             " chessboard (inner corners) was found whole in only " +
                             std::to_string(out.views.size()) + " of " +
                             std::to_string(out.frames_read) +
                             " frames; calibration needs at least 3 (check --cols/--rows)");
  out.result = calibrate_camera(out.views, options.board, size, options.calibration);
  out.output_file =
      options.output_file.empty() ? default_output(options.input) : options.output_file;
  campaign::write_calibration_file(out.output_file, out.result.camera);

  const campaign::CameraCalibration& c = out.result.camera;
  out.report = fmt::format(
      "{} of {} frames with the whole board; {} model, {}×{}\n"
      "focal length fx {:.3f}, fy {:.3f} px; principal point ({:.3f}, {:.3f}) px\n",
      out.views.size(), out.frames_read, c.fisheye ? "fisheye" : "pinhole", c.image_width_px,
      c.image_height_px, c.fx_px, c.fy_px, c.cx_px, c.cy_px);
  out.report += "distortion (" + std::string(c.fisheye ? "k1 k2 k3 k4" : "k1 k2 p1 p2 k3") + "):";
  for (double d : c.distortion) out.report += fmt::format(" {:.6g}", d);
  out.report +=
      fmt::format("\nRMS reprojection error {:.4f} px\nper view (frame: RMS px):", *c.rms_px);
  for (size_t i = 0; i < out.views.size(); ++i)
    out.report += fmt::format("{} {}: {:.3f}", i % 6 ? "," : "\n ", out.views[i].frame,
                              out.result.view_rms_px[i]);
  out.report += "\nwrote " + out.output_file + "\n";

  if (!options.store.empty()) {
    const store::Database db = store::Database::open_existing(options.store);
    store::CameraRecord rec;
    rec.created_at = utc_now();
    rec.source = std::filesystem::absolute(options.input).string();
    rec.calibration_file = std::filesystem::absolute(out.output_file).string();
    rec.model = c.fisheye ? "fisheye" : "pinhole";
    rec.image_width_px = c.image_width_px;
    rec.image_height_px = c.image_height_px;
    rec.fx_px = c.fx_px;
    rec.fy_px = c.fy_px;
    rec.cx_px = c.cx_px;
    rec.cy_px = c.cy_px;
    rec.distortion = c.distortion;
    rec.rms_px = *c.rms_px;
    rec.board_json = nlohmann::json{{"pattern", "chessboard"},
                                    {"inner_cols", options.board.inner_cols},
                                    {"inner_rows", options.board.inner_rows},
                                    {"square_m", options.board.square_m}}
                         .dump();
    rec.n_frames = out.frames_read;
    rec.n_views = static_cast<std::int64_t>(out.views.size());
    std::vector<store::CameraViewRecord> views;
    for (size_t i = 0; i < out.views.size(); ++i) {
      store::CameraViewRecord v;
      v.view = static_cast<int>(i);
      v.frame = out.views[i].frame;
      v.rms_px = out.result.view_rms_px[i];
      for (const auto& p : out.views[i].corners_px) v.corners_px.push_back({p.x, p.y});
      views.push_back(std::move(v));
    }
    store::Transaction tx(db);
    const auto id = store::insert_camera_calibration(db, rec, views);
    tx.commit();
    out.report += "stored as calibration " + std::to_string(id) + " in " + options.store + "\n";
  }
  return out;
}

}  // namespace windbob::calibrate
