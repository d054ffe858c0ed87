#pragma once
// A simulation scenario (parameters, initial state, wind, duration) read from a
// JSON file or taken from a named preset, and its CSV output. What
// `windbob-simulate` runs.

#include <iosfwd>
#include <string>
#include <vector>

#include "pipeline/core/json_reader.h"
#include "pipeline/model/simulator.h"

namespace windbob::model {

struct Scenario {
  std::string name;
  ParamsD params;
  double theta0_rad = 0, phi0_rad = 0;
  double theta_dot0_rad_s = 0, phi_dot0_rad_s = 0;
  Eigen::Vector2d wind_m_s = Eigen::Vector2d::Zero();
  double wind_start_s = 0;  // still air before
  double wind_ramp_s = 0;   // cosine ramp duration
  double duration_s = 10;
  double sample_rate_hz = 100;
  double max_step_s = 1e-3;

  WindFunction wind() const;
  CartesianState initial_state() const;
};

// Presets reproducing the paper's illustrative simulations:
//   planar_wind       at rest, steady 3 m/s wind: a damped planar swing
//   large_swing       released from rest at 84° in still air (the free swing)
//   conical_orbit     30° with the orbital rate sqrt(g/(L cos θ)), still air
//   out_of_plane_wind released at 30° with out-of-plane velocity, 3 m/s wind
//   fig7              at rest, wind 4.35 m/s (the estimators' test case)
std::vector<std::string> preset_names();
Scenario preset_scenario(const std::string& name);  // throws std::invalid_argument

// {"name", "params": {...}, "initial": {"theta_deg", "phi_deg", "theta_dot_rad_s",
//  "phi_dot_rad_s"}, "wind": {"x_m_s", "y_m_s", "start_s", "ramp_s"},
//  "duration_s", "sample_rate_hz", "max_step_s"}
Scenario scenario_from_json(const JsonReader& in);

// The CSV header promised by `windbob-simulate`.
extern const char* const kSimulationCsvHeader;
void write_simulation_csv(std::ostream& out, const std::vector<Sample>& samples);

}  // namespace windbob::model
