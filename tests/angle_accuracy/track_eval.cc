// windbob_track_eval CAMPAIGN_DIR [--runs free,t20] [--coverage 0|1] [--csv DIR]:
// the tracker alone on a decoded windbob-synth campaign (its store gives each
// run's decode timeline, truth.json the true centres), per run: detection
// coverage, detections on occluded frames, centre and pixel-angle errors, and
// the tangential/radial bias binned by speed. For tuning the tracker without
// re-running the pipeline.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "pipeline/core/json_reader.h"
#include "pipeline/store/runs.h"
#include "pipeline/vision/track_stage.h"
#include "tests/angle_accuracy/pixel_accuracy.h"

using namespace windbob;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: windbob_track_eval CAMPAIGN_DIR [--runs a,b] [--coverage 0|1] [--siting "
                 "X,Y] [--csv DIR]\n");
    return 2;
  }
  const std::string dir = argv[1];
  std::string runs_arg, csv_dir;
  int coverage = -1, calibrated = -1, static_bg = -1;
  double rim_speed = -1, chroma_weight = -1, alpha_rms = -1, luma_rms = -1;
  std::string siting;  // "x,y" in luma pixels
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--runs")
      runs_arg = v;
    else if (a == "--coverage")
      coverage = std::stoi(v);
    else if (a == "--csv")
      csv_dir = v;
    else if (a == "--siting")
      siting = v;
    else if (a == "--calibrated")
      calibrated = std::stoi(v);
    else if (a == "--chroma-weight")
      chroma_weight = std::stod(v);
    else if (a == "--alpha-rms")
      alpha_rms = std::stod(v);
    else if (a == "--luma-rms")
      luma_rms = std::stod(v);
    else if (a == "--static-background")
      static_bg = std::stoi(v);
    else if (a == "--rim-speed")
      rim_speed = std::stod(v);
  }
  try {
    const nlohmann::json truth = JsonReader::parse_file(dir + "/truth.json");
    const auto& cam = truth.at("camera");
    const auto db = store::Database::open_existing(dir + "/windbob-synthetic.sqlite");
    vision::TrackOptions opt;
    opt.params.pivot_px =
        cv::Point2d(cam["pivot_px"][0].get<double>(), cam["pivot_px"][1].get<double>());
    opt.params.length_in_ball_radii = vision::manifest_length_in_ball_radii(db);
    if (coverage >= 0) opt.params.coverage_weighted_centre = coverage;
    if (calibrated >= 0) opt.params.calibrated_centre = calibrated;
    if (static_bg >= 0) opt.params.static_background = static_bg;
    if (rim_speed >= 0) opt.params.rim_only_max_speed_radii = rim_speed;
    if (chroma_weight >= 0) opt.params.chroma_weight = chroma_weight;
    if (alpha_rms >= 0) opt.params.max_background_alpha_rms = alpha_rms;
    if (luma_rms >= 0) opt.params.max_background_luma_rms = luma_rms;
    if (!siting.empty()) {
      const auto comma = siting.find(',');
      opt.params.siting = {std::stod(siting.substr(0, comma)), std::stod(siting.substr(comma + 1))};
    }
    for (const auto& run : truth.at("runs")) {
      const std::string id = run["id"];
      if (!runs_arg.empty() && ("," + runs_arg + ",").find("," + id + ",") == std::string::npos)
        continue;
      const auto timeline = store::get_frames(db, id);
      const auto res = vision::track_video(dir + "/" + run["video"].get<std::string>(), timeline,
                                           std::nullopt, opt);
      const auto a = testing::pixel_accuracy(res.detections, run, cam);
      std::printf(
          "%-5s found %4d/%4d (%.2f%%) on-occluded %d/%d  centre rms %.3f max %.2f px  "
          "tang %+.3f rad %+.3f radius %+.3f px  angle rms %.4f max %.4f deg\n",
          id.c_str(), a.found, a.visible, 100.0 * a.found / std::max(1, a.visible),
          a.found_on_occluded, a.occluded, a.centre_rms_px, a.centre_max_px, a.tangential_mean_px,
          a.radial_mean_px, a.radius_mean_err_px, a.angle_rms_deg, a.angle_max_deg);
      std::printf("      weighted centre on %lld frames (%lld on the learnt background)\n",
                  static_cast<long long>(res.weighted_frames),
                  static_cast<long long>(res.static_background_frames));
      if (res.centre_bias_px)
        std::printf("      coverage centre bias %+.3f %+.3f px\n", res.centre_bias_px->x,
                    res.centre_bias_px->y);
      if (res.alpha_bias_px)
        std::printf("      chroma centre bias %+.3f %+.3f px\n", res.alpha_bias_px->x,
                    res.alpha_bias_px->y);
      if (!a.missed.empty()) {
        std::printf("      missed:");
        for (const auto& [fr, st] : a.missed)
          std::printf(" %lld:%s", static_cast<long long>(fr), st.c_str());
        std::printf("\n");
      }
      // Bias by speed (true centre's motion per frame), tangential/radial.
      const auto& f = run["frames"];
      const double px = cam["pivot_px"][0], py = cam["pivot_px"][1];
      std::map<int, std::array<double, 5>> bins;  // n, sum t, sum r, sum t², sum r²
      std::ofstream csv;
      if (!csv_dir.empty()) {
        csv.open(csv_dir + "/" + id + ".csv");
        csv << "frame,status,cx,cy,r,tx,ty,tr,vx,vy,et,er\n";
      }
      for (size_t i = 1; i + 1 < f["cx_px"].size() && i < res.detections.size(); ++i) {
        const auto& d = res.detections[i];
        const double tx = f["cx_px"][i], ty = f["cy_px"][i];
        const double vx = (f["cx_px"][i + 1].get<double>() - f["cx_px"][i - 1].get<double>()) / 2;
        const double vy = (f["cy_px"][i + 1].get<double>() - f["cy_px"][i - 1].get<double>()) / 2;
        double et = NAN, er = NAN;
        if (d.status == "ok") {
          const double rx = tx - px, ry = ty - py, n = std::hypot(rx, ry);
          const double ex = *d.cx_px - tx, ey = *d.cy_px - ty;
          et = (ex * ry - ey * rx) / n;
          er = (ex * rx + ey * ry) / n;
          auto& b = bins[static_cast<int>(std::hypot(vx, vy) / 20) * 20];
          b[0] += 1, b[1] += et, b[2] += er, b[3] += et * et, b[4] += er * er;
        }
        if (csv.is_open())
          csv << i << "," << d.status << "," << (d.cx_px ? *d.cx_px : NAN) << ","
              << (d.cy_px ? *d.cy_px : NAN) << "," << (d.radius_px ? *d.radius_px : NAN) << ","
              << tx << "," << ty << "," << f["radius_px"][i].get<double>() << "," << vx << "," << vy
              << "," << et << "," << er << "\n";
      }
      if (run["kind"] == "free_swing")
        for (const auto& [v, b] : bins)
          std::printf("      speed %3d-%3d n=%3.0f tang %+.2f (rms %.2f) radial %+.2f (rms %.2f)\n",
                      v, v + 20, b[0], b[1] / b[0], std::sqrt(b[3] / b[0]), b[2] / b[0],
                      std::sqrt(b[4] / b[0]));
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "windbob_track_eval: %s\n", e.what());
    return 1;
  }
  return 0;
}
