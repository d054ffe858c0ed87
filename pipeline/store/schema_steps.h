#pragma once
// The part of a schema migration SQL cannot say: rebuilding a table whose
// primary key or CHECK constraint changes (table_rebuild.h). The migration's
// file in schema/ says what the version changes; these steps run before its
// SQL, in the same transaction.

#include "pipeline/store/database.h"

namespace windbob::store {

void run_schema_steps(const Database& db, int version);

}  // namespace windbob::store
