#include "pipeline/store/discrepancy.h"

#include <cmath>

namespace windbob::store {

namespace {
// NaN (a sigma that could not be computed) is stored as NULL.
std::optional<double> finite(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? v : std::nullopt;
}
}  // namespace

void replace_diagnosis(const Database& db, const DiagnosisRecord& d) {
  db.exec(
      "DELETE FROM discrepancy; DELETE FROM discrepancy_run; DELETE FROM discrepancy_metric; "
      "DELETE FROM discrepancy_info;");
  Statement info = db.prepare(
      "INSERT INTO discrepancy_info (diagnosis_id, created_at, stage_run_id, base_fit_id, "
      "final_fit_id, final_model, summary, elapsed_s) VALUES (1, ?, ?, ?, ?, ?, ?, ?)");
  info.bind_all(utc_now_iso8601(), d.stage_run_id, d.base_fit_id, d.final_fit_id, d.final_model,
                d.summary, finite(d.elapsed_s));
  info.run();
  Statement row = db.prepare(
      "INSERT INTO discrepancy (step, effect, parameter, value, sigma, rms_before_rad, "
      "rms_after_rad, score, verdict, explained, heldout_rms_before_rad, heldout_rms_after_rad, "
      "message) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  Statement gap = db.prepare(
      "INSERT INTO discrepancy_run (step, effect, run_id, rms_before_rad, rms_after_rad) "
      "VALUES (?, ?, ?, ?, ?)");
  for (const DiscrepancyRow& r : d.rows) {
    row.bind_all(r.step, r.effect, r.parameter, finite(r.value), finite(r.sigma), r.rms_before_rad,
                 r.rms_after_rad, finite(r.score), r.verdict, finite(r.explained),
                 finite(r.heldout_rms_before_rad), finite(r.heldout_rms_after_rad), r.message);
    row.run();
    for (const DiscrepancyRunGap& g : r.runs) {
      gap.bind_all(r.step, r.effect, g.run_id, g.rms_before_rad, g.rms_after_rad);
      gap.run();
    }
  }
  Statement metric = db.prepare(
      "INSERT INTO discrepancy_metric (step, run_id, metric, value) VALUES (?, ?, ?, ?)");
  for (const DiscrepancyMetric& m : d.metrics) {
    metric.bind_all(m.step, m.run_id, m.metric, finite(m.value));
    metric.run();
  }
}

std::optional<DiagnosisRecord> get_diagnosis(const Database& db) {
  Statement info = db.prepare(
      "SELECT created_at, stage_run_id, base_fit_id, final_fit_id, final_model, summary, elapsed_s "
      "FROM discrepancy_info WHERE diagnosis_id = 1");
  if (!info.step()) return std::nullopt;
  DiagnosisRecord d;
  d.created_at = info.column_text(0);
  if (!info.is_null(1)) d.stage_run_id = info.column_int(1);
  if (!info.is_null(2)) d.base_fit_id = info.column_int(2);
  if (!info.is_null(3)) d.final_fit_id = info.column_int(3);
  d.final_model = info.column_text(4);
  d.summary = info.column_text(5);
  d.elapsed_s = info.column_optional_double(6);
  Statement rows = db.prepare(
      "SELECT step, effect, parameter, value, sigma, rms_before_rad, rms_after_rad, score, "
      "verdict, "
      "explained, heldout_rms_before_rad, heldout_rms_after_rad, message FROM discrepancy "
      "ORDER BY step, rowid");
  Statement gaps = db.prepare(
      "SELECT run_id, rms_before_rad, rms_after_rad FROM discrepancy_run WHERE step = ? AND "
      "effect = ? ORDER BY rowid");
  while (rows.step()) {
    DiscrepancyRow r;
    r.step = static_cast<int>(rows.column_int(0));
    r.effect = rows.column_text(1);
    r.parameter = rows.column_optional_text(2).value_or("");
    r.value = rows.column_optional_double(3);
    r.sigma = rows.column_optional_double(4);
    r.rms_before_rad = rows.column_double(5);
    r.rms_after_rad = rows.column_double(6);
    r.score = rows.column_optional_double(7);
    r.verdict = rows.column_text(8);
    r.explained = rows.column_optional_double(9);
    r.heldout_rms_before_rad = rows.column_optional_double(10);
    r.heldout_rms_after_rad = rows.column_optional_double(11);
    r.message = rows.column_text(12);
    gaps.reset();
    gaps.bind_all(r.step, r.effect);
    while (gaps.step())
      r.runs.push_back({gaps.column_text(0), gaps.column_double(1), gaps.column_double(2)});
    d.rows.push_back(std::move(r));
  }
  Statement metrics =
      db.prepare("SELECT step, run_id, metric, value FROM discrepancy_metric ORDER BY step, rowid");
  while (metrics.step())
    d.metrics.push_back({static_cast<int>(metrics.column_int(0)), metrics.column_text(1),
                         metrics.column_text(2), metrics.column_optional_double(3)});
  return d;
}

}  // namespace windbob::store
