#include "pipeline/campaign/driver_stages.h"

#include <algorithm>
#include <stdexcept>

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

// A stage's options as `windbob run` sets them: the defaults, and --force.
template <class Options>
Options forced(const StageContext& c) {
  Options o;
  o.force = c.force;
  return o;
}

// The report of a campaign-wide stage that processes no frames.
template <class Outcome>
StageReport campaign_report(const Outcome& out, std::string message) {
  return {out.skipped, 0, 0, std::move(message)};
}

StageReport from_video(const video::StageSummary& s) {
  return {s.skipped, s.frames, s.frames_per_s, s.message};
}

StageReport decode(const StageContext& c) {
  auto o = forced<video::DecodeOptions>(c);
  o.progress = c.progress;
  return from_video(video::run_decode(c.db, c.run_id, o));
}

#if WINDBOB_HAVE_VISION
StageReport track(const StageContext& c) {
  auto o = forced<vision::TrackOptions>(c);
  o.progress = c.progress;
  return from_video(vision::run_track(c.db, c.run_id, o));
}
#endif

StageReport kinematics(const StageContext& c) {
  const auto out = kinematics::run_kinematics_stage(c.db, c.run_id,
                                                    forced<kinematics::KinematicsStageOptions>(c));
  return {out.skipped, out.frames, out.frames_per_s, out.message};
}

StageReport fit(const StageContext& c) {
  const auto out = fit::run_fit_stage(c.db, forced<fit::FitStageOptions>(c));
  return campaign_report(out, out.message);
}

StageReport estimate(const StageContext& c) {
  auto o = forced<estimate::EstimateStageOptions>(c);
  o.run_ids = {c.run_id};
  StageReport r;
  for (const auto& out : estimate::run_estimate_stage(c.db, o)) {
    if (out.status == estimate::RunOutcome::Status::kFailed) throw std::runtime_error(out.message);
    r.skipped = out.status == estimate::RunOutcome::Status::kSkipped;
    r.message = out.message;
  }
  return r;
}

StageReport summarize(const StageContext& c) {
  const auto out = estimate::run_summarize_stage(c.db, forced<estimate::SummarizeOptions>(c));
  // The log names each warning (a short or sparse window), not only their count.
  std::string message = out.message;
  for (const std::string& w : out.warnings) message += "; warning: " + w;
  return campaign_report(out, message);
}

// The discrepancy workflow (windbob-diagnose): minutes of refits, so only on request.
StageReport diagnose(const StageContext& c) {
  const auto out = diagnose::run_diagnose_stage(c.db, forced<diagnose::DiagnoseStageOptions>(c));
  std::string named;
  for (const auto& r : out.record.rows)
    if (r.verdict == "added" || r.verdict == "ambiguous")
      named += (named.empty() ? "" : ", ") + r.effect + " (" + r.verdict + ")";
  return campaign_report(out, "final model " + out.record.final_model +
                                  (named.empty() ? ", nothing named" : ": " + named));
}

// Every wind run again with the diagnosed model, beside the base estimates.
StageReport reestimate(const StageContext& c) {
  const auto out = estimate::run_reestimate_stage(c.db, forced<estimate::ReestimateOptions>(c));
  return campaign_report(out, out.message);
}

// The report is rebuilt every time (it has no freshness of its own; it is cheap
// beside the video stages and replaces the previous one atomically).
StageReport report(const StageContext& c) {
  const auto out = reports::run_report(c.db, {});
  return {false, 0, 0,
          std::to_string(out.figures_drawn) + " figures, " + std::to_string(out.tables_exported) +
              " tables in " + out.index_html.string()};
}

bool wind_runs(const store::RunRecord& r) { return r.kind == "wind"; }
}  // namespace

const std::vector<StageEntry>& driver_stages() {
  //  name          scope            after_all_runs  applies    run
  static const std::vector<StageEntry> table = {
    {"decode", Scope::kPerRun, false, nullptr, decode},
#if WINDBOB_HAVE_VISION
    {"track", Scope::kPerRun, false, nullptr, track},
#endif
    {"kinematics", Scope::kPerRun, true, nullptr, kinematics},
    {"fit", Scope::kCampaign, false, nullptr, fit},
    {"estimate", Scope::kPerRun, false, wind_runs, estimate},
    {"summarize", Scope::kCampaign, false, nullptr, summarize},
    {"report", Scope::kCampaign, false, nullptr, report},
  };
  return table;
}

const std::vector<StageEntry>& driver_stages_with_diagnose() {
  static const std::vector<StageEntry> table = [] {
    std::vector<StageEntry> t = driver_stages();
    auto at =
        std::find_if(t.begin(), t.end(), [](const StageEntry& s) { return s.name == "report"; });
    at = t.insert(at, {"diagnose", Scope::kCampaign, false, nullptr, diagnose});
    t.insert(at + 1, {"reestimate", Scope::kCampaign, false, nullptr, reestimate});
    return t;
  }();
  return table;
}

}  // namespace windbob::campaign
