// The discrepancy workflow's before/after figure: per run, the
// residual RMS of the base model and after each effect the workflow added, on a
// log axis so a gap that shrinks tenfold reads as clearly as one that halves;
// the candidates tried and their verdicts follow as a table.

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "pipeline/store/discrepancy.h"
#include "pipeline/store/report_queries.h"
#include "reports/csv_export.h"
#include "reports/figures.h"

namespace windbob::reports {

namespace {
constexpr double kRad2Deg = 180 / M_PI;
}  // namespace

PageFigure discrepancy_figure(const FigureTarget& target) {
  const ReportContext& ctx = *target.ctx;
  PageFigure fig =
      page_figure("discrepancy", "Model discrepancy — before and after the identified effects");
  if (!store::has_table(*ctx.db, "discrepancy"))
    return missing(fig, "This store has no discrepancy table yet (windbob-diagnose has not run).");
  const std::optional<store::DiagnosisRecord> d = store::get_diagnosis(*ctx.db);
  if (!d || d->rows.empty())
    return missing(fig,
                   "No diagnosis is in the store (run windbob-diagnose, or windbob run "
                   "--diagnose).");

  // The candidates table: every row of the contract table, RMS in degrees.
  HtmlTable t;
  t.caption = "Candidates tried per step (table discrepancy; RMS pooled over the campaign)";
  t.header = {"step",           "effect",        "parameter", "value",   "σ",
              "RMS before (°)", "RMS after (°)", "ΔBIC",      "verdict", "evidence"};
  for (const auto& r : d->rows)
    t.rows.push_back({std::to_string(r.step), r.effect, r.parameter,
                      r.value ? format_number("{:.4g}", *r.value) : "",
                      r.sigma ? format_number("{:.2g}", *r.sigma) : "",
                      format_number("{:.4f}", r.rms_before_rad * kRad2Deg),
                      format_number("{:.4f}", r.rms_after_rad * kRad2Deg),
                      r.score ? format_number("{:.1f}", *r.score) : "", r.verdict, r.message});

  // The steps that changed the model: 'added', or the first of an ambiguous set
  // (the workflow carries one of look-alikes forward). Step order.
  std::map<int, const store::DiscrepancyRow*> step_rows;
  for (const auto& r : d->rows) {
    if (r.verdict != "added" && r.verdict != "ambiguous") continue;
    auto& slot = step_rows[r.step];
    if (!slot || (slot->verdict != "added" && r.verdict == "added")) slot = &r;
  }
  // The base model's per-run RMS: the 'before' of the first step's rows.
  std::vector<std::string> run_ids;
  std::map<std::string, std::vector<double>> rms_deg;  // run → base, after step 1, …
  const int first_step = d->rows.front().step;
  for (const auto& r : d->rows)
    if (r.step == first_step && !r.runs.empty()) {
      for (const auto& g : r.runs) {
        run_ids.push_back(g.run_id);
        rms_deg[g.run_id] = {g.rms_before_rad * kRad2Deg};
      }
      break;
    }
  if (run_ids.empty()) {
    fig.tables.push_back(std::move(t));
    return missing(fig, "The diagnosis stored no per-run residuals (table discrepancy_run).");
  }
  std::vector<std::string> series = {"base model"};
  std::string added;
  for (const auto& [step, row] : step_rows) {
    added += " + " + row->effect;
    series.push_back("step " + std::to_string(step) + ": base" + added);
    for (const auto& id : run_ids) {
      double v = NAN;
      for (const auto& g : row->runs)
        if (g.run_id == id) v = g.rms_after_rad * kRad2Deg;
      rms_deg[id].push_back(v);
    }
  }

  FigureSpec spec;
  spec.stem = "discrepancy_before_after";
  const double n_series = static_cast<double>(series.size());
  const double width = 0.8 / n_series;
  std::string plot = "plot ";
  double lo = INFINITY, hi = 0;
  for (std::size_t s = 0; s < series.size(); ++s) {
    std::vector<double> x, y;
    for (std::size_t i = 0; i < run_ids.size(); ++i) {
      x.push_back(static_cast<double>(i) + (static_cast<double>(s) - (n_series - 1) / 2) * width);
      y.push_back(rms_deg[run_ids[i]][s]);
      if (std::isfinite(y.back()) && y.back() > 0)
        lo = std::min(lo, y.back()), hi = std::max(hi, y.back());
    }
    spec.blocks.push_back(make_block(series[s], {"run_index", "residual_rms_deg"}, {&x, &y}));
    plot += (s ? ", \\\n     " : "") + std::string("DATA index ") + std::to_string(s) +
            " using 1:2 with boxes fill solid 0.85 lc rgb \"" + series_colour(s) + "\" title " +
            gnuplot_string(series[s]);
  }
  if (!(hi > 0)) {
    fig.tables.push_back(std::move(t));
    return missing(fig, "Every stored residual is zero; there is no gap to draw.");
  }
  // The noise floor the final model is judged against (pooled, last step): a
  // residual that ends well above it is what the workflow calls unexplained.
  double floor_deg = NAN;
  int floor_step = -1;
  for (const auto& m : d->metrics)
    if (m.run_id.empty() && m.metric == "noise_rad" && m.value && m.step > floor_step)
      floor_step = m.step, floor_deg = *m.value * kRad2Deg;
  if (std::isfinite(floor_deg) && floor_deg > 0) {
    lo = std::min(lo, floor_deg);
    plot += ", \\\n     " + format_number("{:.6g}", floor_deg) +
            " with lines dt 2 lw 2 lc rgb \"#000000\" title " +
            gnuplot_string("noise floor " + format_number("{:.4f}°", floor_deg));
  }
  std::string xtics = "set xtics (";
  for (std::size_t i = 0; i < run_ids.size(); ++i)
    xtics += (i ? ", " : "") + gnuplot_string(run_ids[i]) + " " + std::to_string(i);
  xtics += ")";
  const std::string head = fmt::format(
      "set title \"Residual RMS per run: the base model and after each added effect\"\n"
      "set logscale y\nset yrange [{:g}:{:g}]\nset boxwidth {:g}\n{}\n"
      "set xrange [-0.6:{:g}]\nset grid ytics mytics\nset key top right box opaque\n"
      "set xlabel \"run\"\nset ylabel \"residual RMS θ (deg)\"\n",
      lo / 2, hi * 3, width * 0.95, xtics, static_cast<double>(run_ids.size()) - 0.4);
  spec.body = head + plot + "\n";

  const double pooled_after_rad = step_rows.empty() ? d->rows.front().rms_before_rad
                                                    : step_rows.rbegin()->second->rms_after_rad;
  std::string caption =
      "Residual RMS of θ per run (log scale) for the base model fitted to every "
      "run and after each effect the workflow added; the final model is " +
      d->final_model + ". Pooled over the campaign: " +
      format_number("{:.4f}°", d->rows.front().rms_before_rad * kRad2Deg) + " before, " +
      format_number("{:.4f}°", pooled_after_rad * kRad2Deg) + " after" +
      (std::isfinite(floor_deg)
           ? "; the dashed line is the noise floor, " + format_number("{:.4f}°", floor_deg) +
                 (d->rows.back().verdict == "unexplained"
                      ? ", which the final model stays well above (unexplained)"
                      : "")
           : std::string()) +
      ". " + d->summary;
  fig.caption = caption;
  fig.tables.push_back(std::move(t));
  return draw(fig, spec, target);
}

}  // namespace windbob::reports
