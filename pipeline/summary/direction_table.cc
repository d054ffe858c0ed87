#include "pipeline/summary/direction_table.h"

#include <map>
#include <optional>

#include <fmt/format.h>

namespace windbob::estimate {

std::string format_direction_table(const std::vector<store::RunRecord>& runs,
                                   const std::vector<store::SummaryRecord>& summaries) {
  std::map<std::string, std::map<std::string, const store::SummaryRecord*>> by_run;
  bool any_3d = false;
  for (const store::SummaryRecord& s : summaries) {
    by_run[s.run_id][s.method] = &s;
    any_3d = any_3d || s.method == "equilibrium_3d" || s.method == "ekf_3d";
  }
  if (!any_3d) return {};
  auto cell = [](std::optional<double> mean, std::optional<double> std, const char* format) {
    if (!mean) return std::string("—");
    return fmt::format(fmt::runtime(format), *mean, std.value_or(0.0));
  };
  auto find = [&](const std::string& run, const char* method) -> const store::SummaryRecord* {
    const auto it = by_run.find(run);
    if (it == by_run.end()) return nullptr;
    const auto f = it->second.find(method);
    return f == it->second.end() ? nullptr : f->second;
  };
  std::string out =
      "wind in three dimensions: speed (m/s) and direction (°, from the camera's downwind "
      "towards the far side), mean ± std over the same windows; planar ekf beside it\n";
  out += fmt::format("{:<12} {:>8} {:>15} {:>15} {:>17} {:>15}\n", "run", "throttle",
                     "equilibrium_3d", "ekf_3d", "direction (ekf_3d)", "ekf (planar)");
  for (const store::RunRecord& r : runs) {
    if (r.kind != "wind") continue;
    const auto* eq = find(r.run_id, "equilibrium_3d");
    const auto* ekf = find(r.run_id, "ekf_3d");
    const auto* planar = find(r.run_id, "ekf");
    std::string thr = "—";
    if (r.throttle_pct) thr = fmt::format("{:.0f} %", *r.throttle_pct);
    const std::string c_eq = eq ? cell(eq->mean_m_s, eq->std_m_s, "{:.2f} ± {:.2f}") : "—";
    const std::string c_ekf = ekf ? cell(ekf->mean_m_s, ekf->std_m_s, "{:.2f} ± {:.2f}") : "—";
    const std::string c_dir =
        ekf ? cell(ekf->dir_mean_deg, ekf->dir_std_deg, "{:.1f} ± {:.1f}") : "—";
    const std::string c_planar =
        planar ? cell(planar->mean_m_s, planar->std_m_s, "{:.2f} ± {:.2f}") : "—";
    // fmt pads by display width ("±" and "—" are one column each), so the
    // widths are the header's.
    out += fmt::format("{:<12} {:>8} {:>15} {:>15} {:>17} {:>15}\n", r.run_id, thr, c_eq, c_ekf,
                       c_dir, c_planar);
  }
  return out;
}

}  // namespace windbob::estimate
