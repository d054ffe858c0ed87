#include "pipeline/store/stage_runs.h"

namespace windbob::store {

namespace {
constexpr const char* kColumns =
    "stage_run_id, stage, run_id, params_hash, code_version, started_at, finished_at, status, "
    "message, frames_per_s";

void read_row(const Statement& st, StageRun& r) {
  st.read_all(r.stage_run_id, r.stage, r.run_id, r.params_hash, r.code_version, r.started_at,
              r.finished_at, r.status, r.message, r.frames_per_s);
}
}  // namespace

std::int64_t begin_stage_run(const Database& db, const std::string& stage,
                             const std::optional<std::string>& run_id,
                             const std::string& params_hash, const std::string& code_version) {
  db.run(
      "INSERT INTO stage_run (stage, run_id, params_hash, code_version, started_at, status) "
      "VALUES (?, ?, ?, ?, ?, 'running')",
      stage, run_id, params_hash, code_version, utc_now_iso8601());
  return db.last_insert_rowid();
}

void finish_stage_run(const Database& db, std::int64_t id, const std::string& status,
                      const std::string& message, std::optional<double> frames_per_s) {
  db.run(
      "UPDATE stage_run SET finished_at = ?, status = ?, message = ?, frames_per_s = ? "
      "WHERE stage_run_id = ?",
      utc_now_iso8601(), status, message, frames_per_s, id);
}

std::optional<StageRun> latest_ok_stage_run(const Database& db, const std::string& stage,
                                            const std::optional<std::string>& run_id) {
  Statement st = db.query(std::string("SELECT ") + kColumns +
                              " FROM stage_run WHERE stage = ? AND run_id IS ? AND status = 'ok' "
                              "ORDER BY stage_run_id DESC LIMIT 1",
                          stage, run_id);
  return st.next_row<StageRun>([&](StageRun& r) { read_row(st, r); });
}

bool stage_is_fresh(const Database& db, const std::string& stage,
                    const std::optional<std::string>& run_id, const std::string& params_hash,
                    const std::string& code_version) {
  const auto last = latest_ok_stage_run(db, stage, run_id);
  return last && last->params_hash == params_hash && last->code_version == code_version;
}

std::vector<StageRun> list_stage_runs(const Database& db) {
  Statement st =
      db.prepare(std::string("SELECT ") + kColumns + " FROM stage_run ORDER BY stage_run_id");
  return st.all_rows<StageRun>([&](StageRun& r) { read_row(st, r); });
}

}  // namespace windbob::store
