#include "reports/report.h"

#include <unistd.h>

#include <fcntl.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <random>

#include <fmt/format.h>

#include "pipeline/core/version.h"
#include "pipeline/estimate/settled_window.h"
#include "pipeline/model/derived.h"
#include "pipeline/store/estimates.h"
#include "pipeline/store/report_queries.h"
#include "pipeline/store/stage_runs.h"
#include "pipeline/store/storage_problem.h"
#include "pipeline/store/summary_budget.h"
#include "pipeline/summary/anemometer_gap.h"
#include "reports/csv_export.h"
#include "reports/figures.h"
#include "reports/html_page.h"
#include "reports/run_simulation.h"

namespace windbob::reports {

namespace fs = std::filesystem;

namespace {

// The tables the pipeline promises to outside tools (docs/architecture.md).
const char* const kContractTables[] = {"campaign", "run",     "detection",   "kinematics", "fit",
                                       "estimate", "summary", "discrepancy", "stage_run"};

// Empty for a missing (non-finite) value.
std::string number_or_empty(const char* format, double v) {
  return std::isfinite(v) ? format_number(format, v) : "";
}

// Seconds since the epoch of "2026-12-12T07:15:03.123Z"; NaN when unparsable.
double iso_seconds(const std::string& iso) {
  std::tm tm{};
  double sec = 0;
  if (std::sscanf(iso.c_str(), "%d-%d-%dT%d:%d:%lf", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
                  &tm.tm_hour, &tm.tm_min, &sec) != 6)
    return NAN;
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  tm.tm_sec = 0;
  return static_cast<double>(timegm(&tm)) + sec;
}

HtmlTable runs_table(const ReportContext& ctx) {
  HtmlTable t;
  t.caption = fmt::format(
      "Runs: measured angle over the last {:.0f} s and the wind it implies at "
      "equilibrium",
      ctx.options.summary_window_s);
  t.header = {"run", "kind",           "throttle (%)", "anemometer (m/s)", "frames",
              "fps", "ball found (%)", "mean θ (deg)", "std θ (deg)",      "W from mean θ (m/s)"};
  for (const auto& r : ctx.runs) {
    const store::PixelTrack px = store::read_pixel_track(*ctx.db, r.run_id);
    const store::AngleTrack ang = store::read_angle_track(*ctx.db, r.run_id);
    std::size_t found = 0;
    for (double x : px.cx_px) found += std::isfinite(x) ? 1 : 0;
    const WindowStats late = last_window_theta(ang, ctx.options.summary_window_s);
    const bool wind = r.kind == "wind" && late.n > 0;
    const auto anemometer = anemometer_wind(ctx, r);
    t.rows.push_back(
        {r.run_id, r.kind, r.throttle_pct ? number_or_empty("{:.0f}", *r.throttle_pct) : "",
         anemometer ? number_or_empty("{:.2f}", anemometer->mean_m_s) : "",
         r.video ? std::to_string(r.video->n_frames) : std::to_string(px.size()),
         r.video ? number_or_empty("{:.3f}", r.video->fps) : "",
         px.size() ? number_or_empty("{:.1f}", 100.0 * found / px.size()) : "",
         late.n ? number_or_empty("{:.3f}", late.mean * 180 / M_PI) : "",
         late.n ? number_or_empty("{:.3f}", late.std * 180 / M_PI) : "",
         wind ? number_or_empty("{:.3f}", model::wind_from_equilibrium_m_s(ctx.params, late.mean))
              : ""});
  }
  return t;
}

// One row per wind run (by throttle), one column per method: mean ± std over the
// last window, as the paper's Fig. 14 reads; the long form is in summary.csv.
HtmlTable summary_table(const ReportContext& ctx) {
  static const char* const kMethods[] = {"equilibrium", "dynamic", "ekf", "ekf_smoothed"};
  const auto summaries = store::list_summaries(*ctx.db);
  HtmlTable t;
  double window_s = ctx.options.summary_window_s;
  for (const auto& s : summaries) window_s = s.window_s;
  t.caption = "Per-throttle summary (table summary): wind over each run's last " +
              number_or_empty("{:.0f}", window_s) +
              " s after the wind settled, mean ± std (m/s), per method and the anemometer; "
              "the window, when θ settled, and its coverage (share of the window's frames "
              "with an angle). Marked: short (less than " +
              number_or_empty("{:.0f}", window_s) + " s after settling) and low coverage (below " +
              number_or_empty("{:.0f}", 100 * estimate::kLowCoverage) +
              " %); a number marked ! rests on bad data, and the marks say why (too little "
              "coverage, damaged video frames, an inconsistent EKF, many dynamic outliers)";
  t.header = {"run",          "throttle (%)", "anemometer",       "equilibrium", "dynamic",
              "EKF",          "EKF smoothed", "EKF − anemometer", "window (s)",  "settled at (s)",
              "coverage (%)", "marks"};
  const auto pm = [](const std::optional<double>& m, const std::optional<double>& sd) {
    return m ? number_or_empty("{:.3f}", *m) + (sd ? " ± " + number_or_empty("{:.3f}", *sd) : "")
             : std::string();
  };
  for (const store::RunRecord* run : ctx.wind_runs()) {
    std::vector<std::string> row = {run->run_id, run->throttle_pct
                                                     ? number_or_empty("{:.0f}", *run->throttle_pct)
                                                     : ""};
    std::optional<double> an_mean, an_std, ekf;
    std::vector<std::string> cells;
    const store::SummaryRecord* window = nullptr;  // the same for every method
    std::vector<std::string> suspect;              // the reasons of the cells marked '!'
    bool any = false;
    for (const char* m : kMethods) {
      std::string cell;
      for (const auto& s : summaries)
        if (s.run_id == run->run_id && s.method == m) {
          cell = pm(s.mean_m_s, s.std_m_s);
          if (!s.suspect.empty()) {
            cell += " !";  // the marks column says why
            for (const std::string& why : s.suspect)
              if (std::find(suspect.begin(), suspect.end(), why) == suspect.end())
                suspect.push_back(why);
          }
          any = true;
          window = &s;
          if (s.anemometer_mean_m_s) {
            an_mean = s.anemometer_mean_m_s;
            an_std = s.anemometer_std_m_s;
          }
          if (std::string(m) == "ekf") ekf = s.mean_m_s;
        }
      cells.push_back(cell);
    }
    if (!any) continue;
    row.push_back(pm(an_mean, an_std));
    row.insert(row.end(), cells.begin(), cells.end());
    row.push_back(ekf && an_mean ? number_or_empty("{:+.3f}", *ekf - *an_mean) : "");
    row.push_back(number_or_empty("{:.2f}", window->t_begin_s) + "–" +
                  number_or_empty("{:.2f}", window->t_end_s));
    row.push_back(window->settle_s ? number_or_empty("{:.2f}", *window->settle_s) : "not found");
    row.push_back(window->coverage ? number_or_empty("{:.0f}", 100 * *window->coverage) : "");
    std::string marks;
    if (window->window_short) marks = "short";
    if (!window->coverage || *window->coverage < estimate::kLowCoverage)
      marks += std::string(marks.empty() ? "" : ", ") + "low coverage";
    for (const std::string& why : suspect)
      marks += std::string(marks.empty() ? "! " : "; ! ") + why;
    row.push_back(marks);
    t.rows.push_back(std::move(row));
  }
  if (t.rows.empty())
    t.rows.push_back({"(no summaries yet: windbob-summarize has not run)", "", "", "", "", "", "",
                      "", "", "", "", ""});
  return t;
}

// The uncertainty budget of each wind run's EKF mean (table summary_budget),
// in the form of GUM (JCGM 100) §7.2.6: source, input, sensitivity, part.
HtmlTable budget_table(const ReportContext& ctx) {
  static const std::map<std::string, std::string> kSources = {
      {"turbulence", "turbulence of the wind (batch-means scatter of the window)"},
      {"tracking", "tracking (angle error: the fit's residual RMS)"},
      {"pivot", "pivot pixel"},
      {"drag_coefficient", "drag coefficient C_d (fit)"},
      {"fitted_other", "other fitted parameters, correlations, leave-one-run-out"},
      {"string_length", "string length (manifest)"},
      {"frame_rate", "frame rate (manifest, fractional)"},
      {"model_choice", "choice among look-alike effects the diagnosis could not tell apart"}};
  HtmlTable t;
  t.caption =
      "Uncertainty budget of each wind run's EKF mean (table summary_budget; every "
      "method's in the CSV): per source the standard uncertainty u(x) of its input, the "
      "sensitivity |∂W/∂x| at the measured angle and its part |∂W/∂x|·u(x); combined in "
      "quadrature (sources uncorrelated). docs/physics.md §6.5";
  t.header = {"run", "source", "u(x)", "|∂W/∂x|", "part (m/s)", "share of u² (%)"};
  const auto rows = store::list_summary_budget(*ctx.db);
  const auto summaries = store::list_summaries(*ctx.db);
  for (const store::RunRecord* run : ctx.wind_runs()) {
    std::optional<double> combined;
    for (const auto& s : summaries)
      if (s.run_id == run->run_id && s.method == "ekf") combined = s.u_m_s;
    bool any = false;
    for (const auto& b : rows) {
      if (b.run_id != run->run_id || b.method != "ekf") continue;
      any = true;
      const auto name = kSources.find(b.source);
      const std::string unit = b.input_unit == "1" ? "" : " " + b.input_unit;
      const std::string per = b.input_unit == "1" ? "m/s" : "m/s per " + b.input_unit;
      t.rows.push_back(
          {run->run_id, name == kSources.end() ? b.source : name->second,
           b.input_sigma ? number_or_empty("{:.3g}", *b.input_sigma) + unit : "",
           b.sensitivity ? number_or_empty("{:.3g}", *b.sensitivity) + " " + per : "",
           b.u_m_s ? number_or_empty("{:.4f}", *b.u_m_s) : "unknown",
           b.u_m_s && combined && *combined > 0
               ? number_or_empty("{:.1f}", 100 * *b.u_m_s * *b.u_m_s / (*combined * *combined))
               : ""});
    }
    if (any)
      t.rows.push_back({run->run_id, "combined standard uncertainty u", "", "",
                        combined ? number_or_empty("{:.4f}", *combined) : "", "100"});
  }
  if (t.rows.empty())
    t.rows.push_back(
        {"(no budget yet: windbob-summarize has not run with a fit)", "", "", "", "", ""});
  return t;
}

// Drawn only when a run has 3-D estimates; an empty id otherwise.
PageFigure wind_direction_or_skip(const FigureTarget& target) {
  return wind_direction_figure(target).value_or(PageFigure{});
}

// Drawn only when there is a diagnosed model; an empty id otherwise.
PageFigure fig14_diagnosed_or_skip(const FigureTarget& target) {
  return fig14_diagnosed(target).value_or(PageFigure{});
}

HtmlTable calibration_table(const store::Database& db) {
  HtmlTable t;
  t.caption =
      "Throttle → wind calibration lines (table calibration): W = intercept + slope · "
      "throttle, per model";
  t.header = {"model",   "method",
              "runs",    "intercept (m/s)",
              "± (m/s)", "slope (m/s per %)",
              "±",       "residual RMS (m/s)"};
  for (const std::string& model : store::estimate_models(db))
    for (const auto& c : store::list_calibrations(db, model))
      t.rows.push_back(
          {model, c.method, std::to_string(c.n_runs), number_or_empty("{:.4f}", c.intercept_m_s),
           c.intercept_sigma_m_s ? number_or_empty("{:.4f}", *c.intercept_sigma_m_s) : "",
           number_or_empty("{:.5f}", c.slope_m_s_per_pct),
           c.slope_sigma_m_s_per_pct ? number_or_empty("{:.5f}", *c.slope_sigma_m_s_per_pct) : "",
           number_or_empty("{:.4f}", c.residual_rms_m_s)});
  return t;
}

// Base and diagnosed model side by side for the EKF, with the gap to the
// anemometer and what is left beyond its expanded uncertainty.
std::optional<HtmlTable> model_comparison_table(const ReportContext& ctx) {
  const std::string model = store::diagnosed_estimate_model(*ctx.db);
  if (model.empty()) return std::nullopt;
  const estimate::GapComparison g =
      estimate::compare_anemometer_gap(ctx.runs, store::list_summaries(*ctx.db),
                                       store::list_summaries(*ctx.db, model), model, "ekf");
  HtmlTable t;
  t.caption = "EKF wind with the base model and with " + model +
              " (m/s, ± the standard uncertainty u of the window mean), the gap to the "
              "anemometer, and its expanded uncertainty U = 2u. Mean gap " +
              number_or_empty("{:+.3f}", g.base.mean_m_s) + " → " +
              number_or_empty("{:+.3f}", g.diagnosed.mean_m_s) + " m/s, RMS " +
              number_or_empty("{:.3f}", g.base.rms_m_s) + " → " +
              number_or_empty("{:.3f}", g.diagnosed.rms_m_s) + " m/s.";
  t.header = {"run",      "throttle (%)", "anemometer",   "EKF base", "EKF " + model,
              "gap base", "gap " + model, "U of the gap", "left over"};
  const auto pm = [](const std::optional<double>& m, const std::optional<double>& u) {
    return m ? number_or_empty("{:.3f}", *m) + (u ? " ± " + number_or_empty("{:.3f}", *u) : "")
             : std::string();
  };
  for (const estimate::GapRow& r : g.rows)
    t.rows.push_back(
        {r.run_id, r.throttle_pct ? number_or_empty("{:.0f}", *r.throttle_pct) : "",
         pm(r.anemometer_m_s, r.anemometer_u_m_s), pm(r.base_m_s, r.base_u_m_s),
         pm(r.diagnosed_m_s, r.diagnosed_u_m_s),
         r.gap_base_m_s ? number_or_empty("{:+.3f}", *r.gap_base_m_s) : "",
         r.gap_diagnosed_m_s ? number_or_empty("{:+.3f}", *r.gap_diagnosed_m_s) : "",
         r.gap_diagnosed_u_m_s ? number_or_empty("{:.3f}", 2 * *r.gap_diagnosed_u_m_s) : "",
         r.left_over ? number_or_empty("{:+.3f} m/s", *r.gap_diagnosed_m_s) : "no"});
  return t;
}

HtmlTable fit_table(const ReportContext& ctx) {
  HtmlTable t;
  t.caption = "Model fit (tables fit, fit_info, fit_run): the newest fit of the base model";
  t.header = {"fit", "model", "parameter", "value", "σ", "cost (rad²)", "residual RMS (deg)"};
  if (!ctx.fit) {
    t.rows.push_back({"(no fit yet: windbob-fit has not run)", "", "", "", "", "", ""});
    return t;
  }
  const store::FitRecord& f = *ctx.fit;
  for (const auto& p : f.params)
    t.rows.push_back(
        {std::to_string(f.fit_id), f.model, p.param, number_or_empty("{:.6g}", p.value),
         p.sigma ? number_or_empty("{:.3g}", *p.sigma) : "", number_or_empty("{:.4g}", f.cost),
         number_or_empty("{:.4f}", f.residual_rms_rad * 180 / M_PI)});
  if (f.cd_theory)
    t.rows.push_back({std::to_string(f.fit_id), "theory", "cd (sphere correlation)",
                      number_or_empty("{:.4f}", *f.cd_theory), "",
                      f.reynolds ? "at Re = " + number_or_empty("{:.4g}", *f.reynolds) : "", ""});
  for (const auto& r : f.runs)
    for (const auto& p : r.params)
      t.rows.push_back({std::to_string(f.fit_id), "run " + r.run_id, p.param,
                        number_or_empty("{:.6g}", p.value),
                        p.sigma ? number_or_empty("{:.3g}", *p.sigma) : "", "",
                        number_or_empty("{:.4f}", r.rms_rad * 180 / M_PI)});
  t.rows.push_back({std::to_string(f.fit_id), "solver", f.converged ? "converged" : "NOT converged",
                    std::to_string(f.n_samples) + " samples", "", "", ""});
  return t;
}

// Totals per stage over its newest real execution per run (skips of fresh work
// counted apart): what the results in the store cost to compute.
HtmlTable stage_totals_table(const store::Database& db) {
  HtmlTable t;
  t.caption =
      "Stage timings per stage (newest execution of each stage per run; skips of "
      "fresh work counted apart)";
  t.header = {"stage",        "runs", "ok", "failed", "skipped (fresh)", "total duration (s)",
              "mean frames/s"};
  struct Totals {
    int runs = 0, ok = 0, failed = 0, skipped = 0, fps_n = 0;
    double seconds = 0, fps_sum = 0;
  };
  std::vector<std::pair<std::string, Totals>> order;  // stages in first-seen order
  std::map<std::pair<std::string, std::string>, store::StageRun> newest;
  const auto all = store::list_stage_runs(db);
  for (const auto& s : all)
    if (s.status != "skipped") newest[{s.stage, s.run_id.value_or("")}] = s;  // last one wins
  for (const auto& s : all) {
    auto it = std::find_if(order.begin(), order.end(), [&](auto& p) { return p.first == s.stage; });
    if (it == order.end()) it = order.insert(order.end(), {s.stage, Totals{}});
    Totals& x = it->second;
    if (s.status == "skipped") {
      ++x.skipped;
      continue;
    }
    if (newest[{s.stage, s.run_id.value_or("")}].stage_run_id != s.stage_run_id) continue;
    ++x.runs;
    x.ok += s.status == "ok";
    x.failed += s.status == "failed";
    if (s.finished_at) {
      const double d = iso_seconds(*s.finished_at) - iso_seconds(s.started_at);
      if (std::isfinite(d)) x.seconds += d;
    }
    if (s.frames_per_s) {
      x.fps_sum += *s.frames_per_s;
      ++x.fps_n;
    }
  }
  for (const auto& [stage, x] : order)
    t.rows.push_back({stage, std::to_string(x.runs), std::to_string(x.ok), std::to_string(x.failed),
                      std::to_string(x.skipped), number_or_empty("{:.2f}", x.seconds),
                      x.fps_n ? number_or_empty("{:.1f}", x.fps_sum / x.fps_n) : ""});
  return t;
}

HtmlTable stage_table(const store::Database& db) {
  HtmlTable t;
  t.caption = "Stage timings (table stage_run)";
  t.header = {"stage", "run", "status", "started (UTC)", "duration (s)", "frames/s", "message"};
  for (const auto& s : store::list_stage_runs(db)) {
    const double d = s.finished_at ? iso_seconds(*s.finished_at) - iso_seconds(s.started_at) : NAN;
    t.rows.push_back({s.stage, s.run_id.value_or("(campaign)"), s.status, s.started_at,
                      number_or_empty("{:.3f}", d),
                      s.frames_per_s ? number_or_empty("{:.1f}", *s.frames_per_s) : "",
                      s.message.value_or("")});
  }
  if (t.rows.empty()) t.rows.push_back({"(no stage has run)", "", "", "", "", "", ""});
  return t;
}

// The temporary folder the report is built in, beside its final place.
fs::path temporary_dir(const fs::path& final_dir) {
  std::random_device rd;
  const std::string suffix = fmt::format(".tmp-{}-{:08x}", static_cast<int>(::getpid()), rd());
  return final_dir.parent_path() / ("." + final_dir.filename().string() + suffix);
}

// Puts `built` where `final_dir` is, in one rename: an existing report is swapped
// out atomically (renameat2 RENAME_EXCHANGE) and then deleted.
void move_into_place(const fs::path& built, const fs::path& final_dir) {
  std::error_code ec;
  if (fs::exists(final_dir, ec)) {
    if (!fs::is_directory(final_dir))
      throw std::runtime_error(final_dir.string() + ": exists and is not a folder");
    if (::renameat2(AT_FDCWD, built.c_str(), AT_FDCWD, final_dir.c_str(), RENAME_EXCHANGE) != 0)
      throw std::runtime_error(final_dir.string() +
                               ": cannot replace the old report: " + std::strerror(errno));
    fs::remove_all(built, ec);  // now the old report
    return;
  }
  fs::rename(built, final_dir);
}

}  // namespace

ReportResult run_report(const store::Database& db, const ReportOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ReportResult result;
  const ReportContext ctx = load_context(db, options);
  result.dir = fs::absolute(report_dir(db, options)).lexically_normal();
  if (result.dir.filename().empty()) result.dir = result.dir.parent_path();
  fs::create_directories(result.dir.parent_path());
  const fs::path tmp = temporary_dir(result.dir);
  fs::remove_all(tmp);
  fs::create_directories(tmp / "figures");
  fs::create_directories(tmp / "csv");
  try {
    ReportPage page;
    page.title = "windbob report — campaign " + ctx.campaign_name();
    page.intro.push_back("Store: " + db.path() +
                         ". Drawn from the store and the model only; "
                         "each figure's data file and gnuplot script sit beside its images, so "
                         "one figure can be restyled and redrawn with `gnuplot NAME.gp` in the "
                         "figures folder.");
    page.intro.push_back("Model parameters: " + ctx.params_source + ".");

    FigureTarget target{&ctx, tmp / "figures", "figures"};
    using FigureFn = PageFigure (*)(const FigureTarget&);
    const FigureFn figures[] = {fig07_simulated_estimators, fig09_free_swing_fit,
                                fig10_pixel_track,          fig11_angles,
                                fig12a_throttle_histories,  fig12b_equilibrium_angle,
                                fig13_run_estimators,       fig14_estimates_vs_anemometer,
                                fig14_diagnosed_or_skip,    wind_direction_or_skip,
                                anemometer_gap_figure,      discrepancy_figure,
                                camera_calibration_figure};
    for (FigureFn f : figures) {
      PageFigure fig = f(target);
      if (fig.id.empty()) continue;  // a figure that does not apply to this store
      if (fig.png) {
        ++result.figures_drawn;
      } else {
        (fig.failed ? result.figures_failed : result.figures_missing)++;
        result.notes.push_back(fig.id + ": " + fig.note);
      }
      page.figures.push_back(std::move(fig));
    }

    page.tables.push_back(summary_table(ctx));
    page.tables.push_back(budget_table(ctx));
    if (auto t = model_comparison_table(ctx)) page.tables.push_back(std::move(*t));
    page.tables.push_back(calibration_table(db));
    page.tables.push_back(fit_table(ctx));
    page.tables.push_back(runs_table(ctx));
    page.tables.push_back(stage_totals_table(db));
    page.tables.push_back(stage_table(db));

    const std::vector<CsvExport> exports = export_tables(db, tmp / "csv");
    result.tables_exported = exports.size();
    for (const auto& e : exports) {
      bool contract = false;
      for (const char* c : kContractTables) contract = contract || e.table == c;
      page.csv_links.push_back(
          {"csv/" + e.table + ".csv", e.table + ".csv",
           std::to_string(e.n_rows) + " rows" + (contract ? " (contract table)" : "")});
    }
    for (const char* c : kContractTables)
      if (!store::has_table(db, c))
        page.csv_links.push_back(
            {"#exports", std::string(c) + ".csv", "not in this store yet (its stage has not run)"});

    page.footer =
        "windbob " + windbob::code_version() + ", report written " + store::utc_now_iso8601();
    {
      std::ofstream f(tmp / "index.html", std::ios::binary);
      f << render_html(page);
      if (!f.flush())
        throw std::runtime_error((tmp / "index.html").string() + ": write failed" +
                                 store::storage_problem(tmp.string()));
    }
    move_into_place(tmp, result.dir);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  }
  result.index_html = result.dir / "index.html";
  result.elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.message = fmt::format("{} figures, {} tables in {}", result.figures_drawn,
                               result.tables_exported, result.index_html.string());
  return result;
}

}  // namespace windbob::reports
