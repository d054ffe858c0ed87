#include "pipeline/campaign/driver_stages.h"

#include <algorithm>
#include <tuple>
#include <type_traits>

#include "pipeline/diagnose/diagnose_stage.h"
#include "pipeline/estimate/estimate_stage.h"
#include "pipeline/fit/fit_stage.h"
#include "pipeline/kinematics/kinematics_stage.h"
#include "pipeline/summary/reestimate_stage.h"
#include "pipeline/summary/summarize_stage.h"
#include "pipeline/video/decode_stage.h"
#include "reports/report.h"
#if WINDBOB_HAVE_VISION  // set by CMake once pipeline/vision exists
#include "pipeline/vision/track_stage.h"
#endif

namespace windbob::campaign {

namespace {
using Scope = StageScope;

// The options type of a stage function: its last parameter.
template <class F>
struct options_of;
template <class R, class... Args>
struct options_of<R (*)(Args...)> {
  using type = std::decay_t<std::tuple_element_t<sizeof...(Args) - 1, std::tuple<Args...>>>;
};

// A stage's options as `windbob run` sets them: its defaults, --force and the
// progress line.
template <auto Run>
auto options(const StageContext& c) {
  typename options_of<decltype(Run)>::type o;
  o.force = c.force;
  o.progress = c.progress;
  return o;
}

// A per-run stage, Run(db, run_id, options), on the context's run.
template <auto Run>
StageResult per_run(const StageContext& c) {
  return Run(c.db, c.run_id, options<Run>(c));
}

// A campaign-wide stage, Run(db, options).
template <auto Run>
StageResult campaign(const StageContext& c) {
  return Run(c.db, options<Run>(c));
}

bool wind_runs(const store::RunRecord& r) { return r.kind == "wind"; }
}  // namespace

const std::vector<StageEntry>& driver_stages() {
  //  name          scope            after_all_runs  applies    run
  static const std::vector<StageEntry> table = {
    {"decode", Scope::kPerRun, false, nullptr, per_run<video::run_decode>},
#if WINDBOB_HAVE_VISION
    {"track", Scope::kPerRun, false, nullptr, per_run<vision::run_track>},
#endif
    {"kinematics", Scope::kPerRun, true, nullptr, per_run<kinematics::run_kinematics_stage>},
    {"fit", Scope::kCampaign, false, nullptr, campaign<fit::run_fit_stage>},
    {"estimate", Scope::kPerRun, false, wind_runs, per_run<estimate::run_estimate>},
    {"summarize", Scope::kCampaign, false, nullptr, campaign<estimate::run_summarize_stage>},
    // Rebuilt every time: cheap beside the video stages, and it replaces the
    // previous report in one step.
    {"report", Scope::kCampaign, false, nullptr, campaign<reports::run_report>},
  };
  return table;
}

const std::vector<StageEntry>& driver_stages_with_diagnose() {
  static const std::vector<StageEntry> table = [] {
    std::vector<StageEntry> t = driver_stages();
    auto at =
        std::find_if(t.begin(), t.end(), [](const StageEntry& s) { return s.name == "report"; });
    // The discrepancy workflow: minutes of refits, so only on request. Then
    // every wind run again with the diagnosed model, beside the base estimates.
    at = t.insert(at, {"diagnose", Scope::kCampaign, false, nullptr,
                       campaign<diagnose::run_diagnose_stage>});
    t.insert(at + 1, {"reestimate", Scope::kCampaign, false, nullptr,
                      campaign<estimate::run_reestimate_stage>});
    return t;
  }();
  return table;
}

}  // namespace windbob::campaign
