#pragma once
// windbob-estimate: every wind run's angle history through the four methods
// (equilibrium, dynamic, ekf, ekf_smoothed) with the newest fit's model, each
// run's results and its stage_run row written in one transaction. A run whose
// kinematics has the ball's 3-D position (camera intrinsics) and a camera pose
// also gets the 3-D methods (equilibrium_3d, ekf_3d, ekf_3d_smoothed: speed
// and direction).

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/core/stage_contract.h"
#include "pipeline/estimate/angle_history.h"
#include "pipeline/estimate/dynamic_estimator.h"
#include "pipeline/estimate/ekf.h"
#include "pipeline/estimate/ekf_3d.h"
#include "pipeline/estimate/equilibrium_3d.h"
#include "pipeline/estimate/equilibrium_estimator.h"
#include "pipeline/estimate/rts_3d.h"
#include "pipeline/model/parameters.h"
#include "pipeline/store/database.h"
#include "pipeline/store/estimates.h"
#include "pipeline/store/kinematics.h"

namespace windbob::estimate {

struct EstimateOptions {
  EquilibriumOptions equilibrium;
  DynamicOptions dynamic;
  EkfOptions ekf;
  Equilibrium3dOptions equilibrium_3d;
  Ekf3dOptions ekf_3d;
};

struct EstimateStageOptions : StageOptions {
  std::vector<std::string> run_ids;  // empty: every wind run
  EstimateOptions methods;
  // Use this C_d (with the manifest's apparatus) instead of the newest fit.
  std::optional<double> drag_coefficient;
};

// The four series of one run.
struct RunEstimates {
  WindSeries equilibrium, dynamic, ekf, ekf_smoothed;
  double measurement_noise_rad = 0;  // what the EKF used
  std::string measurement_noise_source;
  double measurement_noise_still_rad = 0, measurement_noise_moving_rad = 0;
  std::int64_t ekf_frames_above_floor = 0;  // weighted by their own larger σ (EkfPass)
  double ekf_mean_nis = 0;                  // mean_nis of its pass
  std::int64_t ekf_nis_samples = 0;         // the measured frames that mean is over
};

// The methods' settings as estimate_info and the freshness hash record them.
nlohmann::json options_to_json(const EstimateOptions& options);

// Pure: the history from kinematics rows (NULL θ becomes NaN).
AngleHistory history_from_rows(const std::vector<store::KinematicsRow>& rows);
// Pure: every method over one history.
RunEstimates estimate_run(const model::ParamsD& params, const AngleHistory& history,
                          const EstimateOptions& options);

// Writes the four series of one run under `model` (inside the caller's
// transaction); returns the dynamic method's outlier count, for the log.
std::int64_t store_run_estimates(const store::Database& db, const std::string& run_id,
                                 const std::string& model, std::int64_t stage_run_id,
                                 std::optional<std::int64_t> fit_id,
                                 const nlohmann::json& params_json,
                                 const nlohmann::json& options_json, const RunEstimates& estimates);

// Pure: the ball's positions from kinematics rows (NULL becomes NaN), seen
// from `camera_centre_m`; nothing when no row has a position.
std::optional<PositionHistory> positions_from_rows(const std::vector<store::KinematicsRow>& rows,
                                                   const Eigen::Vector3d& camera_centre_m);

// The 3-D methods of one run.
struct RunEstimates3d {
  WindVectorSeries equilibrium_3d, ekf_3d, ekf_3d_smoothed;
  double image_noise = 0, mean_nis = 0;
  std::string image_noise_source;
};
RunEstimates3d estimate_run_3d(const model::ParamsD& params, const PositionHistory& history,
                               const EstimateOptions& options);
void store_run_estimates_3d(const store::Database& db, const std::string& run_id,
                            const std::string& model, std::int64_t stage_run_id,
                            std::optional<std::int64_t> fit_id, const nlohmann::json& params_json,
                            const nlohmann::json& options_json, const RunEstimates3d& estimates);

struct RunOutcome {
  std::string run_id;
  enum class Status { kOk, kSkipped, kFailed } status = Status::kOk;
  std::string message;
};

// The model for estimation: the newest 'base' fit's parameters, or the
// manifest's apparatus with `drag_coefficient`. Throws std::runtime_error
// with what to do when neither is available. `fit_id` is set when a fit is used.
model::ParamsD estimation_params(const store::Database& db,
                                 const std::optional<double>& drag_coefficient,
                                 std::optional<std::int64_t>* fit_id);

// Runs the stage. A run that fails (no angles, …) is reported in its outcome
// and recorded as a failed stage_run; the other runs go on.
std::vector<RunOutcome> run_estimate_stage(const store::Database& db,
                                           const EstimateStageOptions& options);

// The stage on one run, as `windbob run` drives it (options.run_ids aside);
// throws with the run's error when it fails.
StageResult run_estimate(const store::Database& db, const std::string& run_id,
                         const EstimateStageOptions& options);

}  // namespace windbob::estimate
