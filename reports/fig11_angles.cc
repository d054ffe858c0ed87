// Fig. 11 of the paper: θ, θ̇ and θ̈ of one run with the model's simulation of
// the same run laid over them.

#include <cmath>

#include <fmt/format.h>

#include "reports/figures.h"
#include "reports/run_simulation.h"
#include "reports/summary_window_marks.h"

namespace windbob::reports {

namespace {
std::vector<double> degrees(const std::vector<double>& rad) {
  std::vector<double> d(rad.size());
  for (std::size_t i = 0; i < rad.size(); ++i) d[i] = rad[i] * 180 / M_PI;
  return d;
}
}  // namespace

PageFigure fig11_angles(const FigureTarget& target) {
  const ReportContext& ctx = *target.ctx;
  PageFigure fig =
      page_figure("fig11", "Fig. 11 — Angle, rate and acceleration with the simulated run");
  if (!ctx.featured_run_id) return missing(fig, "No run with angles in this store yet.");
  const std::string& run_id = *ctx.featured_run_id;
  const store::AngleTrack track = store::read_angle_track(*ctx.db, run_id);
  if (track.size() == 0)
    return missing(fig, "Run " + run_id + " has no angles yet (windbob-kinematics has not run).");
  const store::RunRecord& run = *ctx.run(run_id);

  const bool wind_run = run.kind == "wind";
  const RunWind wind = wind_run ? overlay_wind(ctx, run, track) : RunWind{0.0, "still air"};
  const SimulatedRun sim =
      wind_run ? simulate_like_run(ctx.params, track, wind.wind_m_s) : SimulatedRun{};
  const auto filter = store::read_filter_description(*ctx.db, run_id);
  std::string filter_text = "rates as stored by windbob-kinematics";
  if (filter) {
    filter_text = "rates by " + filter->method;
    if (filter->order_n) filter_text += ", order " + std::to_string(*filter->order_n);
    if (filter->cutoff_hz) filter_text += fmt::format(", cut-off {:.3g} Hz", *filter->cutoff_hz);
  }
  if (wind_run)
    fig.caption = fmt::format(
        "Run {}: measured angle θ (θ > 0 downwind), its rate and acceleration ({}), "
        "solid; the model simulated from rest in a wind of {}, reached by a {:.1f} s "
        "ramp aligned with the measured rise, dashed (parameters: {}).",
        run_id, filter_text, wind.source, sim.ramp_s, ctx.params_source);
  else
    fig.caption = fmt::format(
        "Run {} ({}): measured angle θ, its rate and acceleration ({}). The free "
        "swing's simulation is in Fig. 9.",
        run_id, run.kind, filter_text);
  const SummarySpan span = wind_run ? summary_span(*ctx.db, run_id) : SummarySpan{};
  if (span.found) {
    fig.caption += " In every panel, ";
    fig.caption += span_caption(span, ctx.options.summary_window_s);
  }

  const auto th = degrees(track.theta_rad), thd = degrees(track.theta_dot_rad_s),
             thdd = degrees(track.theta_ddot_rad_s2);
  FigureSpec spec;
  spec.stem = "fig11_angles";
  spec.height_px = 1000;
  spec.blocks.push_back(make_block("measured, run " + run_id,
                                   {"t_s", "theta_deg", "theta_dot_deg_s", "theta_ddot_deg_s2"},
                                   {&track.t_s, &th, &thd, &thdd}));
  const auto sth = degrees(sim.theta_rad), sthd = degrees(sim.theta_dot_rad_s),
             sthdd = degrees(sim.theta_ddot_rad_s2);
  spec.blocks.push_back(make_block("simulated (" + wind.source + ")",
                                   {"t_s", "theta_deg", "theta_dot_deg_s", "theta_ddot_deg_s2"},
                                   {&sim.t_s, &sth, &sthd, &sthdd}));
  const std::string measured = series_colour(0), simulated = series_colour(3);
  const std::string sim_title = wind_run ? "simulated" : "";
  std::string body =
      "set multiplot layout 3,1 margins 0.1,0.97,0.07,0.94 spacing 0,0.04\n"
      "set title " +
      gnuplot_string("Angle history of run " + run_id) +
      "\n"
      "set grid\nset key top right box opaque\nset format x \"\"\n" +
      shade_window(span);
  const char* labels[] = {"angle θ (deg)", "rate dθ/dt (deg/s)", "acceleration d²θ/dt² (deg/s²)"};
  for (int k = 0; k < 3; ++k) {
    if (k == 1) body += "unset title\nset key off\nunset label 1\n";
    if (k == 2) body += "set format x \"%g\"\nset xlabel \"time t (s)\"\n";
    body += std::string("set ylabel \"") + labels[k] + "\"\n";
    body += "plot DATA index 0 using 1:" + std::to_string(k + 2) + " with lines lw 1.2 lc rgb \"" +
            measured + "\" title \"measured\"";
    if (wind_run)
      body += ", \\\n     DATA index 1 using 1:" + std::to_string(k + 2) +
              " with lines lw 1.5 dt 2 lc rgb \"" + simulated + "\" title \"simulated\"";
    body += "\n";
  }
  body += "unset multiplot\n";
  spec.body = body;
  return draw(fig, spec, target);
}

}  // namespace windbob::reports
