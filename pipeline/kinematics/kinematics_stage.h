#pragma once
// windbob-kinematics for one run: reads the campaign's detections, finds the
// camera geometry shared by all its runs (camera_geometry.h), computes the run's
// angle history (run_kinematics.h) and stores reference, kinematics and filter
// settings with its stage_run 'ok' in one transaction. A failure is recorded as a
// failed stage_run and rethrown; the run's previous results stay untouched.
//
// Fresh (skipped unless force) when the options, the manifest's camera and
// apparatus, the code version and the newest successful 'track' of every run of
// the campaign are unchanged (every run's track feeds the shared geometry).

#include <cstdint>
#include <functional>
#include <string>

#include "pipeline/core/stage_contract.h"
#include "pipeline/kinematics/still_start.h"
#include "pipeline/signal/derivatives.h"
#include "pipeline/store/database.h"

namespace windbob::kinematics {

constexpr const char* kKinematicsStage = "kinematics";
constexpr const char* kTrackStage = "track";

struct KinematicsStageOptions : StageOptions {
  signal::DerivativeOptions filter;
  StillOptions still;
};

struct KinematicsStageOutcome : StageResult {
  double seconds = 0;
};

KinematicsStageOutcome run_kinematics_stage(const store::Database& db, const std::string& run_id,
                                            const KinematicsStageOptions& options = {});

}  // namespace windbob::kinematics
