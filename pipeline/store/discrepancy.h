#pragma once
// Typed access to the discrepancy workflow's results (schema 005). A diagnosis
// is written whole, replacing the previous one.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/store/database.h"

namespace windbob::store {

struct DiscrepancyRunGap {
  std::string run_id;
  double rms_before_rad = 0, rms_after_rad = 0;
};

struct DiscrepancyRow {
  int step = 0;
  std::string effect;
  std::string parameter;
  std::optional<double> value, sigma;
  double rms_before_rad = 0, rms_after_rad = 0;
  std::optional<double> score;
  std::string verdict;  // added | rejected | ambiguous | none | unexplained
  std::optional<double> explained, heldout_rms_before_rad, heldout_rms_after_rad;
  std::string message;
  std::vector<DiscrepancyRunGap> runs;
};

// Metric name prefix of a look-alike's fitted wind per run at an ambiguous
// step: "wind_m_s@" + the effect.
inline constexpr const char* kLookAlikeWindMetric = "wind_m_s@";

struct DiscrepancyMetric {
  int step = 0;
  std::string run_id;  // "" for campaign-wide numbers
  std::string metric;
  std::optional<double> value;
};

struct DiagnosisRecord {
  std::string created_at;  // set by replace_diagnosis
  std::optional<std::int64_t> stage_run_id, base_fit_id, final_fit_id;
  std::string final_model;
  std::string summary;
  std::optional<double> elapsed_s;
  std::vector<DiscrepancyRow> rows;
  std::vector<DiscrepancyMetric> metrics;
};

// Replaces the stored diagnosis (call inside the stage's transaction).
void replace_diagnosis(const Database& db, const DiagnosisRecord& diagnosis);
std::optional<DiagnosisRecord> get_diagnosis(const Database& db);

}  // namespace windbob::store
