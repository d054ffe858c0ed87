#include "reports/report_context.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "pipeline/config/manifest.h"
#include "pipeline/core/json_reader.h"
#include "pipeline/model/params_json.h"
#include "pipeline/store/report_queries.h"

namespace windbob::reports {

namespace fs = std::filesystem;

const store::RunRecord* ReportContext::run(const std::string& run_id) const {
  for (const auto& r : runs)
    if (r.run_id == run_id) return &r;
  return nullptr;
}

std::vector<const store::RunRecord*> ReportContext::wind_runs() const {
  std::vector<const store::RunRecord*> out;
  for (const auto& r : runs)
    if (r.kind == "wind") out.push_back(&r);
  return out;  // list_runs already orders by throttle
}

std::string ReportContext::campaign_name() const {
  return campaign ? campaign->name : fs::path(db->path()).stem().string();
}

fs::path report_dir(const store::Database& db, const ReportOptions& options) {
  if (!options.out_dir.empty()) return options.out_dir;
  const fs::path store(db.path());
  return store.parent_path() / (store.stem().string() + "_report");
}

ReportContext load_context(const store::Database& db, const ReportOptions& options) {
  ReportContext ctx;
  ctx.db = &db;
  ctx.options = options;
  ctx.campaign = store::get_campaign(db);
  ctx.runs = store::list_runs(db);

  if (ctx.campaign) {
    try {
      campaign::ManifestReadOptions read;
      read.require_files = false;  // the report never opens the videos
      ctx.params = campaign::manifest_from_json(nlohmann::json::parse(ctx.campaign->manifest_json),
                                                ctx.campaign->manifest_path, read)
                       .apparatus.params();
      ctx.params_source = "apparatus from the campaign manifest";
    } catch (const std::exception& e) {
      ctx.params_source = std::string("model defaults (manifest unreadable: ") + e.what() + ")";
    }
  } else {
    ctx.params_source = "model defaults (no campaign in the store)";
  }
  if (store::has_table(db, "fit_info")) ctx.fit = store::latest_fit(db, "base");
  if (ctx.fit) {
    // The fit's full parameter set (fitted values written in, the rest fixed).
    try {
      const nlohmann::json doc = nlohmann::json::parse(ctx.fit->params_json);
      ctx.params =
          model::params_from_json(JsonReader(doc, "fit " + std::to_string(ctx.fit->fit_id)),
                                  ctx.params);
    } catch (const std::exception& e) {
      ctx.params_source += std::string(" (fit parameters unreadable: ") + e.what() + ")";
    }
    const store::FitParam* cd = ctx.fit->find("cd");
    ctx.params_source += fmt::format("; C_d = {:.4f}", ctx.params.drag_coefficient);
    if (cd && cd->sigma) {
      ctx.params_source += fmt::format(" ± {:.4f}", *cd->sigma);
    }
    ctx.params_source +=
        " fitted (fit " + std::to_string(ctx.fit->fit_id) + ", model " + ctx.fit->model + ")";
    if (ctx.fit->cd_theory && ctx.fit->reynolds) {
      ctx.params_source += fmt::format("; sphere correlation C_d(Re = {:.3g}) = {:.3f}",
                                       *ctx.fit->reynolds, *ctx.fit->cd_theory);
    }
  } else {
    ctx.params_source += fmt::format("; C_d = {:.4f} (not fitted)", ctx.params.drag_coefficient);
  }

  for (const auto& r : ctx.runs)
    if (r.kind == "free_swing") {
      ctx.free_swing_run_id = r.run_id;
      break;
    }
  if (!options.featured_run_id.empty()) {
    if (!ctx.run(options.featured_run_id)) {
      std::string known;
      for (const auto& r : ctx.runs) known += (known.empty() ? "" : ", ") + r.run_id;
      throw std::invalid_argument(db.path() + ": no run '" + options.featured_run_id +
                                  "' in this store (runs: " + (known.empty() ? "none" : known) +
                                  ")");
    }
    ctx.featured_run_id = options.featured_run_id;
  } else {
    // The wind run nearest the paper's 40 %, preferring runs with angles over
    // runs with detections only; else any run with data.
    double best = 1e300;
    for (const auto& r : ctx.runs) {
      const store::RunDataCounts n = store::count_run_data(db, r.run_id);
      if (n.detections == 0 && n.angles == 0) continue;
      const double score = (r.kind == "wind" ? 0.0 : 1e6) + (n.angles > 0 ? 0.0 : 1e3) +
                           std::abs(r.throttle_pct.value_or(100.0) - 40.0);
      if (score < best) {
        best = score;
        ctx.featured_run_id = r.run_id;
      }
    }
  }
  return ctx;
}

}  // namespace windbob::reports
