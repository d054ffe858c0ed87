#include "pipeline/store/stage_runs.h"

namespace windbob::store {

namespace {
constexpr const char* kColumns =
    "stage_run_id, stage, run_id, params_hash, code_version, started_at, finished_at, status, "
    "message, frames_per_s";

StageRun read_row(const Statement& st) {
  StageRun r;
  r.stage_run_id = st.column_int(0);
  r.stage = st.column_text(1);
  r.run_id = st.column_optional_text(2);
  r.params_hash = st.column_text(3);
  r.code_version = st.column_text(4);
  r.started_at = st.column_text(5);
  r.finished_at = st.column_optional_text(6);
  r.status = st.column_text(7);
  r.message = st.column_optional_text(8);
  r.frames_per_s = st.column_optional_double(9);
  return r;
}
}  // namespace

std::int64_t begin_stage_run(const Database& db, const std::string& stage,
                             const std::optional<std::string>& run_id,
                             const std::string& params_hash, const std::string& code_version) {
  Statement st = db.prepare(
      "INSERT INTO stage_run (stage, run_id, params_hash, code_version, started_at, status) "
      "VALUES (?, ?, ?, ?, ?, 'running')");
  st.bind_all(stage, run_id, params_hash, code_version, utc_now_iso8601());
  st.run();
  return db.last_insert_rowid();
}

void finish_stage_run(const Database& db, std::int64_t id, const std::string& status,
                      const std::string& message, std::optional<double> frames_per_s) {
  Statement st = db.prepare(
      "UPDATE stage_run SET finished_at = ?, status = ?, message = ?, frames_per_s = ? "
      "WHERE stage_run_id = ?");
  st.bind_all(utc_now_iso8601(), status, message, frames_per_s, id);
  st.run();
}

std::optional<StageRun> latest_ok_stage_run(const Database& db, const std::string& stage,
                                            const std::optional<std::string>& run_id) {
  Statement st = db.prepare(std::string("SELECT ") + kColumns +
                            " FROM stage_run WHERE stage = ? AND run_id IS ? AND status = 'ok' "
                            "ORDER BY stage_run_id DESC LIMIT 1");
  st.bind_all(stage, run_id);
  if (!st.step()) return std::nullopt;
  return read_row(st);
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
  std::vector<StageRun> out;
  while (st.step()) out.push_back(read_row(st));
  return out;
}

}  // namespace windbob::store
