#include "pipeline/store/schema_steps.h"

#include "pipeline/store/table_rebuild.h"

namespace windbob::store {

void run_schema_steps(const Database& db, int version) {
  switch (version) {
    case 6:  // a diagnosis can end unexplained
      rebuild_table(db, "discrepancy", admit_check_value("verdict", "'unexplained'"));
      break;
    case 7:  // every estimate, summary and calibration names its model
      for (const char* table : {"estimate", "estimate_info", "summary", "calibration"})
        rebuild_table(db, table, add_key_column("model TEXT NOT NULL DEFAULT 'base'", "method"));
      break;
    case 13:  // a frame the video file has damaged
      rebuild_table(db, "detection", admit_check_value("status", "'corrupt'"));
      break;
    default:
      break;
  }
}

}  // namespace windbob::store
