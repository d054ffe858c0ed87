// Hidden-effect campaigns through the whole pipeline, from video: for each
// effect the generator hides (steady wind, realistic magnitude), windbob-diagnose
// must name it first — or report it 'ambiguous' with its look-alikes and a
// separating experiment — within 25 % of the truth, and shrink the pooled
// residual RMS by at least half; the null campaign must name nothing.
// A second pass feeds the generator's true angles (plus noise) instead of video.
// Environment: WINDBOB_SLOW_SCALE (default 0.5), WINDBOB_SLOW_DURATION_S (40),
// WINDBOB_SLOW_KEEP=1 keeps the campaign folders.
// Built a second time with WINDBOB_DIAGNOSE_CI for CI: from quarter-scale video,
// 30 s runs, the null campaign and two effects (one named alone, one that is
// correctly ambiguous with its look-alikes), about a minute each on this machine.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "pipeline/store/database.h"
#include "pipeline/store/discrepancy.h"
#include "pipeline/store/estimates.h"
#include "pipeline/store/kinematics.h"
#include "tests/support/wind_truth.h"

namespace {

namespace fs = std::filesystem;

std::string env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}

double run_timed(const std::string& cmd) {
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = std::system(cmd.c_str());
  if (rc != 0) throw std::runtime_error("command failed (" + std::to_string(rc) + "): " + cmd);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct HiddenCase {
  std::string effect;  // "" for the null campaign
  double value;
};

void PrintTo(const HiddenCase& c, std::ostream* os) {
  *os << (c.effect.empty() ? "none" : c.effect);
}

// A hidden length offset is an error in what the user measured: the campaign
// must say the string is known no better than that (the default ±2 mm makes
// the generator's 10 mm a 5σ, implausible error). ±5 mm puts it at 2σ.
void state_uncertainty(const HiddenCase& c, const fs::path& dir) {
  if (c.effect != "length_offset") return;
  const fs::path path = dir / "manifest.json";
  nlohmann::json m;
  {
    std::ifstream in(path);
    m = nlohmann::json::parse(in);
  }
  m["apparatus"]["string_length_uncertainty_m"] = 0.005;
  std::ofstream(path) << m.dump(2);
}

void check_diagnosis(const HiddenCase& c, const std::string& store) {
  const auto db = windbob::store::Database::open_existing(store);
  const auto d = windbob::store::get_diagnosis(db);
  ASSERT_TRUE(d.has_value());
  std::printf("%s", d->summary.c_str());
  std::vector<const windbob::store::DiscrepancyRow*> named;
  for (const auto& r : d->rows)
    if (r.verdict == "added" || r.verdict == "ambiguous") named.push_back(&r);
  if (c.effect.empty()) {
    EXPECT_TRUE(named.empty()) << "named " << named.front()->effect << ": "
                               << named.front()->message;
    EXPECT_EQ(d->rows.back().verdict, "none");
  } else {
    ASSERT_FALSE(named.empty()) << d->summary;
    const int first_step = named.front()->step;
    const windbob::store::DiscrepancyRow* hit = nullptr;
    for (const auto* r : named)
      if (r->step == first_step && r->effect == c.effect) hit = r;
    ASSERT_NE(hit, nullptr) << "first named: " << named.front()->effect << "\n" << d->summary;
    if (hit->verdict == "ambiguous") {
      EXPECT_NE(hit->message.find("To separate"), std::string::npos);
    }
    ASSERT_TRUE(hit->value.has_value());
    EXPECT_NEAR(*hit->value, c.value, 0.25 * std::abs(c.value)) << hit->message;
    if (c.effect != "turbulence" && c.effect != "out_of_plane") {
      EXPECT_LT(hit->rms_after_rad, 0.5 * hit->rms_before_rad) << hit->message;
    }
  }
}

// The wind the user reads, from the model the diagnosis ended with (the base
// model when it added nothing), meets the generator's true wind at the rest
// position as its uncertainty says: no run beyond 3u, at most one beyond
// U = 2u (windbob::testing::honest_coverage).
void check_corrected_winds(const fs::path& dir, const std::string& store) {
  nlohmann::json truth;
  {
    std::ifstream in(dir / "truth.json");
    truth = nlohmann::json::parse(in);
  }
  const auto db = windbob::store::Database::open_existing(store);
  const auto d = windbob::store::get_diagnosis(db);
  ASSERT_TRUE(d.has_value());
  const std::string model = d->final_model;
  const auto j = windbob::testing::judge_winds(windbob::store::list_summaries(db, model),
                                               windbob::testing::true_wind_last10s(truth),
                                               {"equilibrium", "ekf", "ekf_smoothed"});
  for (const auto& s : j.skipped) std::printf("[ skipped  ] %s\n", s.c_str());
  for (const auto& v : j.judged)
    std::printf("[ wind     ] %s %-12s true %.3f  %s %.3f ± %.3f  (%.1f u)\n", v.run_id.c_str(),
                v.method.c_str(), v.true_m_s, model.c_str(), v.mean_m_s, v.u_m_s, v.z());
  const auto c = windbob::testing::coverage_of(j.judged);
  std::printf("[ coverage ] %d runs: %d within 1 u, %d within 2 u, %d beyond 3 u\n", c.runs,
              c.within_1u, c.within_2u, c.beyond_3u);
  EXPECT_TRUE(windbob::testing::honest_coverage(c))
      << model << ": " << c.runs - c.within_2u << " runs beyond 2u, " << c.beyond_3u
      << " beyond 3u";
  EXPECT_GE(c.runs, 3) << "fewer than three wind runs could be judged";
}

// Per process: another build's suite may run the same case at the same time.
fs::path scratch_dir(const std::string& prefix, const HiddenCase& c) {
  return fs::temp_directory_path() /
         (prefix + (c.effect.empty() ? "none" : c.effect) + "_" + std::to_string(::getpid()));
}

class HiddenEffect : public ::testing::TestWithParam<HiddenCase> {};

#ifdef WINDBOB_DIAGNOSE_CI
constexpr const char* kDefaultScale = "0.25";
constexpr const char* kDefaultDuration = "30";
constexpr const char* kPrefix = "windbob_ci_hidden_";
#else
constexpr const char* kDefaultScale = "0.5";
constexpr const char* kDefaultDuration = "40";
constexpr const char* kPrefix = "windbob_hidden_";
#endif

TEST_P(HiddenEffect, IsNamedWithItsMagnitude) {
  const HiddenCase& c = GetParam();
  const std::string bin = WINDBOB_BIN_DIR;
  const fs::path dir = scratch_dir(kPrefix, c);
  fs::remove_all(dir);
  std::string synth = bin + "/windbob-synth --out " + dir.string() + " --scale " +
                      env_or("WINDBOB_SLOW_SCALE", kDefaultScale) + " --duration-s " +
                      env_or("WINDBOB_SLOW_DURATION_S", kDefaultDuration) +
                      " --seed 7 --effect turbulence=0";
  if (!c.effect.empty() && c.effect != "turbulence") {
    char v[64];
    std::snprintf(v, sizeof v, "%.10g", c.value);
    synth += " --effect " + c.effect + "=" + v;
  }
  if (c.effect == "turbulence")
    synth = synth.replace(synth.find("turbulence=0"), 12, "turbulence=0.03");
  const std::string store = (dir / "campaign.sqlite").string();
  const double t_synth = run_timed(synth + " > " + (dir.string() + ".synth.log") + " 2>&1");
  state_uncertainty(c, dir);
  const double t_video =
      run_timed(bin + "/windbob run " + (dir / "manifest.json").string() + " --store " + store +
                " --plain > " + dir.string() + ".run.log 2>&1");
  const double t_diag = run_timed(bin + "/windbob-diagnose --store " + store + " > " +
                                  dir.string() + ".diagnose.log 2>&1");
  std::printf("[ timing   ] %s: synth %.0f s, windbob run %.0f s, diagnose %.0f s\n",
              c.effect.empty() ? "none" : c.effect.c_str(), t_synth, t_video, t_diag);

  check_diagnosis(c, store);
  check_corrected_winds(dir, store);
  if (env_or("WINDBOB_SLOW_KEEP", "0") != "1") fs::remove_all(dir);
}

#ifndef WINDBOB_DIAGNOSE_CI
// The same campaigns with the video stages replaced by the generator's true
// in-plane angle and azimuth plus 0.02° of seeded noise, at the container's frame
// times: the diagnosis alone, against physics written independently of the model's
// extra terms (frame rate, length offset, out-of-plane wind, gusts live only in
// the generator). Runs without windbob-track.
TEST_P(HiddenEffect, IsNamedFromTrueAngles) {
  const HiddenCase& c = GetParam();
  const std::string bin = WINDBOB_BIN_DIR;
  const fs::path dir = scratch_dir("windbob_truth_", c);
  fs::remove_all(dir);
  std::string synth = bin + "/windbob-synth --out " + dir.string() + " --scale 0.25 --duration-s " +
                      env_or("WINDBOB_SLOW_DURATION_S", "40") + " --seed 7";
  char v[64];
  std::snprintf(v, sizeof v, "%.10g", c.value);
  synth += c.effect == "turbulence" ? std::string(" --effect turbulence=") + v
                                    : std::string(" --effect turbulence=0");
  if (!c.effect.empty() && c.effect != "turbulence") synth += " --effect " + c.effect + "=" + v;
  const std::string store = (dir / "campaign.sqlite").string();
  run_timed(synth + " > " + dir.string() + ".synth.log 2>&1");
  state_uncertainty(c, dir);
  run_timed(bin + "/windbob run " + (dir / "manifest.json").string() + " --store " + store +
            " --plain --until decode > " + dir.string() + ".run.log 2>&1");
  {
    std::ifstream in(dir / "truth.json");
    const nlohmann::json truth = nlohmann::json::parse(in);
    const auto db = windbob::store::Database::open_existing(store);
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 0.02 * std::acos(-1.0) / 180);
    windbob::store::Transaction tx(db);
    for (const auto& r : truth.at("runs")) {
      const auto& f = r.at("frames");
      const double fps = r.at("nominal_fps").get<double>();
      std::vector<windbob::store::KinematicsRow> rows;
      for (size_t i = 0; i < f.at("frame").size(); ++i) {
        const std::int64_t frame = f.at("frame")[i].get<std::int64_t>();
        rows.push_back({frame,
                        static_cast<double>(frame) / fps,
                        f.at("theta_xz_rad")[i].get<double>() + noise(rng),
                        {},
                        {},
                        f.at("phi_rad")[i].get<double>() + 10 * noise(rng)});
      }
      windbob::store::replace_kinematics(db, r.at("id").get<std::string>(), rows);
    }
    tx.commit();
  }
  const double t_diag = run_timed(bin + "/windbob-diagnose --store " + store + " > " +
                                  dir.string() + ".diagnose.log 2>&1");
  std::printf("[ timing   ] %s: diagnose %.0f s\n", c.effect.empty() ? "none" : c.effect.c_str(),
              t_diag);
  check_diagnosis(c, store);
  if (env_or("WINDBOB_SLOW_KEEP", "0") != "1") fs::remove_all(dir);
}

