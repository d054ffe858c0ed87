#include "pipeline/store/discrepancy.h"

#include "pipeline/store/table_rows.h"

namespace windbob::store {

void replace_diagnosis(const Database& db, const DiagnosisRecord& d) {
  db.exec(
      "DELETE FROM discrepancy; DELETE FROM discrepancy_run; DELETE FROM discrepancy_metric; "
      "DELETE FROM discrepancy_info;");
  db.run(
      "INSERT INTO discrepancy_info (diagnosis_id, created_at, stage_run_id, base_fit_id, "
      "final_fit_id, final_model, summary, elapsed_s) VALUES (1, ?, ?, ?, ?, ?, ?, ?)",
      utc_now_iso8601(), d.stage_run_id, d.base_fit_id, d.final_fit_id, d.final_model, d.summary,
      finite_or_null(d.elapsed_s));
  Statement row = prepare_insert(
      db, "discrepancy",
      "step, effect, parameter, value, sigma, rms_before_rad, rms_after_rad, score, verdict, "
      "explained, heldout_rms_before_rad, heldout_rms_after_rad, message");
  Statement gap =
      prepare_insert(db, "discrepancy_run", "step, effect, run_id, rms_before_rad, rms_after_rad");
  for (const DiscrepancyRow& r : d.rows) {
    row.bind_all(r.step, r.effect, r.parameter, finite_or_null(r.value), finite_or_null(r.sigma),
                 r.rms_before_rad, r.rms_after_rad, finite_or_null(r.score), r.verdict,
                 finite_or_null(r.explained), finite_or_null(r.heldout_rms_before_rad),
                 finite_or_null(r.heldout_rms_after_rad), r.message)
        .run();
    for (const DiscrepancyRunGap& g : r.runs)
      gap.bind_all(r.step, r.effect, g.run_id, g.rms_before_rad, g.rms_after_rad).run();
  }
  Statement metric = prepare_insert(db, "discrepancy_metric", "step, run_id, metric, value");
  for (const DiscrepancyMetric& m : d.metrics)
    metric.bind_all(m.step, m.run_id, m.metric, finite_or_null(m.value)).run();
}

std::optional<DiagnosisRecord> get_diagnosis(const Database& db) {
  Statement info = db.prepare(
      "SELECT created_at, stage_run_id, base_fit_id, final_fit_id, final_model, summary, elapsed_s "
      "FROM discrepancy_info WHERE diagnosis_id = 1");
  std::optional<DiagnosisRecord> out = info.next_row<DiagnosisRecord>([&](DiagnosisRecord& d) {
    info.read_all(d.created_at, d.stage_run_id, d.base_fit_id, d.final_fit_id, d.final_model,
                  d.summary, d.elapsed_s);
  });
  if (!out) return std::nullopt;
  Statement rows = db.prepare(
      "SELECT step, effect, parameter, value, sigma, rms_before_rad, rms_after_rad, score, "
      "verdict, "
      "explained, heldout_rms_before_rad, heldout_rms_after_rad, message FROM discrepancy "
      "ORDER BY step, rowid");
  Statement gaps = db.prepare(
      "SELECT run_id, rms_before_rad, rms_after_rad FROM discrepancy_run WHERE step = ? AND "
      "effect = ? ORDER BY rowid");
  // A NULL parameter (the 'none' rows) reads as "".
  out->rows = rows.all_rows<DiscrepancyRow>([&](DiscrepancyRow& r) {
    rows.read_all(r.step, r.effect, r.parameter, r.value, r.sigma, r.rms_before_rad,
                  r.rms_after_rad, r.score, r.verdict, r.explained, r.heldout_rms_before_rad,
                  r.heldout_rms_after_rad, r.message);
    gaps.reset();
    gaps.bind_all(r.step, r.effect);
    r.runs = gaps.all_rows<DiscrepancyRunGap>(
        [&](DiscrepancyRunGap& g) { gaps.read_all(g.run_id, g.rms_before_rad, g.rms_after_rad); });
  });
  Statement metrics =
      db.prepare("SELECT step, run_id, metric, value FROM discrepancy_metric ORDER BY step, rowid");
  out->metrics = metrics.all_rows<DiscrepancyMetric>(
      [&](DiscrepancyMetric& m) { metrics.read_all(m.step, m.run_id, m.metric, m.value); });
  return out;
}

}  // namespace windbob::store
