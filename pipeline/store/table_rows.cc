#include "pipeline/store/table_rows.h"

namespace windbob::store {

namespace {

std::string insert_sql(std::string_view verb, std::string_view table, std::string_view columns) {
  std::string sql(verb);
  sql.append(" INTO ").append(table).append(" (").append(columns).append(") VALUES (?");
  for (char c : columns)
    if (c == ',') sql.append(", ?");
  return sql.append(")");
}

}  // namespace

Statement prepare_insert(const Database& db, std::string_view table, std::string_view columns) {
  return db.prepare(insert_sql("INSERT", table, columns));
}

Statement prepare_insert_or_replace(const Database& db, std::string_view table,
                                    std::string_view columns) {
  return db.prepare(insert_sql("INSERT OR REPLACE", table, columns));
}

Statement select_run_rows(const Database& db, std::string_view table, std::string_view columns,
                          const std::string& run_id, std::string_view order_by) {
  std::string sql = "SELECT ";
  sql.append(columns).append(" FROM ").append(table).append(" WHERE run_id = ?");
  if (!order_by.empty()) sql.append(" ").append(order_by);
  return db.query(sql, run_id);
}

void delete_run_rows(const Database& db, std::string_view table, const std::string& run_id) {
  db.run(std::string("DELETE FROM ").append(table).append(" WHERE run_id = ?"), run_id);
}

}  // namespace windbob::store
