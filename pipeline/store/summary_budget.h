#pragma once
// Typed access to the uncertainty budget of each summary (schema 010): one row
// per summary and source. Rows are deleted with their summary.

#include <optional>
#include <string>
#include <vector>

#include "pipeline/store/database.h"
#include "pipeline/store/estimates.h"

namespace windbob::store {

struct BudgetRow {
  std::string run_id, method, source;
  std::optional<double> input_sigma;
  std::string input_unit;
  std::optional<double> sensitivity, u_m_s;
  std::string model = kBaseModel;
};

// Replaces one model's budget rows (call after replace_summaries, inside the
// same transaction: every row needs its summary).
void replace_summary_budget(const Database& db, const std::vector<BudgetRow>& rows,
                            const std::string& model = kBaseModel);
// One model's rows, by throttle, run, method and the sources' order of the budget.
std::vector<BudgetRow> list_summary_budget(const Database& db,
                                           const std::string& model = kBaseModel);

}  // namespace windbob::store
