// Fig. 9 of the paper: the free swing (released from rest near 84°, blower off)
// and the fitted model, with the residual below.

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "pipeline/fit/fit_parameters.h"
#include "pipeline/fit/trajectory_fit.h"
#include "reports/figures.h"

namespace windbob::reports {

namespace {
constexpr double kRad2Deg = 180 / M_PI;

// 1, 2 or 5 times a power of ten, the nearest at or below x.
double nice_step(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= x) return m * p;
  return p;
}
}  // namespace

PageFigure fig09_free_swing_fit(const FigureTarget& target) {
  const ReportContext& ctx = *target.ctx;
  PageFigure fig = page_figure("fig09", "Fig. 9 — Free-swing model fit");
  if (!ctx.free_swing_run_id)
    return missing(fig, "The campaign has no free-swing run, so there is no model fit to show.");
  if (!ctx.fit) return missing(fig, "No model fit is in the store yet (windbob-fit has not run).");
  const store::FitRunRecord* fr = nullptr;
  for (const auto& r : ctx.fit->runs) {
    const store::RunRecord* run = ctx.run(r.run_id);
    if (run && run->kind == "free_swing") {
      fr = &r;
      break;
    }
  }
  if (!fr)
    return missing(fig, "The newest fit (fit " + std::to_string(ctx.fit->fit_id) +
                            ") did not use a free-swing run.");
  const std::string& run_id = fr->run_id;
  const store::AngleTrack track = store::read_angle_track(*ctx.db, run_id);
  if (track.size() == 0) return missing(fig, "Run " + run_id + " has no angles in the store.");

  // The fitted model at the measured times inside the fit window.
  std::array<double, fit::kNumRunParams> values{};
  for (int i = 0; i < fit::kNumRunParams; ++i) {
    const std::string name(fit::name(static_cast<fit::RunParam>(i)));
    for (const auto& p : fr->params)
      if (p.param == name) values[static_cast<std::size_t>(i)] = p.value;
  }
  const store::FitParam* ts = ctx.fit->find(std::string(fit::name(fit::GlobalParam::time_scale)));
  const double time_scale = ts ? ts->value : 1.0;
  std::vector<double> t_win, theta_win;
  for (std::size_t k = 0; k < track.size(); ++k)
    if (track.t_s[k] >= fr->t_start_s - 1e-9 && track.t_s[k] <= fr->t_end_s + 1e-9 &&
        std::isfinite(track.theta_rad[k])) {
      t_win.push_back(track.t_s[k]);
      theta_win.push_back(track.theta_rad[k]);
    }
  if (t_win.size() < 2) return missing(fig, "Run " + run_id + " has no angles in its fit window.");
  const std::vector<double> sim = fit::simulate_run(ctx.params, time_scale, values, t_win);
  std::vector<double> meas_deg, sim_deg, res_deg;
  for (std::size_t k = 0; k < t_win.size(); ++k) {
    meas_deg.push_back(theta_win[k] * kRad2Deg);
    sim_deg.push_back(sim[k] * kRad2Deg);
    res_deg.push_back((theta_win[k] - sim[k]) * kRad2Deg);
  }
  std::vector<double> all_deg(track.size());
  for (std::size_t k = 0; k < track.size(); ++k) all_deg[k] = track.theta_rad[k] * kRad2Deg;

  // A symmetric residual axis with a few round tics.
  double res_max = 0;
  for (double r : res_deg) res_max = std::max(res_max, std::abs(r));
  const double res_tic = nice_step(std::max(res_max, 1e-6) / 1.2);
  const double res_range = std::max(res_tic * 2.5, res_max * 1.15);

  FigureSpec spec;
  spec.stem = "fig09_free_swing_fit";
  spec.height_px = 900;
  spec.blocks.push_back(
      make_block("measured θ, whole run " + run_id, {"t_s", "theta_deg"}, {&track.t_s, &all_deg}));
  spec.blocks.push_back(make_block("fit window: measured, fitted model, residual",
                                   {"t_s", "theta_measured_deg", "theta_model_deg", "residual_deg"},
                                   {&t_win, &meas_deg, &sim_deg, &res_deg}));
  spec.body = fmt::format(
      R"gp(set multiplot
set title "Free swing (run {}): measured angle and fitted model (C_d = {:.4f})"
set origin 0,0.3
set size 1,0.7
set lmargin 12
set rmargin 3
set bmargin 0
set format x ""
set xrange [{:.6g}:{:.6g}]
set grid
set key top right box opaque
set ylabel "angle θ (deg)"
plot DATA index 0 using 1:2 with lines lw 3 lc rgb "#B0C4DE" title "measured (outside the fit window)", \
     DATA index 1 using 1:2 with lines lw 1.5 lc rgb "{}" title "measured", \
     DATA index 1 using 1:3 with lines lw 1.5 dt 2 lc rgb "{}" title "fitted model"
unset title
set origin 0,0
set size 1,0.3
set tmargin 1
set bmargin 4
set yrange [-{:g}:{:g}]
set ytics {:g}
set format x "%g"
set xlabel "time t (s)"
set ylabel "residual (deg)"
set key off
plot DATA index 1 using 1:4 with lines lw 1 lc rgb "#555555" title "measured − model", \
     0 with lines lc rgb "black" notitle
unset multiplot)gp",
      run_id, ctx.params.drag_coefficient, track.t_s.front(), track.t_s.back(), series_colour(0),
      series_colour(3), res_range, res_range, res_tic);

  const store::FitParam* cd = ctx.fit->find("cd");
  std::string extra;
  for (const auto& p : ctx.fit->params) {
    if (p.param == "cd") continue;
    extra += fmt::format("; {} = {:.5g}", p.param, p.value);
  }
  fig.caption = fmt::format(
      "Run {}, released from rest in still air: measured θ and the model simulated "
      "with the fitted parameters (fit {}, model {}, {}) over the fit window {:.2f}–{:.2f} "
      "s, residual below. Fitted C_d = {:.4f}{}{}; residual RMS {:.3f}° over {} samples "
      "(whole fit: {:.3f}°){}.",
      run_id, static_cast<long long>(ctx.fit->fit_id), ctx.fit->model,
      ctx.fit->converged ? "converged" : "NOT converged", fr->t_start_s, fr->t_end_s,
      ctx.params.drag_coefficient,
      cd && cd->sigma ? " ± " + std::to_string(*cd->sigma).substr(0, 8) : std::string(),
      ctx.fit->cd_theory
          ? ", sphere correlation " + std::to_string(*ctx.fit->cd_theory).substr(0, 5)
          : std::string(),
      fr->rms_rad * kRad2Deg, static_cast<long long>(fr->n_samples),
      ctx.fit->residual_rms_rad * kRad2Deg, extra);
  return draw(fig, spec, target);
}

}  // namespace windbob::reports
