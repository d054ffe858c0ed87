#include "pipeline/summary/anemometer_gap.h"

#include <fmt/format.h>

#include <cmath>
#include <map>

namespace windbob::estimate {
namespace {

const char* const kMethods[] = {"equilibrium", "dynamic", "ekf", "ekf_smoothed"};

using ByRun = std::map<std::string, std::map<std::string, const store::SummaryRecord*>>;

ByRun by_run(const std::vector<store::SummaryRecord>& summaries) {
  ByRun out;
  for (const store::SummaryRecord& s : summaries) out[s.run_id][s.method] = &s;
  return out;
}

const store::SummaryRecord* find(const ByRun& m, const std::string& run,
                                 const std::string& method) {
  const auto r = m.find(run);
  if (r == m.end()) return nullptr;
  const auto s = r->second.find(method);
  return s == r->second.end() ? nullptr : s->second;
}

GapStats stats(const std::vector<double>& gaps) {
  GapStats s;
  s.n = gaps.size();
  if (gaps.empty()) return s;
  double sum = 0, sq = 0;
  for (double g : gaps) sum += g, sq += g * g;
  s.mean_m_s = sum / static_cast<double>(s.n);
  s.rms_m_s = std::sqrt(sq / static_cast<double>(s.n));
  return s;
}

std::string cell(const std::optional<double>& v) { return v ? fmt::format("{:.2f}", *v) : "—"; }

std::string signed_cell(const std::optional<double>& v) {
  return v ? fmt::format("{:+.2f}", *v) : "—";
}

}  // namespace

GapComparison compare_anemometer_gap(const std::vector<store::RunRecord>& runs,
                                     const std::vector<store::SummaryRecord>& base,
                                     const std::vector<store::SummaryRecord>& diagnosed,
                                     const std::string& diagnosed_model,
                                     const std::string& method) {
  GapComparison out;
  out.method = method;
  out.diagnosed_model = diagnosed.empty() ? "" : diagnosed_model;
  const ByRun b = by_run(base), d = by_run(diagnosed);
  std::vector<double> gaps_base, gaps_diag;
  for (const store::RunRecord& run : runs) {
    if (run.kind != "wind") continue;
    const store::SummaryRecord* sb = find(b, run.run_id, method);
    const store::SummaryRecord* sd = find(d, run.run_id, method);
    const store::SummaryRecord* any = sb ? sb : sd;
    if (!any || !any->anemometer_mean_m_s) continue;
    GapRow row;
    row.run_id = run.run_id;
    row.throttle_pct = run.throttle_pct;
    row.anemometer_m_s = *any->anemometer_mean_m_s;
    row.anemometer_u_m_s = any->anemometer_std_m_s && any->anemometer_n > 0
                               ? *any->anemometer_std_m_s / std::sqrt(double(any->anemometer_n))
                               : 0.0;
    auto fill = [&](const store::SummaryRecord* s, std::optional<double>& mean,
                    std::optional<double>& u, std::optional<double>& gap,
                    std::optional<double>& gap_u) {
      if (!s || !s->mean_m_s) return;
      mean = s->mean_m_s;
      u = s->u_m_s;
      gap = *s->mean_m_s - row.anemometer_m_s;
      gap_u = std::hypot(s->u_m_s.value_or(0), row.anemometer_u_m_s);
    };
    fill(sb, row.base_m_s, row.base_u_m_s, row.gap_base_m_s, row.gap_base_u_m_s);
    fill(sd, row.diagnosed_m_s, row.diagnosed_u_m_s, row.gap_diagnosed_m_s,
         row.gap_diagnosed_u_m_s);
    const auto& gap = out.diagnosed_model.empty() ? row.gap_base_m_s : row.gap_diagnosed_m_s;
    const auto& gap_u = out.diagnosed_model.empty() ? row.gap_base_u_m_s : row.gap_diagnosed_u_m_s;
    row.left_over = gap && std::abs(*gap) > kGapCoverageFactor * gap_u.value_or(0);
    if (row.gap_base_m_s && (out.diagnosed_model.empty() || row.gap_diagnosed_m_s)) {
      gaps_base.push_back(*row.gap_base_m_s);
      if (row.gap_diagnosed_m_s) gaps_diag.push_back(*row.gap_diagnosed_m_s);
    }
    out.rows.push_back(row);
  }
  out.base = stats(gaps_base);
  out.diagnosed = stats(gaps_diag);
  return out;
}

std::string format_model_comparison(const std::vector<store::RunRecord>& runs,
                                    const std::vector<store::SummaryRecord>& base,
                                    const std::vector<store::CalibrationRecord>& base_cal,
                                    const std::vector<store::SummaryRecord>& diagnosed,
                                    const std::vector<store::CalibrationRecord>& diagnosed_cal,
                                    const std::string& model, const std::string& gap_method) {
  std::string out;
  const double window =
      base.empty() ? (diagnosed.empty() ? 0 : diagnosed.front().window_s) : base.front().window_s;
  const ByRun b = by_run(base), d = by_run(diagnosed);
  out += fmt::format(
      "wind (m/s) with the base model -> with {}, mean over the last {:.0f} s, at the ball's "
      "rest position\n",
      model, window);
  out += fmt::format("{:<10} {:>8} {:>15} {:>15} {:>15} {:>15} {:>15}\n", "run", "throttle",
                     "equilibrium", "dynamic", "ekf", "ekf_smoothed", "anemometer");
  for (const store::RunRecord& r : runs) {
    if (r.kind != "wind") continue;
    std::string cols[4];
    const store::SummaryRecord* any = nullptr;
    for (int m = 0; m < 4; ++m) {
      const store::SummaryRecord* sb = find(b, r.run_id, kMethods[m]);
      const store::SummaryRecord* sd = find(d, r.run_id, kMethods[m]);
      cols[m] =
          cell(sb ? sb->mean_m_s : std::nullopt) + " -> " + cell(sd ? sd->mean_m_s : std::nullopt);
      if (sb) any = sb;
      if (!any && sd) any = sd;
    }
    std::string anem = "—";
    if (any && any->anemometer_mean_m_s)
      anem = any->anemometer_std_m_s ? fmt::format("{:.2f} ± {:.2f}", *any->anemometer_mean_m_s,
                                                   *any->anemometer_std_m_s)
                                     : fmt::format("{:.2f}", *any->anemometer_mean_m_s);
    out += fmt::format("{:<10} {:>8} {:>15} {:>15} {:>15} {:>15} {:>15}\n", r.run_id,
                       r.throttle_pct ? fmt::format("{:.0f} %", *r.throttle_pct) : "—", cols[0],
                       cols[1], cols[2], cols[3], anem);
  }

  if (!base_cal.empty() || !diagnosed_cal.empty())
    out += "calibration: wind = intercept + slope · throttle, base -> " + model + "\n";
  auto line = [](const store::CalibrationRecord& c) {
    return fmt::format(
        "slope {:.4f}{} m/s per %, intercept {:.3f}{} m/s, rms {:.3f} m/s", c.slope_m_s_per_pct,
        c.slope_sigma_m_s_per_pct ? fmt::format(" ± {:.4f}", *c.slope_sigma_m_s_per_pct) : "",
        c.intercept_m_s,
        c.intercept_sigma_m_s ? fmt::format(" ± {:.3f}", *c.intercept_sigma_m_s) : "",
        c.residual_rms_m_s);
  };
  for (const char* m : kMethods) {
    const store::CalibrationRecord *cb = nullptr, *cd = nullptr;
    for (const auto& c : base_cal)
      if (c.method == m) cb = &c;
    for (const auto& c : diagnosed_cal)
      if (c.method == m) cd = &c;
    if (!cb && !cd) continue;
    out += fmt::format("  {:<13} {:<6} {}\n", m, "base", cb ? line(*cb) : "—");
    out += fmt::format("  {:<13} {:<6} {}\n", "", "diag.", cd ? line(*cd) : "—");
  }
  for (const auto& c : base_cal)
    if (c.method == "anemometer")
      out += fmt::format("  {:<13} {:<6} {}\n", "anemometer", "", line(c));

  const GapComparison g = compare_anemometer_gap(runs, base, diagnosed, model, gap_method);
  if (g.rows.empty()) return out;
  out += fmt::format(
      "gap to the anemometer, {} − anemometer (m/s; u: combined standard uncertainty)\n",
      gap_method);
  out += fmt::format("{:<10} {:>8} {:>11} {:>16} {:>16}\n", "run", "throttle", "anemometer",
                     "gap base (u)", "gap diag. (u)");
  for (const GapRow& r : g.rows) {
    auto gap = [](const std::optional<double>& v, const std::optional<double>& u) {
      return v ? fmt::format("{} ({:.2f})", signed_cell(v), u.value_or(0)) : std::string("—");
    };
    out += fmt::format("{:<10} {:>8} {:>11.2f} {:>16} {:>16}{}\n", r.run_id,
                       r.throttle_pct ? fmt::format("{:.0f} %", *r.throttle_pct) : "—",
                       r.anemometer_m_s, gap(r.gap_base_m_s, r.gap_base_u_m_s),
                       gap(r.gap_diagnosed_m_s, r.gap_diagnosed_u_m_s),
                       r.left_over ? "   left over" : "");
  }
  for (const char* m : kMethods) {
    const GapComparison gm = compare_anemometer_gap(runs, base, diagnosed, model, m);
    if (gm.base.n == 0) continue;
    out += fmt::format(
        "  {:<13} mean gap {:+.3f} -> {:+.3f} m/s, RMS {:.3f} -> {:.3f} m/s ({} runs)\n", m,
        gm.base.mean_m_s, gm.diagnosed.mean_m_s, gm.base.rms_m_s, gm.diagnosed.rms_m_s, gm.base.n);
  }
  std::string left;
  for (const GapRow& r : g.rows)
    if (r.left_over && r.gap_diagnosed_m_s)
      left +=
          fmt::format("{}{} {:+.2f} m/s (U = {:.2f})", left.empty() ? "" : ", ", r.run_id,
                      *r.gap_diagnosed_m_s, kGapCoverageFactor * r.gap_diagnosed_u_m_s.value_or(0));
  out += left.empty() ? fmt::format(
                            "  with {} every {} gap lies within its expanded uncertainty "
                            "(k = 2)\n",
                            model, gap_method)
                      : "  left over beyond the expanded uncertainty (k = 2): " + left + "\n";
  return out;
}

}  // namespace windbob::estimate
