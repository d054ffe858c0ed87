// Fig. 12 of the paper: (a) every wind run's angle history against the model's
// simulation of it, with the predicted equilibrium; (b) the predicted
// equilibrium angle against wind speed, with the runs' measured angles.

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "pipeline/model/derived.h"
#include "reports/figures.h"
#include "reports/run_simulation.h"

namespace windbob::reports {

namespace {

constexpr double kRad2Deg = 180 / M_PI;
constexpr double kShownAfterRamp_s = 20;  // the transient; the rest is steady

std::string throttle_label(const store::RunRecord& r) {
  if (r.throttle_pct) return fmt::format("{:.0f} %", *r.throttle_pct);
  return r.run_id;
}

}  // namespace

PageFigure fig12a_throttle_histories(const FigureTarget& target) {
  const ReportContext& ctx = *target.ctx;
  PageFigure fig =
      page_figure("fig12a", "Fig. 12a — Angle histories per throttle, measured and simulated");
  FigureSpec spec;
  spec.stem = "fig12a_throttle_histories";
  std::string plots, winds;
  double t_max = 0, t_shown = 0;
  std::size_t i = 0;
  for (const store::RunRecord* run : ctx.wind_runs()) {
    const store::AngleTrack track = store::read_angle_track(*ctx.db, run->run_id);
    if (track.size() == 0) continue;
    const RunWind wind = overlay_wind(ctx, *run, track);
    const SimulatedRun sim = simulate_like_run(ctx.params, track, wind.wind_m_s);
    std::vector<double> th(track.size()), sth(sim.t_s.size());
    for (std::size_t k = 0; k < th.size(); ++k) th[k] = track.theta_rad[k] * kRad2Deg;
    for (std::size_t k = 0; k < sth.size(); ++k) sth[k] = sim.theta_rad[k] * kRad2Deg;
    spec.blocks.push_back(
        make_block("measured, run " + run->run_id, {"t_s", "theta_deg"}, {&track.t_s, &th}));
    spec.blocks.push_back(make_block("simulated, run " + run->run_id + " (" + wind.source + ")",
                                     {"t_s", "theta_deg"}, {&sim.t_s, &sth}));
    const double eq = model::equilibrium_theta_rad(ctx.params, wind.wind_m_s) * kRad2Deg;
    const std::string colour = series_colour(i);
    const std::string label = throttle_label(*run);
    plots += fmt::format(
        "{}DATA index {} using 1:2 with lines lw 1.3 lc rgb \"{}\" title {}, \\\n"
        "     DATA index {} using 1:2 with lines lw 1.5 dt 2 lc rgb \"{}\" notitle, \\\n"
        "     {:.6g} with lines lw 1 dt 3 lc rgb \"{}\" notitle",
        plots.empty() ? "plot " : ", \\\n     ", 2 * i, colour, gnuplot_string(label + " throttle"),
        2 * i + 1, colour, eq, colour);
    winds += fmt::format("{}{}: {}", winds.empty() ? "" : "; ", label, wind.source);
    t_max = std::max(t_max, track.t_s.back());
    t_shown = std::max(t_shown, sim.wind_start_s + sim.ramp_s + kShownAfterRamp_s);
    ++i;
  }
  if (i == 0) return missing(fig, "No wind run has angles in this store yet.");
  fig.caption = fmt::format(
      "Measured θ (solid), the model simulated from rest in each run's wind (dashed) "
      "and the predicted equilibrium angle (dotted), one colour per throttle; the "
      "first {:.0f} s after the blower's ramp are shown. Winds: {}. Parameters: {}.",
      kShownAfterRamp_s, winds, ctx.params_source);
  const std::string xrange = fmt::format("set xrange [0:{:g}]\n", std::min(t_max, t_shown));
  spec.width_px = 1400;
  // Key entries for the line styles, shared by every throttle's colour.
  plots +=
      ", \\\n     NaN with lines lw 1.5 dt 2 lc rgb \"black\" title \"simulated\", \\\n"
      "     NaN with lines lw 1 dt 3 lc rgb \"black\" title \"predicted equilibrium\"";
  spec.body = plot_preamble(
                  "Pendulum angle per throttle: measured (solid), simulated (dashed), equilibrium "
                  "(dotted)",
                  "time t (s)", "angle θ (deg)", "outside right top box") +
              xrange + plots + "\n";
  return draw(fig, spec, target);
}

PageFigure fig12b_equilibrium_angle(const FigureTarget& target) {
  const ReportContext& ctx = *target.ctx;
  PageFigure fig =
      page_figure("fig12b", "Fig. 12b — Predicted equilibrium angle against wind speed");

  // Measured points: runs with an anemometer reading, last-window mean ± std.
  std::vector<double> pw, pt, ps, pthr;
  double w_max = 7.0;
  for (const store::RunRecord* run : ctx.wind_runs()) {
    const auto anemometer = anemometer_wind(ctx, *run);
    if (!anemometer) continue;
    const store::AngleTrack track = store::read_angle_track(*ctx.db, run->run_id);
    const WindowStats late = last_window_theta(track, ctx.options.summary_window_s);
    if (late.n == 0) continue;
    pw.push_back(anemometer->mean_m_s);
    pt.push_back(late.mean * kRad2Deg);
    ps.push_back(late.std * kRad2Deg);
    pthr.push_back(run->throttle_pct.value_or(NAN));
    w_max = std::max(w_max, 1.15 * anemometer->mean_m_s);
  }
  std::vector<double> w, eq, eq_theory;
  model::ParamsD theory = ctx.params;
  for (double W = 0; W <= w_max + 1e-9; W += w_max / 200) {
    w.push_back(W);
    eq.push_back(model::equilibrium_theta_rad(ctx.params, W) * kRad2Deg);
    // C_d from the sphere correlation at this wind's Reynolds number.
    theory.drag_coefficient =
        model::sphere_cd_correlation(std::max(1.0, model::reynolds_number(ctx.params, W)));
    eq_theory.push_back(model::equilibrium_theta_rad(theory, W) * kRad2Deg);
  }
  FigureSpec spec;
  spec.stem = "fig12b_equilibrium_angle";
  spec.blocks.push_back(make_block("model equilibrium",
                                   {"wind_m_s", "theta_eq_deg", "theta_eq_sphere_cd_re_deg"},
                                   {&w, &eq, &eq_theory}));
  spec.blocks.push_back(
      make_block("runs: anemometer and last-window angle",
                 {"anemometer_m_s", "theta_mean_deg", "theta_std_deg", "throttle_pct"},
                 {&pw, &pt, &ps, &pthr}));
  spec.body =
      plot_preamble("Equilibrium angle of the pendulum in a steady wind", "wind speed W (m/s)",
                    "equilibrium angle θ_eq (deg)", "top left box opaque") +
      fmt::format(
          "set xrange [0:{:g}]\nset yrange [0:*]\n"
          "plot DATA index 0 using 1:2 with lines lw 2 lc rgb \"{}\" title \"model, C_d = "
          "{:.3f}\", \\\n"
          "     DATA index 0 using 1:3 with lines lw 1.5 dt 2 lc rgb \"{}\" title \"model, "
          "C_d(Re) sphere correlation\"{}\n",
          w_max, series_colour(0), ctx.params.drag_coefficient, series_colour(6),
          pw.empty() ? ""
                     : ", \\\n     DATA index 1 using 1:2:3 with yerrorbars pt 7 ps 1.2 "
                       "lc rgb \"#D55E00\" title \"runs: mean ± std of the last window\"");
  fig.caption = fmt::format(
      "tan θ_eq = c W²/(m g) with c = ½ ρ C_d A (parameters: {}), solid; the same with "
      "C_d taken from a sphere drag correlation at each wind's Reynolds number, "
      "dashed.{}",
      ctx.params_source,
      pw.empty() ? " No run has an anemometer reading or log in the store, so no "
                   "measured points are shown."
                 : " Points: each wind run's mean angle over its last window (bars ± "
                   "one std) at the anemometer's reading.");
  return draw(fig, spec, target);
}

}  // namespace windbob::reports
