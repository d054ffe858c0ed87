// windbob_angle_accuracy STORE TRUTH_JSON: prints, per run, θ's RMS error
// against a synthetic campaign's truth, detection coverage and the pivot error
// (scripts/bench.sh runs it on a generated campaign).

#include <cstdio>
#include <exception>

#include "tests/angle_accuracy/angle_accuracy.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: windbob_angle_accuracy STORE TRUTH_JSON\n");
    return 2;
  }
  try {
    const auto db = windbob::store::Database::open_existing(argv[1]);
    std::printf("%-10s %-10s %8s %8s %10s %10s %9s %9s\n", "run", "kind", "frames", "theta%",
                "rms_deg", "max_deg", "on_occl", "pivot_px");
    for (const auto& a : windbob::testing::angle_accuracy(db, argv[2]))
      std::printf("%-10s %-10s %8d %7.2f%% %10.4f %10.4f %9d %9.3f\n", a.run_id.c_str(),
                  a.kind.c_str(), a.frames,
                  a.frames_visible ? 100.0 * a.frames_with_theta / a.frames_visible : 0.0,
                  a.theta_rms_deg, a.theta_max_deg, a.theta_on_occluded, a.pivot_error_px);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "windbob_angle_accuracy: %s\n", e.what());
    return 1;
  }
  return 0;
}