#endif  // WINDBOB_DIAGNOSE_CI

#ifdef WINDBOB_DIAGNOSE_CI
INSTANTIATE_TEST_SUITE_P(Ci, HiddenEffect,
                         ::testing::Values(HiddenCase{"", 0}, HiddenCase{"coulomb_friction", 3e-5},
                                           HiddenCase{"frame_rate", -0.01}),
                         [](const ::testing::TestParamInfo<HiddenCase>& i) {
                           return i.param.effect.empty() ? std::string("none") : i.param.effect;
                         });
#else
// The generator's default magnitudes (datasets/effects.h); angle_offset is
// removed by the kinematics stage, not diagnosed.
INSTANTIATE_TEST_SUITE_P(
    Campaigns, HiddenEffect,
    ::testing::Values(HiddenCase{"", 0}, HiddenCase{"added_mass", 0.5},
                      HiddenCase{"linear_damping", 5e-5}, HiddenCase{"coulomb_friction", 3e-5},
                      HiddenCase{"pivot_stiffness", 3e-4}, HiddenCase{"length_offset", 0.01},
                      HiddenCase{"reynolds_cd", 0.1}, HiddenCase{"wind_shear", 0.5},
                      HiddenCase{"wake_asymmetry", 0.1}, HiddenCase{"frame_rate", -0.01},
                      HiddenCase{"out_of_plane", 5.0}, HiddenCase{"turbulence", 0.03}),
    [](const ::testing::TestParamInfo<HiddenCase>& i) {
      return i.param.effect.empty() ? std::string("none") : i.param.effect;
    });
#endif

}  // namespace
