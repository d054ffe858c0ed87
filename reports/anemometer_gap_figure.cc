// The gap between the wind estimate (EKF) and the anemometer per throttle,
// with the base model and with the diagnosed one: does the diagnosis close it,
// and what is left beyond the uncertainty?

#include <fmt/format.h>

#include <cmath>

#include "pipeline/store/estimates.h"
#include "pipeline/summary/anemometer_gap.h"
#include "reports/figures.h"

namespace windbob::reports {

PageFigure anemometer_gap_figure(const FigureTarget& target) {
  const ReportContext& ctx = *target.ctx;
  PageFigure fig =
      page_figure("anemometer_gap",
                  "The gap to the anemometer per throttle, before and after the diagnosis");
  const std::string model = store::diagnosed_estimate_model(*ctx.db);
  const auto base = store::list_summaries(*ctx.db);
  const auto diag =
      model.empty() ? std::vector<store::SummaryRecord>{} : store::list_summaries(*ctx.db, model);
  const estimate::GapComparison g =
      estimate::compare_anemometer_gap(ctx.runs, base, diag, model, "ekf");
  if (g.rows.empty())
    return missing(fig,
                   "No wind run has both an EKF summary and anemometer readings in its window.");

  FigureSpec spec;
  spec.stem = "anemometer_gap";
  std::vector<double> tb, gb, ub, td, gd, ud;
  double thr_min = 1e9, thr_max = -1e9;
  for (const estimate::GapRow& r : g.rows) {
    if (!r.throttle_pct) continue;
    thr_min = std::min(thr_min, *r.throttle_pct);
    thr_max = std::max(thr_max, *r.throttle_pct);
    if (r.gap_base_m_s) {
      tb.push_back(*r.throttle_pct - 0.4);
      gb.push_back(*r.gap_base_m_s);
      ub.push_back(estimate::kGapCoverageFactor * r.gap_base_u_m_s.value_or(0));
    }
    if (r.gap_diagnosed_m_s) {
      td.push_back(*r.throttle_pct + 0.4);
      gd.push_back(*r.gap_diagnosed_m_s);
      ud.push_back(estimate::kGapCoverageFactor * r.gap_diagnosed_u_m_s.value_or(0));
    }
  }
  if (tb.empty() && td.empty())
    return missing(fig, "The wind runs have no throttle setting to plot against.");
  std::string plots = "plot 0 with lines lw 1 lc rgb \"black\" notitle";
  // One model's gaps: a block of the data file and its error bars in the plot.
  const auto add_gaps = [&](const std::string& which, const std::vector<double>& throttle,
                            const std::vector<double>& gap, const std::vector<double>& u,
                            int point_type, std::size_t colour, const std::string& title) {
    if (throttle.empty()) return;
    spec.blocks.push_back(make_block(which + ": gap and its expanded uncertainty (k = 2)",
                                     {"throttle_pct_offset", "gap_m_s", "U_m_s"},
                                     {&throttle, &gap, &u}));
    plots += fmt::format(
        ", \\\n     DATA index {} using 1:2:3 with yerrorbars pt {} ps 1.3 lw 1.5 "
        "lc rgb \"{}\" title \"{}\"",
        spec.blocks.size() - 1, point_type, series_colour(colour), title);
  };
  add_gaps("base model", tb, gb, ub, 7, 0, "base model");
  add_gaps("diagnosed model", td, gd, ud, 5, 2, model);
  spec.body = plot_preamble("EKF estimate − anemometer per throttle", "blower throttle (%)",
                            "gap (m/s)", "top left box opaque") +
              fmt::format("set xrange [{}:{}]\n", thr_min - 5, thr_max + 5) + plots + "\n";

  std::string caption = fmt::format(
      "The EKF's mean over each wind run's summary window minus the anemometer's over the same "
      "window (negative: the anemometer reads more). Bars: the expanded uncertainty U = 2u of "
      "the gap (u combines the estimate's scatter and fitted-parameter uncertainty with the "
      "anemometer's scatter; the meter's own calibration is not included). Mean gap {:+.3f} m/s, "
      "RMS {:.3f} m/s with the base model",
      g.base.mean_m_s, g.base.rms_m_s);
  if (!model.empty()) {
    caption += fmt::format("; {:+.3f} m/s and {:.3f} m/s with {}. ", g.diagnosed.mean_m_s,
                           g.diagnosed.rms_m_s, model);
    std::string left;
    for (const estimate::GapRow& r : g.rows)
      if (r.left_over && r.gap_diagnosed_m_s)
        left += fmt::format("{}{} ({:+.2f} m/s against U = {:.2f} m/s)", left.empty() ? "" : ", ",
                            r.run_id, *r.gap_diagnosed_m_s,
                            estimate::kGapCoverageFactor * r.gap_diagnosed_u_m_s.value_or(0));
    caption += left.empty()
                   ? "With the diagnosed model every gap lies within its expanded uncertainty."
                   : "Left over beyond the uncertainty with the diagnosed model: " + left +
                         ": something the model does not yet describe (or the meter's "
                         "own error) remains.";
  } else {
    caption += ". No diagnosed model yet (windbob run --diagnose adds one).";
  }
  fig.caption = caption;
  return draw(fig, spec, target);
}

}  // namespace windbob::reports
