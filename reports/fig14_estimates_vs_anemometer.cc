// Fig. 14 of the paper: per throttle, each method's mean ± std over the last
// window against the anemometer, with the throttle → wind calibration line;
// drawn for the base model and again for the diagnosed one.

#include <cmath>
#include <iterator>
#include <map>

#include <fmt/format.h>

#include "pipeline/store/estimates.h"
#include "reports/figures.h"

namespace windbob::reports {

namespace {

// Each estimator's points, in the order of kEstimatorLooks.
struct Marker {
  int point_type;
  double offset_pct;  // side by side at each throttle
};
const Marker kMarkers[] = {{5, -1.2}, {9, -0.4}, {7, 0.4}, {11, 1.2}};
static_assert(std::size(kMarkers) == std::size(kEstimatorLooks));
// The calibration line drawn: the EKF's, the estimate the paper recommends.
constexpr const char* kCalibrationMethod = "ekf";

}  // namespace

namespace {

PageFigure fig14_for_model(const FigureTarget& target, const std::string& model, PageFigure fig,
                           const std::string& stem) {
  const ReportContext& ctx = *target.ctx;
  const auto summaries = store::list_summaries(*ctx.db, model);
  if (summaries.empty())
    return missing(fig,
                   "No per-run summaries are in the store yet (windbob-summarize has not run).");

  FigureSpec spec;
  spec.stem = stem;
  std::string plots;
  double window_s = 0, thr_min = 1e9, thr_max = -1e9;
  // Anemometer mean ± std per run (the same in every method's row).
  std::map<std::string, std::pair<double, const store::SummaryRecord*>> anemometer;
  for (std::size_t i = 0; i < std::size(kEstimatorLooks); ++i) {
    const EstimatorLook& m = kEstimatorLooks[i];
    std::vector<double> thr, mean, sd;
    for (const auto& s : summaries) {
      if (s.method != m.method || !s.mean_m_s) continue;
      const store::RunRecord* run = ctx.run(s.run_id);
      if (!run || !run->throttle_pct) continue;
      thr.push_back(*run->throttle_pct + kMarkers[i].offset_pct);
      mean.push_back(*s.mean_m_s);
      sd.push_back(s.std_m_s.value_or(0));
      window_s = s.window_s;
      thr_min = std::min(thr_min, *run->throttle_pct);
      thr_max = std::max(thr_max, *run->throttle_pct);
      if (s.anemometer_mean_m_s) anemometer[s.run_id] = {*run->throttle_pct, &s};
    }
    if (thr.empty()) continue;
    spec.blocks.push_back(make_block(std::string(m.method) + ": mean and std per run",
                                     {"throttle_pct_offset", "mean_m_s", "std_m_s"},
                                     {&thr, &mean, &sd}));
    plots += fmt::format(
        "{}DATA index {} using 1:2:3 with yerrorbars pt {} ps 1.3 lw 1.5 lc rgb \"{}\" "
        "title \"{}\"",
        plots.empty() ? "plot " : ", \\\n     ", spec.blocks.size() - 1, kMarkers[i].point_type,
        series_colour(m.colour), m.label);
  }
  if (plots.empty())
    return missing(fig, "The summaries have no run with a throttle setting to plot against.");
  std::vector<double> at, am, as;
  for (const auto& [run_id, v] : anemometer) {
    at.push_back(v.first);
    am.push_back(*v.second->anemometer_mean_m_s);
    as.push_back(v.second->anemometer_std_m_s.value_or(0));
  }
  if (!at.empty()) {
    spec.blocks.push_back(make_block("anemometer: mean and std over the same window",
                                     {"throttle_pct", "mean_m_s", "std_m_s"}, {&at, &am, &as}));
    plots += ", \\\n     DATA index " + std::to_string(spec.blocks.size() - 1) +
             " using 1:2:3 with yerrorbars pt 4 ps 1.8 lw 1.5 lc rgb \"black\" title "
             "\"anemometer\"";
  }
  std::string calibration_text = "No calibration line is stored.";
  for (const auto& c : store::list_calibrations(*ctx.db, model)) {
    if (c.method != kCalibrationMethod) continue;
    plots += fmt::format(
        ", \\\n     {:.8g} + {:.8g} * x with lines lw 1.5 dt 2 lc rgb \"{}\" title "
        "\"EKF calibration: W = {:.3f} + {:.4f} · throttle\"",
        c.intercept_m_s, c.slope_m_s_per_pct, series_colour(2), c.intercept_m_s,
        c.slope_m_s_per_pct);
    calibration_text = fmt::format(
        "Dashed: the EKF's throttle → wind calibration line, W = ({:.3f} ± {:.3f}) m/s + "
        "({:.4f} ± {:.4f}) m/s per % × throttle, fitted to {} runs (residual RMS {:.3f} "
        "m/s).",
        c.intercept_m_s, c.intercept_sigma_m_s.value_or(NAN), c.slope_m_s_per_pct,
        c.slope_sigma_m_s_per_pct.value_or(NAN), static_cast<long long>(c.n_runs),
        c.residual_rms_m_s);
  }
  const std::string title = fmt::format(
      "Wind per throttle (model {}): estimates (mean ± std of the last {:.0f} s) and the "
      "anemometer",
      model, window_s);
  spec.body =
      plot_preamble(title, "blower throttle (%)", "wind speed W (m/s)", "top left box opaque") +
      fmt::format("set xrange [{:g}:{:g}]\nset yrange [0:*]\n", thr_min - 5, thr_max + 5) + plots +
      "\n";
  fig.caption = "Model: " + model + ". " +
                fmt::format(
                    "Each wind run's estimates averaged over its last {:.0f} s, per method (bars: "
                    "± one standard deviation over the window; methods set side by side around "
                    "each throttle), and the anemometer's mean ± std over the same window. ",
                    window_s) +
                calibration_text;
  return draw(fig, spec, target);
}

}  // namespace

PageFigure fig14_estimates_vs_anemometer(const FigureTarget& target) {
  PageFigure fig =
      page_figure("fig14", "Fig. 14 — Wind estimates per throttle against the anemometer");
  return fig14_for_model(target, store::kBaseModel, fig, "fig14_estimates_vs_anemometer");
}

std::optional<PageFigure> fig14_diagnosed(const FigureTarget& target) {
  const std::string model = store::diagnosed_estimate_model(*target.ctx->db);
  if (model.empty()) return std::nullopt;
  PageFigure fig =
      page_figure("fig14_diagnosed", "Fig. 14 with the diagnosed model (" + model + ")");
  return fig14_for_model(target, model, fig, "fig14_estimates_vs_anemometer_diagnosed");
}

}  // namespace windbob::reports
