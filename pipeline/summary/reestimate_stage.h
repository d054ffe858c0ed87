#pragma once
// The reestimate stage: after windbob-diagnose, every wind run's angle history
// through the four methods again, now with the diagnosed model (the final
// fit's parameters: the added effects, C_d refitted with them, the length and
// the camera's time scale when those were named), then that model's summaries
// and calibration lines. Its rows sit beside the base model's under the final
// model's name ("base + wind_shear"); a diagnosis that added nothing removes
// them, and the base estimates stand. One transaction for the whole campaign.
//
// Which wind the numbers mean: the model's wind is the speed at the ball's rest
// position (w(z) = w (1 + s (z + L)) is w at z = −L), where the anemometer is
// held. An instrument effect (frame rate, length) corrects every estimate alike.

#include <map>
#include <string>
#include <vector>

#include "pipeline/estimate/estimate_stage.h"
#include "pipeline/store/database.h"
#include "pipeline/store/discrepancy.h"
#include "pipeline/summary/summarize_stage.h"

namespace windbob::estimate {

struct ReestimateOptions : StageOptions {
  EstimateOptions methods;
  double window_s = 10;  // as windbob-summarize's
};

struct ReestimateOutcome : StageResult {
  std::string model;  // the diagnosed model, or "base" when nothing was added
  std::vector<RunOutcome> runs;
  ModelSummaries summaries;
};

// Pure: the history on the true clock, t_true = time_scale · t_stated (the
// fit's time scale is f_stated / f_true), its rates rescaled to match.
AngleHistory on_true_clock(const AngleHistory& history, double time_scale);

// When the diagnosis chose one effect of an ambiguous group, the data could
// not tell it from its look-alikes, and each would give its own winds (the
// diagnosis stores each one's fitted wind per run). They are taken as equally
// likely about the chosen one: the choice's standard uncertainty per run is the
// RMS over the group of each wind's difference from the chosen one's (the
// chosen counting 0), summed in quadrature over ambiguous steps. Run id → m/s;
// empty when no step of the final model was ambiguous.
std::map<std::string, double> model_choice_uncertainty(const store::DiagnosisRecord& diagnosis);

// Throws std::runtime_error when the store holds no diagnosis (run
// windbob-diagnose first) or its final fit is missing.
ReestimateOutcome run_reestimate_stage(const store::Database& db, const ReestimateOptions& options);

}  // namespace windbob::estimate
