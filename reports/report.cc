#include "reports/report.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <cstring>
#include <random>
#include <fcntl.h>

#include "pipeline/core/version.h"
#include "pipeline/model/derived.h"
#include "pipeline/store/report_queries.h"
#include "pipeline/store/stage_runs.h"
#include "reports/csv_export.h"
#include "reports/figures.h"
#include "reports/html_page.h"
#include "reports/run_simulation.h"

namespace windbob::reports {

namespace fs = std::filesystem;

namespace {

// The tables the pipeline promises to outside tools (DESIGN §3).
const char* const kContractTables[] = {"campaign", "run",      "detection",   "kinematics",
                                       "fit",      "estimate", "summary",     "discrepancy",
                                       "stage_run"};

std::string fmt(const char* format, double v) {
  if (!std::isfinite(v)) return "";
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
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
  char caption[160];
  std::snprintf(caption, sizeof caption,
                "Runs: measured angle over the last %.0f s and the wind it implies at "
                "equilibrium",
                ctx.options.summary_window_s);
  t.caption = caption;
  t.header = {"run",        "kind",         "throttle (%)",      "anemometer (m/s)",
              "frames",     "fps",          "ball found (%)",    "mean θ (deg)",
              "std θ (deg)", "W from mean θ (m/s)"};
  for (const auto& r : ctx.runs) {
    const store::PixelTrack px = store::read_pixel_track(*ctx.db, r.run_id);
    const store::AngleTrack ang = store::read_angle_track(*ctx.db, r.run_id);
    std::size_t found = 0;
    for (double x : px.cx_px) found += std::isfinite(x) ? 1 : 0;
    const WindowStats late = last_window_theta(ang, ctx.options.summary_window_s);
    const bool wind = r.kind == "wind" && late.n > 0;
    t.rows.push_back(
        {r.run_id, r.kind, r.throttle_pct ? fmt("%.0f", *r.throttle_pct) : "",
         r.anemometer_m_s ? fmt("%.2f", *r.anemometer_m_s) : "",
         r.video ? std::to_string(r.video->n_frames) : std::to_string(px.size()),
         r.video ? fmt("%.3f", r.video->fps) : "",
         px.size() ? fmt("%.1f", 100.0 * found / px.size()) : "",
         late.n ? fmt("%.3f", late.mean * 180 / M_PI) : "",
         late.n ? fmt("%.3f", late.std * 180 / M_PI) : "",
         wind ? fmt("%.3f", model::wind_from_equilibrium_m_s(ctx.params, late.mean)) : ""});
  }
  return t;
}

HtmlTable stage_table(const store::Database& db) {
  HtmlTable t;
  t.caption = "Stage timings (table stage_run)";
  t.header = {"stage", "run", "status", "started (UTC)", "duration (s)", "frames/s", "message"};
  for (const auto& s : store::list_stage_runs(db)) {
    const double d = s.finished_at ? iso_seconds(*s.finished_at) - iso_seconds(s.started_at) : NAN;
    t.rows.push_back({s.stage, s.run_id.value_or("(campaign)"), s.status, s.started_at,
                      fmt("%.3f", d), s.frames_per_s ? fmt("%.1f", *s.frames_per_s) : "",
                      s.message.value_or("")});
  }
  if (t.rows.empty()) t.rows.push_back({"(no stage has run)", "", "", "", "", "", ""});
  return t;
}

// The temporary folder the report is built in, beside its final place.
fs::path temporary_dir(const fs::path& final_dir) {
  std::random_device rd;
  char suffix[40];
  std::snprintf(suffix, sizeof suffix, ".tmp-%d-%08x", static_cast<int>(::getpid()), rd());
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
      throw std::runtime_error(final_dir.string() + ": cannot replace the old report: " +
                               std::strerror(errno));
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
    page.intro.push_back("Store: " + db.path() + ". Drawn from the store and the model only; "
                         "each figure's data file and gnuplot script sit beside its images, so "
                         "one figure can be restyled and redrawn with `gnuplot NAME.gp` in the "
                         "figures folder.");
    page.intro.push_back("Model parameters: " + ctx.params_source + ".");

    FigureTarget target{&ctx, tmp / "figures", "figures"};
    using FigureFn = PageFigure (*)(const FigureTarget&);
    const FigureFn figures[] = {fig07_simulated_estimators,   fig09_free_swing_fit,
                                fig10_pixel_track,            fig11_angles,
                                fig12a_throttle_histories,    fig12b_equilibrium_angle,
                                fig13_run_estimators,         fig14_estimates_vs_anemometer,
                                discrepancy_figure};
    for (FigureFn f : figures) {
      PageFigure fig = f(target);
      if (fig.png) {
        ++result.figures_drawn;
      } else {
        (fig.failed ? result.figures_failed : result.figures_missing)++;
        result.notes.push_back(fig.id + ": " + fig.note);
      }
      page.figures.push_back(std::move(fig));
    }

    page.tables.push_back(runs_table(ctx));
    page.tables.push_back(stage_table(db));

    const std::vector<CsvExport> exports = export_tables(db, tmp / "csv");
    result.tables_exported = exports.size();
    for (const auto& e : exports) {
      bool contract = false;
      for (const char* c : kContractTables) contract = contract || e.table == c;
      page.csv_links.push_back({"csv/" + e.table + ".csv", e.table + ".csv",
                                std::to_string(e.n_rows) + " rows" +
                                    (contract ? " (contract table)" : "")});
    }
    for (const char* c : kContractTables)
      if (!store::has_table(db, c))
        page.csv_links.push_back({"#exports", std::string(c) + ".csv",
                                  "not in this store yet (its stage has not run)"});

    page.footer = "windbob " + windbob::code_version() + ", report written " +
                  store::utc_now_iso8601();
    {
      std::ofstream f(tmp / "index.html", std::ios::binary);
      f << render_html(page);
      if (!f.flush()) throw std::runtime_error((tmp / "index.html").string() + ": write failed");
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
  return result;
}

}  // namespace windbob::reports
