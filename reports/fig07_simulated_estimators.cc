// Fig. 7 of the paper: the wind estimators on the simulated scenario — the ball
// hangs at rest when a steady 4.35 m/s wind starts, sampled like a 30 fps camera.

#include <cmath>

#include <fmt/format.h>

#include "pipeline/estimate/dynamic_estimator.h"
#include "pipeline/estimate/ekf.h"
#include "pipeline/estimate/equilibrium_estimator.h"
#include "pipeline/model/pendulum.h"
#include "pipeline/model/scenario.h"
#include "reports/figures.h"

namespace windbob::reports {

namespace {
constexpr double kShownDuration_s = 10;
constexpr double kCameraFps = 30;
constexpr double kEkfStart_m_s = 2.5;     // the paper's filter start
constexpr double kNoiseFloor_rad = 1e-5;  // noise-free data: the estimators' floor
}  // namespace

PageFigure fig07_simulated_estimators(const FigureTarget& target) {
  const ReportContext& ctx = *target.ctx;
  model::Scenario sc = model::preset_scenario("fig7");
  sc.params = ctx.params;
  const double true_wind = sc.wind_m_s.x();

  PageFigure fig = page_figure("fig07", "Fig. 7 — Wind estimators on the simulated scenario");

  const auto samples = model::simulate(sc.params, sc.wind(), sc.initial_state(), kShownDuration_s,
                                       1.0 / kCameraFps, sc.max_step_s);
  // The paper's ideal case: θ and its rates known exactly at every frame.
  estimate::AngleHistory h;
  std::vector<double> truth, theta_deg;
  for (const auto& s : samples) {
    const double x = s.p_m.x(), z = s.p_m.z();
    const double theta = std::atan2(x, -z);  // planar, θ > 0 downwind (+x)
    const double theta_dot = (-z * s.v_m_s.x() + x * s.v_m_s.z()) / (x * x + z * z);
    h.frame.push_back(static_cast<std::int64_t>(h.frame.size()));
    h.t_s.push_back(s.t_s);
    h.theta_rad.push_back(theta);
    h.theta_dot_rad_s.push_back(theta_dot);
    h.theta_ddot_rad_s2.push_back(
        model::planar_theta_ddot(sc.params, theta, theta_dot, s.wind_m_s.x()));
    truth.push_back(s.wind_m_s.x());
    theta_deg.push_back(theta * 180 / M_PI);
  }
  estimate::EquilibriumOptions eo;
  eo.measurement_noise_rad = kNoiseFloor_rad;
  const estimate::WindSeries eq = estimate::estimate_equilibrium(sc.params, h, eo);
  estimate::DynamicOptions dyn_options;
  dyn_options.acceleration_noise_rad_s2 = 1e-6;
  const estimate::WindSeries dyn = estimate::estimate_dynamic(sc.params, h, dyn_options);
  estimate::EkfOptions ekf_options;
  ekf_options.initial_wind_m_s = kEkfStart_m_s;
  ekf_options.measurement_noise_rad = kNoiseFloor_rad;
  const estimate::WindSeries ekf =
      estimate::ekf_wind(h, estimate::run_ekf(sc.params, h, ekf_options));
  std::vector<double> ekf_lo(ekf.size()), ekf_hi(ekf.size());
  for (std::size_t k = 0; k < ekf.size(); ++k) {
    ekf_lo[k] = ekf.wind_m_s[k] - ekf.sigma_m_s[k];
    ekf_hi[k] = ekf.wind_m_s[k] + ekf.sigma_m_s[k];
  }
  // When the EKF comes within 2 % of the truth and stays there.
  double settled_s = h.t_s.front();
  for (std::size_t k = 0; k < ekf.size(); ++k)
    if (!(std::abs(ekf.wind_m_s[k] - truth[k]) <= 0.02 * truth[k])) settled_s = h.t_s[k];

  fig.caption = fmt::format(
      "Simulation: the ball hangs at rest when a steady {:.2f} m/s wind starts at t = 0 "
      "(model parameters: {}), sampled at {:.0f} frames/s with θ, θ̇ and θ̈ known "
      "exactly. The equilibrium estimate assumes the ball hangs still at every "
      "sample, so it swings with the ball and settles only as the oscillation decays; "
      "the dynamic estimate inverts the equation of motion and is exact from the "
      "start; the EKF, started at {:.1f} m/s, is within 2 % of the true wind from "
      "t = {:.2f} s on (the paper: about half a second).",
      true_wind, ctx.params_source, kCameraFps, kEkfStart_m_s, settled_s);

  FigureSpec spec;
  spec.stem = "fig07_simulated_estimators";
  spec.blocks.push_back(
      make_block("simulated Fig. 7 scenario",
                 {"t_s", "true_wind_m_s", "equilibrium_m_s", "dynamic_m_s", "ekf_m_s",
                  "ekf_minus_sigma_m_s", "ekf_plus_sigma_m_s", "theta_deg"},
                 {&h.t_s, &truth, &eq.wind_m_s, &dyn.wind_m_s, &ekf.wind_m_s, &ekf_lo, &ekf_hi,
                  &theta_deg}));
  spec.body = fmt::format(
      R"gp(set multiplot layout 2,1 margins 0.09,0.97,0.09,0.93 spacing 0,0.06
set title "Wind estimators on simulated data (true wind {:.2f} m/s, at rest at t = 0)"
set ylabel "wind speed W (m/s)"
set xrange [0:{:g}]
set yrange [0:*]
set grid
set key bottom right box opaque
plot DATA index 0 using 1:6:7 with filledcurves fs transparent solid 0.25 noborder lc rgb "{}" title "EKF ± 1σ", \
     DATA index 0 using 1:3 with lines lw 1.5 lc rgb "{}" title "equilibrium", \
     DATA index 0 using 1:4 with lines lw 2.5 lc rgb "{}" title "dynamic", \
     DATA index 0 using 1:5 with lines lw 1.5 lc rgb "{}" title "EKF (started at {:.1f} m/s)", \
     DATA index 0 using 1:2 with lines lw 1.5 dt 2 lc rgb "black" title "true wind"
unset title
set xlabel "time t (s)"
set ylabel "angle θ (deg)"
set yrange [*:*]
set key off
plot DATA index 0 using 1:8 with lines lw 1.5 lc rgb "#555555" title "simulated θ"
unset multiplot)gp",
      true_wind, kShownDuration_s, series_colour(2), series_colour(1), series_colour(0),
      series_colour(2), kEkfStart_m_s);
  return draw(fig, spec, target);
}

}  // namespace windbob::reports
