#include "pipeline/store/summary_budget.h"

#include "pipeline/store/table_rows.h"

namespace windbob::store {

void replace_summary_budget(const Database& db, const std::vector<BudgetRow>& rows,
                            const std::string& model) {
  db.run("DELETE FROM summary_budget WHERE model = ?", model);
  Statement ins =
      prepare_insert(db, "summary_budget",
                     "run_id, model, method, source, input_sigma, input_unit, sensitivity, u_m_s");
  for (const BudgetRow& r : rows)
    ins.bind_all(r.run_id, model, r.method, r.source, r.input_sigma, r.input_unit, r.sensitivity,
                 r.u_m_s)
        .run();
}

std::vector<BudgetRow> list_summary_budget(const Database& db, const std::string& model) {
  Statement st = db.query(
      "SELECT b.run_id, b.method, b.source, b.input_sigma, b.input_unit, b.sensitivity, b.u_m_s "
      "FROM summary_budget b JOIN run r USING (run_id) WHERE b.model = ? "
      "ORDER BY r.throttle_pct, b.run_id, "
      "CASE b.method WHEN 'equilibrium' THEN 0 WHEN 'dynamic' THEN 1 WHEN 'ekf' THEN 2 "
      "WHEN 'ekf_smoothed' THEN 3 ELSE 4 END, "
      "CASE b.source WHEN 'turbulence' THEN 0 WHEN 'tracking' THEN 1 WHEN 'pivot' THEN 2 "
      "WHEN 'drag_coefficient' THEN 3 WHEN 'fitted_other' THEN 4 WHEN 'string_length' THEN 5 "
      "WHEN 'frame_rate' THEN 6 ELSE 7 END",
      model);
  return st.all_rows<BudgetRow>([&](BudgetRow& r) {
    r.model = model;
    st.read_all(r.run_id, r.method, r.source, r.input_sigma, r.input_unit, r.sensitivity, r.u_m_s);
  });
}

}  // namespace windbob::store
