#include "pipeline/store/summary_budget.h"

namespace windbob::store {

void replace_summary_budget(const Database& db, const std::vector<BudgetRow>& rows,
                            const std::string& model) {
  Statement del = db.prepare("DELETE FROM summary_budget WHERE model = ?");
  del.bind_all(model);
  del.run();
  Statement ins = db.prepare(
      "INSERT INTO summary_budget (run_id, model, method, source, input_sigma, input_unit, "
      "sensitivity, u_m_s) VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
  for (const BudgetRow& r : rows) {
    ins.bind_all(r.run_id, model, r.method, r.source, r.input_sigma, r.input_unit, r.sensitivity,
                 r.u_m_s);
    ins.run();
  }
}

std::vector<BudgetRow> list_summary_budget(const Database& db, const std::string& model) {
  Statement st = db.prepare(
      "SELECT b.run_id, b.method, b.source, b.input_sigma, b.input_unit, b.sensitivity, b.u_m_s "
      "FROM summary_budget b JOIN run r USING (run_id) WHERE b.model = ? "
      "ORDER BY r.throttle_pct, b.run_id, "
      "CASE b.method WHEN 'equilibrium' THEN 0 WHEN 'dynamic' THEN 1 WHEN 'ekf' THEN 2 "
      "WHEN 'ekf_smoothed' THEN 3 ELSE 4 END, "
      "CASE b.source WHEN 'turbulence' THEN 0 WHEN 'tracking' THEN 1 WHEN 'pivot' THEN 2 "
      "WHEN 'drag_coefficient' THEN 3 WHEN 'fitted_other' THEN 4 WHEN 'string_length' THEN 5 "
      "WHEN 'frame_rate' THEN 6 ELSE 7 END");
  st.bind_all(model);
  std::vector<BudgetRow> out;
  while (st.step()) {
    BudgetRow r;
    r.model = model;
    r.run_id = st.column_text(0);
    r.method = st.column_text(1);
    r.source = st.column_text(2);
    r.input_sigma = st.column_optional_double(3);
    r.input_unit = st.column_text(4);
    r.sensitivity = st.column_optional_double(5);
    r.u_m_s = st.column_optional_double(6);
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace windbob::store
