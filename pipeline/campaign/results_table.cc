#include "pipeline/campaign/results_table.h"

#include "pipeline/estimate/summarize_stage.h"
#include "pipeline/store/database.h"
#include "pipeline/store/estimates.h"
#include "pipeline/store/runs.h"

namespace windbob::campaign {

std::string results_table(const std::string& store_path) {
  const auto db = store::Database::open_existing(store_path);
  const auto summaries = store::list_summaries(db);
  if (summaries.empty()) return {};
  return estimate::format_summary_table(store::list_runs(db), summaries,
                                        store::list_calibrations(db));
}

}  // namespace windbob::campaign
