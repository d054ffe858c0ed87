#pragma once
// SQLite's ALTER TABLE adds, renames and drops columns but cannot change a
// primary key or a CHECK constraint. A migration that must do so rebuilds the
// table, as SQLite's own documentation of ALTER TABLE describes: a new table
// from the stored definition with the change made, the rows copied by column
// name, the old table dropped and the new one renamed. The new definition is
// derived from the one SQLite stored, so each column is written once, in the
// migration that introduced it.

#include <functional>
#include <string>
#include <string_view>

#include "pipeline/store/database.h"

namespace windbob::store {

// Turns a table's stored CREATE TABLE statement into the rebuilt one. An edit
// that does not find what it must change throws StoreError, which rolls the
// migration back.
using TableEdit = std::function<std::string(const std::string& create_sql)>;

// Rebuilds `table` with `edit` applied to its definition, inside the caller's
// transaction. The table must have no indexes or triggers of its own.
void rebuild_table(const Database& db, const std::string& table, const TableEdit& edit);

// A CHECK (column IN (…)) that also admits `value` (an SQL literal, 'quoted').
TableEdit admit_check_value(std::string column, std::string value);

// A new column `definition` placed before column `before`, and in the primary
// key just before `before` too: the key (run_id, method) with a column `model`
// placed before `method` becomes (run_id, model, method). A key written on the
// column itself (`method TEXT PRIMARY KEY`) becomes a table constraint, and the
// column NOT NULL.
TableEdit add_key_column(std::string definition, std::string before);

}  // namespace windbob::store
