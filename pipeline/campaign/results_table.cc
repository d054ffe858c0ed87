#include "pipeline/campaign/results_table.h"

#include "pipeline/store/database.h"
#include "pipeline/store/estimates.h"
#include "pipeline/store/runs.h"
#include "pipeline/summary/anemometer_gap.h"
#include "pipeline/summary/direction_table.h"
#include "pipeline/summary/quality.h"
#include "pipeline/summary/summarize_stage.h"

namespace windbob::campaign {

std::string results_table(const std::string& store_path) {
  const auto db = store::Database::open_existing(store_path);
  const auto summaries = store::list_summaries(db);
  if (summaries.empty()) return {};
  const auto runs = store::list_runs(db);
  const auto calibrations = store::list_calibrations(db);
  std::string out = estimate::format_summary_table(runs, summaries, calibrations);
  // Speed and direction, when the camera's intrinsics gave the 3-D estimators data.
  if (const std::string dir = estimate::format_direction_table(runs, summaries); !dir.empty())
    out += "\n" + dir;
  // The diagnosed model's estimates, when windbob-diagnose added an effect.
  if (const std::string model = store::diagnosed_estimate_model(db); !model.empty())
    out += "\n" + estimate::format_model_comparison(runs, summaries, calibrations,
                                                    store::list_summaries(db, model),
                                                    store::list_calibrations(db, model), model);
  return out;
}

std::vector<SuspectNumber> suspect_numbers(const std::string& store_path) {
  const auto db = store::Database::open_existing(store_path);
  std::vector<SuspectNumber> out;
  for (const std::string& model : store::estimate_models(db))
    for (const store::SummaryRecord& s : store::list_summaries(db, model)) {
      if (s.suspect.empty()) continue;
      std::string line = s.run_id + " " + s.method;
      if (model != store::kBaseModel) line += " (" + model + ")";
      line += ":";
      for (size_t i = 0; i < s.suspect.size(); ++i) line += (i ? "; " : " ") + s.suspect[i];
      out.push_back({line, estimate::rests_on_damaged_frames(s)});
    }
  return out;
}

}  // namespace windbob::campaign
