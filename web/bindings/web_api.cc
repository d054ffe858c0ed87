// The JavaScript interface of the simulator page (embind): the page calls the
// model, the estimators and the signal filters of the pipeline through these
// functions only, so the page and windbob-simulate compute the same numbers.
//
// A configuration is a plain JS object in the page's units: ball_mass_kg,
// ball_diameter_m, string_length_m (pivot to the ball's surface, as measured;
// L = string + D/2 as in the manifest), drag_coefficient, wind_m_s,
// wind_dir_deg (0 along x), theta0_deg, phi0_deg, theta_dot0_rad_s,
// phi_dot0_rad_s, duration_s, sample_rate_hz, max_step_s.

#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "pipeline/estimate/ekf.h"
#include "pipeline/estimate/equilibrium_estimator.h"
#include "pipeline/estimate/window_summary.h"
#include "pipeline/model/derived.h"
#include "pipeline/model/scenario.h"
#include "pipeline/model/simulator.h"
#include "pipeline/signal/derivatives.h"
#include "web/bindings/free_swing_cd_fit.h"
#include "web/bindings/spherical_rk4.h"
#include "web/bindings/window_dynamic.h"

namespace windbob::web {
namespace {

using emscripten::val;
constexpr double kDeg = std::numbers::pi / 180.0;

val to_js(const std::vector<double>& v) {
  // Float64Array's constructor copies the view out of the wasm heap.
  return val::global("Float64Array").new_(emscripten::typed_memory_view(v.size(), v.data()));
}

std::vector<double> from_js(const val& array) {
  return emscripten::convertJSArrayToNumberVector<double>(array);
}

double number(const val& cfg, const char* key) {
  const val v = cfg[key];
  if (!v.isNumber())
    throw std::invalid_argument(std::string("configuration: '") + key +
                                "' is missing or not a number");
  return v.as<double>();
}

model::ParamsD params_of(const val& cfg) {
  model::ParamsD p;
  p.ball_mass_kg = number(cfg, "ball_mass_kg");
  p.ball_diameter_m = number(cfg, "ball_diameter_m");
  p.length_m = number(cfg, "string_length_m") + p.ball_diameter_m / 2;
  p.drag_coefficient = number(cfg, "drag_coefficient");
  if (!(p.ball_mass_kg > 0 && p.ball_diameter_m > 0 && p.length_m > 0 && p.drag_coefficient >= 0))
    throw std::invalid_argument("configuration: mass, diameter and length must be > 0, C_d >= 0");
  return p;
}

Eigen::Vector2d wind_of(const val& cfg) {
  const double w = number(cfg, "wind_m_s"), dir = number(cfg, "wind_dir_deg") * kDeg;
  return {w * std::cos(dir), w * std::sin(dir)};
}

// A preset of pipeline/model/scenario.cc in the page's units.
val preset_config(const std::string& name) {
  const model::Scenario s = model::preset_scenario(name);
  val cfg = val::object();
  cfg.set("name", s.name);
  cfg.set("ball_mass_kg", s.params.ball_mass_kg);
  cfg.set("ball_diameter_m", s.params.ball_diameter_m);
  cfg.set("string_length_m", s.params.length_m - s.params.ball_diameter_m / 2);
  cfg.set("drag_coefficient", s.params.drag_coefficient);
  cfg.set("wind_m_s", s.wind_m_s.norm());
  cfg.set("wind_dir_deg", std::atan2(s.wind_m_s.y(), s.wind_m_s.x()) / kDeg);
  cfg.set("theta0_deg", s.theta0_rad / kDeg);
  cfg.set("phi0_deg", s.phi0_rad / kDeg);
  cfg.set("theta_dot0_rad_s", s.theta_dot0_rad_s);
  cfg.set("phi_dot0_rad_s", s.phi_dot0_rad_s);
  cfg.set("duration_s", s.duration_s);
  cfg.set("sample_rate_hz", s.sample_rate_hz);
  cfg.set("max_step_s", s.max_step_s);
  return cfg;
}

val preset_names() {
  val out = val::array();
  for (const auto& n : model::preset_names()) out.call<void>("push", n);
  return out;
}

// The Cartesian simulator, exactly as windbob-simulate runs a scenario, and the
// spherical form beside it on the same grid.
val simulate(const val& cfg) {
  const model::ParamsD p = params_of(cfg);
  const Eigen::Vector2d wind = wind_of(cfg);
  const double theta0 = number(cfg, "theta0_deg") * kDeg, phi0 = number(cfg, "phi0_deg") * kDeg;
  const double theta_dot0 = number(cfg, "theta_dot0_rad_s"),
               phi_dot0 = number(cfg, "phi_dot0_rad_s");
  const double duration = number(cfg, "duration_s"), dt = 1.0 / number(cfg, "sample_rate_hz");
  const double max_step = number(cfg, "max_step_s");
  model::SlackReport slack;
  const auto samples =
      model::simulate(p, model::constant_wind(wind),
                      model::state_from_spherical(p.length_m, theta0, phi0, theta_dot0, phi_dot0),
                      duration, dt, max_step, &slack);
  std::vector<double> t, th, ph, x, y, z, tension;
  for (const auto& s : samples) {
    t.push_back(s.t_s);
    th.push_back(s.theta_rad);
    ph.push_back(s.phi_rad);
    x.push_back(s.p_m.x());
    y.push_back(s.p_m.y());
    z.push_back(s.p_m.z());
    tension.push_back(s.tension_n);
  }
  val out = val::object();
  out.set("t_s", to_js(t));
  out.set("theta_rad", to_js(th));
  out.set("phi_rad", to_js(ph));
  out.set("x_m", to_js(x));
  out.set("y_m", to_js(y));
  out.set("z_m", to_js(z));
  out.set("tension_n", to_js(tension));
  out.set("length_m", p.length_m);
  out.set("slack_steps", static_cast<double>(slack.slack_steps));
  out.set("first_slack_t_s", slack.first_slack_t_s);
  if (cfg["spherical"].isTrue()) {
    const SphericalTrajectory sph =
        simulate_spherical(p, model::constant_wind(wind), theta0, phi0, theta_dot0, phi_dot0,
                           duration, dt, max_step);
    out.set("spherical_theta_rad", to_js(sph.theta_rad));
    out.set("spherical_phi_rad", to_js(sph.phi_rad));
    out.set("spherical_non_finite_t_s", sph.first_non_finite_t_s);
  }
  return out;
}

// Closed forms and solved quantities at wind W (docs/physics.md).
val derived(const val& cfg, double wind_m_s) {
  const model::ParamsD p = params_of(cfg);
  const model::SmallOscillation so = model::small_oscillation(p, wind_m_s);
  val out = val::object();
  out.set("theta_eq_rad", so.theta_eq_rad);
  out.set("theta_eq_full_rad", model::equilibrium_theta_rad(p, wind_m_s));
  out.set("omega0_rad_s", so.omega0_rad_s);
  out.set("sigma_1_s", so.sigma_1_s);
  out.set("omega_d_rad_s", so.omega_d_rad_s);
  out.set("omega_still_rad_s", std::sqrt(p.gravity_m_s2 / p.length_m));
  out.set("reynolds", model::reynolds_number(p, wind_m_s));
  out.set("cd_correlation", wind_m_s > 0
                                ? model::sphere_cd_correlation(model::reynolds_number(p, wind_m_s))
                                : std::nan(""));
  out.set("length_m", p.length_m);
  return out;
}

val equilibrium_curve(const val& cfg, double max_wind_m_s, int n) {
  const model::ParamsD p = params_of(cfg);
  std::vector<double> w, th;
  for (int i = 0; i < n; ++i) {
    w.push_back(max_wind_m_s * i / (n - 1));
    th.push_back(model::equilibrium_theta_base_rad(p, w.back()));
  }
  val out = val::object();
  out.set("wind_m_s", to_js(w));
  out.set("theta_eq_rad", to_js(th));
  return out;
}

// The three estimators on one angle history; noise_rad > 0 is told to them
// (simulated data), 0 lets them measure it as the pipeline does.
val run_estimators(const model::ParamsD& p, estimate::AngleHistory h, double noise_rad) {
  signal::DerivativeOptions d_opts;  // the kinematics stage's default filter
  const signal::Derivatives d = signal::differentiate(h.t_s, h.theta_rad, d_opts);
  h.theta_dot_rad_s = d.first;
  h.theta_ddot_rad_s2 = d.second;
  estimate::EquilibriumOptions eq_opts;
  eq_opts.measurement_noise_rad = noise_rad;
  const estimate::WindSeries eq = estimate::estimate_equilibrium(p, h, eq_opts);
  const estimate::WindSeries dyn = estimate_dynamic_gauss_newton(p, h, 2);
  estimate::EkfOptions ekf_opts;
  ekf_opts.measurement_noise_rad = noise_rad;
  const estimate::EkfPass pass = estimate::run_ekf(p, h, ekf_opts);
  const estimate::WindSeries ekf = estimate::ekf_wind(h, pass);

  val out = val::object();
  out.set("t_s", to_js(h.t_s));
  out.set("theta_rad", to_js(h.theta_rad));
  out.set("equilibrium_m_s", to_js(eq.wind_m_s));
  out.set("dynamic_m_s", to_js(dyn.wind_m_s));
  out.set("ekf_m_s", to_js(ekf.wind_m_s));
  out.set("ekf_sigma_m_s", to_js(ekf.sigma_m_s));
  out.set("ekf_noise_rad", pass.measurement_noise_rad);
  out.set("ekf_noise_source", pass.measurement_noise_source);
  // Mean and std over the last 10 s, as windbob-summarize reports them.
  const double t_end = h.t_s.back();
  const bool long_enough = t_end - h.t_s.front() >= 10.0;
  out.set("window_ok", long_enough);
  if (long_enough) {
    const estimate::TimeWindow win = estimate::last_window(h.t_s.front(), t_end, 10.0);
    for (const auto* s : {&eq, &dyn, &ekf}) {
      const estimate::WindowStats st = estimate::window_stats(s->t_s, s->wind_m_s, win);
      val m = val::object();
      m.set("mean_m_s", st.mean);
      m.set("std_m_s", st.std);
      m.set("n", static_cast<double>(st.n));
      out.set(s->method + "_window", m);
    }
  }
  return out;
}

// Simulated measurements: the in-plane angle atan2(x, −z) a side-on camera
// sees, at `fps`, with Gaussian noise of σ noise_deg (seeded).
val estimators_on_simulation(const val& cfg, double noise_deg, double fps, unsigned seed) {
  const model::ParamsD p = params_of(cfg);
  const Eigen::Vector2d wind = wind_of(cfg);
  const auto samples =
      model::simulate(p, model::constant_wind(wind),
                      model::state_from_spherical(p.length_m, number(cfg, "theta0_deg") * kDeg,
                                                  number(cfg, "phi0_deg") * kDeg,
                                                  number(cfg, "theta_dot0_rad_s"),
                                                  number(cfg, "phi_dot0_rad_s")),
                      number(cfg, "duration_s"), 1.0 / fps, number(cfg, "max_step_s"));
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_deg * kDeg);
  estimate::AngleHistory h;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    h.frame.push_back(static_cast<std::int64_t>(k));
    h.t_s.push_back(samples[k].t_s);
    h.theta_rad.push_back(std::atan2(samples[k].p_m.x(), -samples[k].p_m.z()) + noise(rng));
  }
  val out = run_estimators(p, h, noise_deg * kDeg);
  out.set("true_wind_m_s", wind.x());
  return out;
}

