#pragma once
// The SQL the typed calls share: inserts that list each column once, and the
// rows of one run (most tables are keyed by run_id). For pipeline/store only.

#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include "pipeline/store/database.h"

namespace windbob::store {

// Prepares "INSERT INTO table (columns) VALUES (?, …)", one ? per column.
Statement prepare_insert(const Database& db, std::string_view table, std::string_view columns);
// The same as INSERT OR REPLACE, for tables with one row per key.
Statement prepare_insert_or_replace(const Database& db, std::string_view table,
                                    std::string_view columns);

// Inserts one row, the values in the order of `columns`.
template <typename... Values>
void insert_row(const Database& db, std::string_view table, std::string_view columns,
                const Values&... values) {
  prepare_insert(db, table, columns).bind_all(values...).run();
}
// Inserts or replaces one row, the values in the order of `columns`.
template <typename... Values>
void insert_or_replace_row(const Database& db, std::string_view table, std::string_view columns,
                           const Values&... values) {
  prepare_insert_or_replace(db, table, columns).bind_all(values...).run();
}

// NaN (e.g. a sigma that could not be computed) is stored as NULL.
inline std::optional<double> finite_or_null(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? v : std::nullopt;
}

// Prepares "SELECT columns FROM table WHERE run_id = ? order_by" bound to run_id.
Statement select_run_rows(const Database& db, std::string_view table, std::string_view columns,
                          const std::string& run_id, std::string_view order_by = "");
void delete_run_rows(const Database& db, std::string_view table, const std::string& run_id);

}  // namespace windbob::store
