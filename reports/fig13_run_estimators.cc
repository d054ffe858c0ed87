// Fig. 13 of the paper: the wind estimators over time for one run, with the
// anemometer and the summary window the per-throttle numbers average over.

#include <cmath>
#include <iterator>

#include <fmt/format.h>

#include "pipeline/store/estimates.h"
#include "reports/figures.h"
#include "reports/summary_window_marks.h"

namespace windbob::reports {

namespace {
// Each estimator's line, in the order of kEstimatorLooks: the filters bolder.
const char* const kLineStyles[] = {"lw 1", "lw 1", "lw 2", "lw 1.5 dt 4"};
static_assert(std::size(kLineStyles) == std::size(kEstimatorLooks));
}  // namespace

PageFigure fig13_run_estimators(const FigureTarget& target) {
  const ReportContext& ctx = *target.ctx;
  PageFigure fig = page_figure("fig13", "Fig. 13 — Wind estimators over time for one run");
  std::string run_id;
  if (ctx.featured_run_id && ctx.run(*ctx.featured_run_id)->kind == "wind")
    run_id = *ctx.featured_run_id;
  else
    for (const auto* r : ctx.wind_runs())
      if (!store::estimate_methods(*ctx.db, r->run_id).empty()) {
        run_id = r->run_id;
        break;
      }
  if (run_id.empty() || store::estimate_methods(*ctx.db, run_id).empty())
    return missing(fig, "No wind estimates are in the store yet (windbob-estimate has not run).");
  const store::RunRecord& run = *ctx.run(run_id);

  FigureSpec spec;
  spec.stem = "fig13_run_estimators";
  spec.width_px = 1300;
  std::string plots, present;
  double t_end = 0;
  std::size_t outliers = 0;
  for (std::size_t i = 0; i < std::size(kEstimatorLooks); ++i) {
    const EstimatorLook& m = kEstimatorLooks[i];
    const auto rows = store::get_estimates(*ctx.db, run_id, m.method);
    if (rows.empty()) continue;
    std::vector<double> t, w, lo, hi, flagged;
    for (const auto& r : rows) {
      t.push_back(r.t_s);
      const double v = r.wind_m_s.value_or(NAN), s = r.sigma_m_s.value_or(NAN);
      w.push_back(r.outlier ? NAN : v);
      flagged.push_back(r.outlier ? v : NAN);
      lo.push_back(v - s);
      hi.push_back(v + s);
      outliers += r.outlier ? 1 : 0;
    }
    t_end = std::max(t_end, t.back());
    const std::size_t index = spec.blocks.size();
    spec.blocks.push_back(
        make_block(std::string(m.method) + " estimate, run " + run_id,
                   {"t_s", "wind_m_s", "minus_sigma_m_s", "plus_sigma_m_s", "outlier_wind_m_s"},
                   {&t, &w, &lo, &hi, &flagged}));
    const std::string colour = series_colour(m.colour);
    if (std::string(m.method) == "ekf")
      plots += fmt::format(
          "{}DATA index {} using 1:3:4 with filledcurves fs transparent solid 0.2 "
          "noborder lc rgb \"{}\" title \"EKF ± 1σ\"",
          plots.empty() ? "plot " : ", \\\n     ", index, colour);
    plots += fmt::format("{}DATA index {} using 1:2 with lines {} lc rgb \"{}\" title \"{}\"",
                         plots.empty() ? "plot " : ", \\\n     ", index, kLineStyles[i], colour,
                         m.label);
    if (std::string(m.method) == "dynamic")
      plots += ", \\\n     DATA index " + std::to_string(index) +
               " using 1:5 with points pt 2 ps 0.8 lc rgb \"" + colour +
               "\" title \"dynamic, flagged outlier\"";
    present += (present.empty() ? "" : ", ") + std::string(m.label);
  }
  // The anemometer: its log over time, or its single reading as a line.
  const auto readings = store::get_anemometer(*ctx.db, run_id);
  std::vector<double> at, aw;
  std::optional<double> single = run.anemometer_m_s;
  for (const auto& r : readings) {
    if (r.t_s) {
      at.push_back(*r.t_s);
      aw.push_back(r.speed_m_s);
    } else {
      single = r.speed_m_s;
    }
  }
  if (!at.empty()) {
    spec.blocks.push_back(make_block("anemometer log", {"t_s", "wind_m_s"}, {&at, &aw}));
    plots += ", \\\n     DATA index " + std::to_string(spec.blocks.size() - 1) +
             " using 1:2 with linespoints pt 7 ps 0.5 lw 1 lc rgb \"black\" title \"anemometer\"";
  } else if (single) {
    plots += fmt::format(
        ", \\\n     {:.6g} with lines lw 1.5 dt 2 lc rgb \"black\" title \"anemometer {:.2f} m/s\"",
        *single, *single);
  }
  // The stored summary window (after the wind settled), shaded; without a
  // summary yet, the last window of the run as a dotted line.
  const SummarySpan span = summary_span(*ctx.db, run_id);
  std::string window_marks;
  if (span.found) {
    window_marks = shade_window(span);
  } else {
    const double window_start = t_end - ctx.options.summary_window_s;
    window_marks = fmt::format(
        "set arrow from {:.6g}, graph 0 to {:.6g}, graph 1 nohead dt 3 lc rgb \"#777777\"\n"
        "set label \"last {:.0f} s\" at {:.6g}, graph 0.97 offset 0.5,0 tc rgb \"#555555\"\n",
        window_start, window_start, ctx.options.summary_window_s, window_start);
  }
  const std::string throttle =
      run.throttle_pct
          ? " (throttle " + std::to_string(static_cast<int>(std::lround(*run.throttle_pct))) + " %)"
          : "";
  spec.body = plot_preamble("Wind estimates over time, run " + run_id + throttle, "time t (s)",
                            "wind speed W (m/s)", "outside right top box") +
              "set yrange [0:*]\n" + window_marks + plots + "\n";

  fig.caption = fmt::format(
      "Run {}: {} estimates of the wind at every frame (windbob-estimate with {}), "
      "{} dynamic-estimate frames flagged as outliers by their equation residual; "
      "{}",
      run_id, present, ctx.params_source, outliers,
      span_caption(span, ctx.options.summary_window_s));
  return draw(fig, spec, target);
}

}  // namespace windbob::reports
