// windbob-diagnose over a store holding simulated kinematics with a hidden
// effect: the diagnosis is stored whole, with per-run gaps, metrics and the
// before/after fits, and an unchanged store is not diagnosed twice.

#include "pipeline/diagnose/diagnose_stage.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "pipeline/core/error.h"
#include "pipeline/core/version.h"
#include "pipeline/diagnose/simulated_campaign.h"
#include "pipeline/store/fits.h"
#include "pipeline/store/kinematics.h"
#include "pipeline/store/runs.h"
#include "pipeline/store/stage_runs.h"
#include "tests/support/scratch_dir.h"

namespace windbob::diagnose {
namespace {

namespace fs = std::filesystem;

class DiagnoseStageTest : public test_support::ScratchDirTest {
 protected:
  std::string path() const { return scratch_.file("s.sqlite"); }
};

// What windbob-kinematics leaves: the angle history and its stage_run row.
void put_kinematics(const store::Database& db, const DiagnoseRun& r) {
  const auto& s = r.samples;
  std::vector<store::KinematicsRow> rows;
  for (size_t i = 0; i < s.t_s.size(); ++i)
    rows.push_back({static_cast<std::int64_t>(i), s.t_s[i], s.theta_rad[i], {}, {}, r.phi_rad[i]});
  store::replace_kinematics(db, s.run_id, rows);
  const auto id = store::begin_stage_run(db, "kinematics", s.run_id, "h", code_version());
  store::finish_stage_run(db, id, "ok");
}

TEST_F(DiagnoseStageTest, StoresTheWholeDiagnosis) {
  testing::CampaignSpec spec;
  spec.effect = "coulomb_friction";
  spec.value = 3e-5;
  spec.free_duration_s = 20;
  spec.wind_duration_s = 15;
  spec.winds_m_s = {2.5, 5.5};
  spec.cut_windows = false;
  const auto runs = testing::simulated_campaign(spec);

  store::Database db = store::Database::open(path());
  store::put_campaign(db, {"c", "/m.json",
                           R"({"campaign": "c", "apparatus": {"string_length_m": 0.58}})", ""});
  for (const auto& r : runs) {
    const bool wind = r.samples.wind_run;
    store::put_run(db, {r.samples.run_id,
                        wind ? "wind" : "free_swing",
                        wind ? std::optional<double>(50) : std::nullopt,
                        "/v/" + r.samples.run_id + ".mp4",
                        {},
                        {},
                        {},
                        {}});
    put_kinematics(db, r);
  }

  DiagnoseStageOptions o;
  o.num_threads = 1;
  const DiagnoseStageOutcome out = run_diagnose_stage(db, o);
  EXPECT_FALSE(out.skipped);
  const auto d = store::get_diagnosis(db);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->final_model, "base + coulomb_friction") << d->summary;
  const store::DiscrepancyRow* added = nullptr;
  for (const auto& r : d->rows)
    if (r.verdict == "added") added = &r;
  ASSERT_NE(added, nullptr);
  EXPECT_EQ(added->step, 1);
  EXPECT_EQ(added->effect, "coulomb_friction");
  EXPECT_NEAR(*added->value, 3e-5, 0.25 * 3e-5);
  EXPECT_LT(added->rms_after_rad, 0.5 * added->rms_before_rad);
  ASSERT_EQ(added->runs.size(), 3u);  // free swing and two wind runs
  EXPECT_EQ(d->rows.back().effect, "none");
  EXPECT_EQ(d->rows.back().verdict, "none");
  // Metrics of the first step, and the before/after fits for the figure.
  bool has_period = false;
  for (const auto& m : d->metrics)
    has_period = has_period || (m.run_id == "free" && m.metric == "period_shift_late");
  EXPECT_TRUE(has_period);
  ASSERT_TRUE(d->base_fit_id && d->final_fit_id);
  const auto before = store::get_fit(db, *d->base_fit_id);
  const auto after = store::get_fit(db, *d->final_fit_id);
  ASSERT_TRUE(before && after);
  EXPECT_EQ(before->model, "diagnose_base");
  EXPECT_NEAR(after->residual_rms_rad, added->rms_after_rad, 1e-12);
  ASSERT_NE(after->find("coulomb_torque_n_m"), nullptr);

  // Unchanged inputs: skipped, the stored diagnosis kept.
  const DiagnoseStageOutcome again = run_diagnose_stage(db, o);
  EXPECT_TRUE(again.skipped);
  EXPECT_EQ(again.record.final_model, "base + coulomb_friction");
}

// The manifest's measurement uncertainties reach the workflow, checked as the
// manifest reader checks them: a bad one names the file, the key and the problem.
TEST_F(DiagnoseStageTest, BadMeasurementUncertaintyNamesFileAndKey) {
  store::Database db = store::Database::open(path());
  store::put_campaign(db, {"c", "/data/m.json",
                           R"({"campaign": "c", "apparatus": {"string_length_m": 0.58},
                               "camera": {"fps_uncertainty": 2}})",
                           ""});
  try {
    run_diagnose_stage(db, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/data/m.json");
    EXPECT_EQ(e.where(), "/camera/fps_uncertainty");
    EXPECT_NE(e.problem().find("fraction in (0, 0.5]"), std::string::npos) << e.what();
  }
}

TEST_F(DiagnoseStageTest, UnknownCandidateIsAClearError) {
  store::Database db = store::Database::open(path());
  store::put_campaign(db, {"c", "/m.json", R"({"campaign": "c"})", ""});
  DiagnoseStageOptions o;
  o.effects = {"added_mass", "gremlins"};
  try {
    run_diagnose_stage(db, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gremlins"), std::string::npos);
  }
}

}  // namespace
}  // namespace windbob::diagnose
