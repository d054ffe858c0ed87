#include "pipeline/summary/direction_table.h"

#include <cstdio>
#include <map>
#include <optional>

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
  auto cell = [](std::optional<double> mean, std::optional<double> std, const char* fmt) {
    if (!mean) return std::string("—");
    char b[48];
    std::snprintf(b, sizeof b, fmt, *mean, std.value_or(0.0));
    return std::string(b);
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
  char line[300];
  std::snprintf(line, sizeof line, "%-12s %8s %15s %15s %17s %15s\n", "run", "throttle",
                "equilibrium_3d", "ekf_3d", "direction (ekf_3d)", "ekf (planar)");
  out += line;
  for (const store::RunRecord& r : runs) {
    if (r.kind != "wind") continue;
    const auto* eq = find(r.run_id, "equilibrium_3d");
    const auto* ekf = find(r.run_id, "ekf_3d");
    const auto* planar = find(r.run_id, "ekf");
    char thr[16] = "—";
    if (r.throttle_pct) std::snprintf(thr, sizeof thr, "%.0f %%", *r.throttle_pct);
    const std::string c_eq = eq ? cell(eq->mean_m_s, eq->std_m_s, "%.2f ± %.2f") : "—";
    const std::string c_ekf = ekf ? cell(ekf->mean_m_s, ekf->std_m_s, "%.2f ± %.2f") : "—";
    const std::string c_dir = ekf ? cell(ekf->dir_mean_deg, ekf->dir_std_deg, "%.1f ± %.1f") : "—";
    const std::string c_planar =
        planar ? cell(planar->mean_m_s, planar->std_m_s, "%.2f ± %.2f") : "—";
    // Padded by display width: "±" and "—" are one column, two or three bytes.
    std::snprintf(line, sizeof line, "%-12s %8s %16s %16s %18s %16s\n", r.run_id.c_str(), thr,
                  c_eq.c_str(), c_ekf.c_str(), c_dir.c_str(), c_planar.c_str());
    out += line;
  }
  return out;
}

}  // namespace windbob::estimate
