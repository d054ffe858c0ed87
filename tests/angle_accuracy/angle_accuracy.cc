#include "tests/angle_accuracy/angle_accuracy.h"

#include <cmath>
#include <numbers>

#include "pipeline/core/json_reader.h"
#include "pipeline/store/kinematics.h"

namespace windbob::testing {

std::vector<RunAccuracy> angle_accuracy(const store::Database& db, const std::string& truth_json) {
  const nlohmann::json truth = JsonReader::parse_file(truth_json);
  const auto pivot = truth.at("camera").at("pivot_px");
  std::vector<RunAccuracy> out;
  for (const auto& run : truth.at("runs")) {
    RunAccuracy a;
    a.run_id = run.at("id").get<std::string>();
    a.kind = run.at("kind").get<std::string>();
    const auto& f = run.at("frames");
    const auto& theta_true = f.at("theta_xz_rad");
    const auto& occluded = f.at("occluded");
    const auto rows = store::get_kinematics(db, a.run_id);
    a.frames = static_cast<int>(theta_true.size());
    double ss = 0;
    for (const auto& r : rows) {
      if (r.frame < 0 || r.frame >= a.frames) continue;
      const bool occ = occluded.at(r.frame).get<bool>();
      if (!occ) ++a.frames_visible;
      if (!r.theta_rad) continue;
      if (occ) {
        ++a.theta_on_occluded;
        continue;
      }
      ++a.frames_with_theta;
      const double e = (*r.theta_rad - theta_true.at(r.frame).get<double>()) * 180 / std::numbers::pi;
      ss += e * e;
      a.theta_max_deg = std::max(a.theta_max_deg, std::abs(e));
    }
    a.theta_rms_deg = a.frames_with_theta ? std::sqrt(ss / a.frames_with_theta) : NAN;
    if (const auto ref = store::get_reference(db, a.run_id))
      a.pivot_error_px = std::hypot(ref->pivot_x_px - pivot.at(0).get<double>(),
                                    ref->pivot_y_px - pivot.at(1).get<double>());
    else
      a.pivot_error_px = NAN;
    out.push_back(a);
  }
  return out;
}

}  // namespace windbob::testing