// The user's θ(t): the noise is measured from the data as the pipeline does.
val estimators_on_data(const val& cfg, const val& t_js, const val& theta_js) {
  const model::ParamsD p = params_of(cfg);
  estimate::AngleHistory h;
  h.t_s = from_js(t_js);
  h.theta_rad = from_js(theta_js);
  if (h.t_s.size() < 10) throw std::invalid_argument("fewer than 10 samples");
  for (std::size_t k = 0; k < h.t_s.size(); ++k) h.frame.push_back(static_cast<std::int64_t>(k));
  h.theta_dot_rad_s.assign(h.size(), std::nan(""));
  h.theta_ddot_rad_s2.assign(h.size(), std::nan(""));
  h.validate(false);
  return run_estimators(p, h, 0.0);
}

val fit_cd(const val& cfg, const val& t_js, const val& theta_js) {
  const CdFit f = fit_free_swing_cd(params_of(cfg), from_js(t_js), from_js(theta_js), 0.05, 2.0);
  val out = val::object();
  out.set("drag_coefficient", f.drag_coefficient);
  out.set("rms_rad", f.rms_rad);
  out.set("evaluations", f.evaluations);
  return out;
}

// Exceptions become a JS object {error: message} instead of an opaque pointer.
template <typename F>
val guarded(F&& f) {
  try {
    return f();
  } catch (const std::exception& e) {
    val out = val::object();
    out.set("error", std::string(e.what()));
    return out;
  }
}

}  // namespace
}  // namespace windbob::web

EMSCRIPTEN_BINDINGS(windbob_web) {
  using namespace windbob::web;
  using emscripten::val;
  emscripten::function("presetNames", &preset_names);
  emscripten::function(
      "presetConfig", +[](std::string n) { return guarded([&] { return preset_config(n); }); });
  emscripten::function(
      "simulate", +[](val c) { return guarded([&] { return simulate(c); }); });
  emscripten::function(
      "derived", +[](val c, double w) { return guarded([&] { return derived(c, w); }); });
  emscripten::function(
      "equilibriumCurve",
      +[](val c, double w, int n) { return guarded([&] { return equilibrium_curve(c, w, n); }); });
  emscripten::function(
      "estimatorsOnSimulation", +[](val c, double noise, double fps, unsigned seed) {
        return guarded([&] { return estimators_on_simulation(c, noise, fps, seed); });
      });
  emscripten::function(
      "estimatorsOnData",
      +[](val c, val t, val th) { return guarded([&] { return estimators_on_data(c, t, th); }); });
  emscripten::function(
      "fitCd", +[](val c, val t, val th) { return guarded([&] { return fit_cd(c, t, th); }); });
}
