#pragma once
// The versioned SQL of schema/NNN_name.sql, embedded at build time (see
// pipeline/store/CMakeLists.txt) so a binary never depends on the source tree.

#include <string>
#include <vector>

namespace windbob::store {

struct SchemaMigration {
  int version;       // NNN of the file name
  std::string name;  // file name
  std::string sql;
};

// In ascending version order.
const std::vector<SchemaMigration>& schema_migrations();

}  // namespace windbob::store
