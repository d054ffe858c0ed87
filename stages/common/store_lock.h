#pragma once
// A stage executable run on its own takes the store's writer lock
// (pipeline/store/store_lock.h) before it opens the store, and waits, saying
// for whom, while `windbob run` or another stage holds it. (Inside `windbob
// run` the stages run in the driver's process, under its lock.)

#include <filesystem>
#include <optional>
#include <string>

#include <spdlog/spdlog.h>

#include "pipeline/store/store_lock.h"

namespace windbob::stages {

// nullopt when there is no store yet (opening it then fails with its own message).
inline std::optional<store::StoreLock> lock_store(const std::string& store_path) {
  std::error_code ec;
  if (!std::filesystem::exists(store_path, ec)) return std::nullopt;
  return store::StoreLock::acquire(store_path, [&](const std::string& holder) {
    spdlog::warn("{}: in use by {}; waiting for it to finish", store_path, holder);
  });
}

}  // namespace windbob::stages
