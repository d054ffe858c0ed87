#include "pipeline/model/scenario.h"

#include <cmath>
#include <numbers>
#include <ostream>
#include <stdexcept>

#include "pipeline/core/units.h"
#include "pipeline/model/params_json.h"

namespace windbob::model {

const char* const kSimulationCsvHeader =
    "t_s,x_m,y_m,z_m,theta_rad,phi_rad,theta_dot_rad_s,phi_dot_rad_s,wind_x_m_s,wind_y_m_s,"
    "tension_n";

WindFunction Scenario::wind() const {
  if (wind_start_s <= 0 && wind_ramp_s <= 0) return constant_wind(wind_m_s);
  return ramped_wind(wind_m_s, wind_start_s, wind_ramp_s);
}

CartesianState Scenario::initial_state() const {
  return state_from_spherical(params.length_m, theta0_rad, phi0_rad, theta_dot0_rad_s,
                              phi_dot0_rad_s);
}

std::vector<std::string> preset_names() {
  return {"planar_wind", "large_swing", "conical_orbit", "out_of_plane_wind", "fig7"};
}

Scenario preset_scenario(const std::string& name) {
  Scenario s;
  s.name = name;
  if (name == "planar_wind") {
    s.wind_m_s = {3.0, 0.0};
    s.duration_s = 15;
  } else if (name == "large_swing") {
    s.theta0_rad = 84 * kRadPerDeg;
    s.duration_s = 30;
  } else if (name == "conical_orbit") {
    s.theta0_rad = 30 * kRadPerDeg;
    s.phi_dot0_rad_s =
        std::sqrt(s.params.gravity_m_s2 / (s.params.length_m * std::cos(s.theta0_rad)));
    s.duration_s = 20;
  } else if (name == "out_of_plane_wind") {
    s.theta0_rad = 30 * kRadPerDeg;
    s.theta_dot0_rad_s = 0.0;
    s.phi_dot0_rad_s = 2.0;
    s.wind_m_s = {3.0, 0.0};
    s.duration_s = 20;
  } else if (name == "fig7") {
    s.wind_m_s = {4.35, 0.0};
    s.duration_s = 30;  // long enough to see it settle at the equilibrium
  } else {
    std::string all;
    for (const auto& n : preset_names()) all += (all.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown preset '" + name + "' (known: " + all + ")");
  }
  return s;
}

Scenario scenario_from_json(const JsonReader& in) {
  in.require_object();
  Scenario s;
  s.name = in.string_or("name", "scenario");
  if (in.has("params")) s.params = params_from_json(in.child("params"));
  if (in.has("initial")) {
    const JsonReader ini = in.child("initial");
    s.theta0_rad = ini.number_or("theta_deg", 0) * kRadPerDeg;
    s.phi0_rad = ini.number_or("phi_deg", 0) * kRadPerDeg;
    s.theta_dot0_rad_s = ini.number_or("theta_dot_rad_s", 0);
    s.phi_dot0_rad_s = ini.number_or("phi_dot_rad_s", 0);
    if (std::abs(s.theta0_rad) >= std::numbers::pi) ini.fail("theta_deg", "expected |θ| < 180°");
  }
  if (in.has("wind")) {
    const JsonReader w = in.child("wind");
    s.wind_m_s = {w.number_or("x_m_s", 0), w.number_or("y_m_s", 0)};
    s.wind_start_s = w.number_or("start_s", 0);
    s.wind_ramp_s = w.number_or("ramp_s", 0);
    if (s.wind_start_s < 0) w.fail("start_s", "expected a time >= 0");
    if (s.wind_ramp_s < 0) w.fail("ramp_s", "expected a duration >= 0");
  }
  s.duration_s = in.positive_or("duration_s", s.duration_s);
  s.sample_rate_hz = in.positive_or("sample_rate_hz", s.sample_rate_hz);
  s.max_step_s = in.positive_or("max_step_s", s.max_step_s);
  return s;
}

void write_simulation_csv(std::ostream& out, const std::vector<Sample>& samples) {
  out << kSimulationCsvHeader << '\n';
  out.precision(10);
  for (const Sample& s : samples) {
    out << s.t_s << ',' << s.p_m.x() << ',' << s.p_m.y() << ',' << s.p_m.z() << ',' << s.theta_rad
        << ',' << s.phi_rad << ',' << s.theta_dot_rad_s << ',' << s.phi_dot_rad_s << ','
        << s.wind_m_s.x() << ',' << s.wind_m_s.y() << ',' << s.tension_n << '\n';
  }
}

}  // namespace windbob::model
