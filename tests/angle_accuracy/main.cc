// windbob_angle_accuracy STORE TRUTH_JSON [--wind] [--check]: prints, per run,
// θ's RMS error against a synthetic campaign's truth, detection coverage and
// the pivot error; with --wind also the fitted C_d and each wind run's EKF
// last-10 s mean against the truth. With --check, every target is listed as ok
// or MISSED and the exit status is 1 when any is missed (scripts/bench.sh and
// the accuracy tests rely on it).

#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "tests/angle_accuracy/angle_accuracy.h"

int main(int argc, char** argv) {
  using namespace windbob::testing;
  bool check = false, wind = false;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--check"))
      check = true;
    else if (!std::strcmp(argv[i], "--wind"))
      wind = true;
    else
      positional.push_back(argv[i]);
  }
  if (positional.size() != 2) {
    std::fprintf(stderr, "usage: windbob_angle_accuracy STORE TRUTH_JSON [--wind] [--check]\n");
    return 2;
  }
  try {
    const auto db = windbob::store::Database::open_existing(positional[0]);
    const auto angles = angle_accuracy(db, positional[1]);
    std::printf("%-10s %-10s %8s %8s %10s %10s %9s %9s\n", "run", "kind", "frames", "theta%",
                "rms_deg", "max_deg", "on_occl", "pivot_px");
    for (const auto& a : angles)
      std::printf("%-10s %-10s %8d %7.2f%% %10.4f %10.4f %9d %9.3f\n", a.run_id.c_str(),
                  a.kind.c_str(), a.frames,
                  a.frames_visible ? 100.0 * a.frames_with_theta / a.frames_visible : 0.0,
                  a.theta_rms_deg, a.theta_max_deg, a.theta_on_occluded, a.pivot_error_px);
    WindAccuracy w;
    if (wind) {
      w = wind_accuracy(db, positional[1]);
      std::printf("C_d fitted %s, true %.4f\n",
                  w.cd_fitted ? std::to_string(*w.cd_fitted).c_str() : "(no fit)", w.cd_true);
      for (const auto& e : w.runs)
        std::printf("%-10s EKF last %g s %s m/s, true %.4f m/s\n", e.run_id.c_str(), e.window_s,
                    e.ekf_mean_m_s ? std::to_string(*e.ekf_mean_m_s).c_str() : "(none)",
                    e.truth_mean_m_s);
    }
    if (!check) return 0;
    int missed = 0;
    for (const auto& c : check_targets(angles, wind ? &w : nullptr)) {
      std::printf("%-7s %s: %.4g (target %s)\n", c.met ? "ok" : "MISSED", c.what.c_str(),
                  c.measured, c.target.c_str());
      missed += !c.met;
    }
    if (missed) {
      std::printf("windbob_angle_accuracy: %d target(s) missed\n", missed);
      return 1;
    }
    std::printf("windbob_angle_accuracy: every target met\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "windbob_angle_accuracy: %s\n", e.what());
    return 2;
  }
  return 0;
}
