#include "pipeline/model/scenario.h"

#include <gtest/gtest.h>

#include <sstream>

#include "pipeline/model/derived.h"

namespace windbob::model {
namespace {

TEST(Scenario, Fig7PresetSettlesAtTheAnalyticEquilibrium) {
  Scenario s = preset_scenario("fig7");
  s.duration_s = 40;
  const auto samples = simulate(s.params, s.wind(), s.initial_state(), s.duration_s,
                                1.0 / s.sample_rate_hz, s.max_step_s);
  EXPECT_NEAR(samples.back().theta_rad, equilibrium_theta_base_rad(s.params, 4.35), 1e-6);
  EXPECT_DOUBLE_EQ(samples.front().theta_rad, 0.0);
}

TEST(Scenario, EveryPresetRuns) {
  for (const auto& name : preset_names()) {
    Scenario s = preset_scenario(name);
    s.duration_s = 1;
    const auto samples = simulate(s.params, s.wind(), s.initial_state(), s.duration_s, 0.1);
    EXPECT_EQ(samples.size(), 11u) << name;
  }
  EXPECT_THROW(preset_scenario("nope"), std::invalid_argument);
}

TEST(Scenario, ConicalOrbitKeepsItsPolarAngleWithoutDrag) {
  Scenario s = preset_scenario("conical_orbit");
  s.params.drag_coefficient = 0;
  const auto samples = simulate(s.params, s.wind(), s.initial_state(), 10, 0.05);
  for (const auto& x : samples) EXPECT_NEAR(x.theta_rad, s.theta0_rad, 1e-8);
}

TEST(Scenario, JsonIsReadAndBadValuesNameTheirPath) {
  const auto j = nlohmann::json::parse(R"({"name": "x", "params": {"length_m": 0.8},
      "initial": {"theta_deg": 10}, "wind": {"x_m_s": 2, "ramp_s": 1},
      "duration_s": 3, "sample_rate_hz": 50})");
  const Scenario s = scenario_from_json(JsonReader(j, "spec.json"));
  EXPECT_EQ(s.params.length_m, 0.8);
  EXPECT_NEAR(s.theta0_rad, 10 * M_PI / 180, 1e-15);
  EXPECT_EQ(s.wind_m_s.x(), 2.0);

  const auto bad = nlohmann::json::parse(R"({"params": {"ball_mass_kg": "heavy"}})");
  try {
    scenario_from_json(JsonReader(bad, "spec.json"));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "spec.json");
    EXPECT_EQ(e.where(), "/params/ball_mass_kg");
  }
  const auto unknown = nlohmann::json::parse(R"({"params": {"terms": {"magic": 1}}})");
  EXPECT_THROW(scenario_from_json(JsonReader(unknown, "spec.json")), InputError);
}

TEST(Scenario, CsvHasThePromisedHeaderAndOneLinePerSample) {
  Scenario s = preset_scenario("planar_wind");
  const auto samples = simulate(s.params, s.wind(), s.initial_state(), 1.0, 0.1);
  std::ostringstream out;
  write_simulation_csv(out, samples);
  std::istringstream in(out.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line,
            "t_s,x_m,y_m,z_m,theta_rad,phi_rad,theta_dot_rad_s,phi_dot_rad_s,wind_x_m_s,"
            "wind_y_m_s,tension_n");
  int n = 0;
  while (std::getline(in, line)) ++n;
  EXPECT_EQ(n, 11);
}

}  // namespace
}  // namespace windbob::model
