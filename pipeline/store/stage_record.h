#pragma once
// The bookkeeping around every stage's work (table stage_run, stage_runs.h):
// whether it is fresh, the run recorded as begun, its results committed
// together with its 'ok', or 'failed' with the error when the work throws.

#include <cstdint>
#include <exception>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "pipeline/core/version.h"
#include "pipeline/store/database.h"
#include "pipeline/store/stage_runs.h"

namespace windbob::store {

// One execution of a stage: which stage, for which run, on which inputs.
struct StageKey {
  std::string stage;
  std::optional<std::string> run_id;  // empty for campaign-wide stages
  std::string params_hash;
};

// The newest successful run of the stage had the same inputs and code version.
inline bool is_fresh(const Database& db, const StageKey& key) {
  return stage_is_fresh(db, key.stage, key.run_id, key.params_hash, code_version());
}

// Each run's newest successful `upstream` stage run as inputs[field][run_id]
// (-1 when none; no field without runs). False when a run has none: its input
// cannot be traced, so the stage is never fresh.
template <class Runs>
bool trace_upstream(const Database& db, const std::string& upstream, const Runs& runs,
                    nlohmann::json& inputs, const std::string& field) {
  bool traceable = true;
  for (const auto& r : runs) {
    const auto up = latest_ok_stage_run(db, upstream, r.run_id);
    traceable = traceable && up.has_value();
    inputs[field][r.run_id] = up ? up->stage_run_id : -1;
  }
  return traceable;
}

// What a successful run records beside its results.
struct StageDone {
  std::string message;
  std::optional<double> frames_per_s;
};

// A stage run begun in the store.
class StageRecord {
 public:
  // Records the start (status 'running').
  StageRecord(const Database& db, const StageKey& key)
      : db_(db),
        stage_run_id_(begin_stage_run(db, key.stage, key.run_id, key.params_hash, code_version())) {
  }

  // For the result rows that name the run that wrote them.
  std::int64_t id() const { return stage_run_id_; }

  // work(*this), which commits its results with commit(). When work throws,
  // the run is recorded 'failed' with the error and the exception goes on.
  template <class Work>
  auto run(Work&& work) const {
    try {
      return work(*this);
    } catch (const std::exception& e) {
      finish_stage_run(db_, stage_run_id_, "failed", e.what());
      throw;
    }
  }

  // write() stores the results and returns what the run records; results and
  // 'ok' commit in one transaction, so a failure leaves the previous results.
  template <class Write>
  void commit(Write&& write) const {
    Transaction tx(db_);
    const StageDone done = write();
    finish_stage_run(db_, stage_run_id_, "ok", done.message, done.frames_per_s);
    tx.commit();
  }

 private:
  const Database& db_;
  std::int64_t stage_run_id_;
};

// Begins a run of `key` and returns its work's result (StageRecord::run).
template <class Work>
auto record_stage_run(const Database& db, const StageKey& key, Work&& work) {
  return StageRecord(db, key).run(work);
}

}  // namespace windbob::store
