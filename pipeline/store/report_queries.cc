#include "pipeline/store/report_queries.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

namespace windbob::store {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// SQL identifier quoting: "name" with embedded quotes doubled.
std::string quoted(const std::string& name) {
  std::string q = "\"";
  for (char c : name) {
    q += c;
    if (c == '"') q += '"';
  }
  return q + "\"";
}

double optional_or_nan(const Statement& st, int column) {
  return st.is_null(column) ? kNaN : st.column_double(column);
}

struct ColumnInfo {
  std::string name;
  int pk_position = 0;  // 0: not part of the primary key
};

std::vector<ColumnInfo> table_columns(const Database& db, const std::string& table) {
  Statement st = db.prepare("PRAGMA table_info(" + quoted(table) + ")");
  std::vector<ColumnInfo> cols;
  while (st.step()) cols.push_back({st.column_text(1), static_cast<int>(st.column_int(5))});
  return cols;
}

}  // namespace

std::vector<std::string> list_tables(const Database& db) {
  Statement st = db.prepare(
      "SELECT name FROM sqlite_schema WHERE type = 'table' AND name NOT LIKE 'sqlite_%' "
      "ORDER BY name");
  std::vector<std::string> names;
  while (st.step()) names.push_back(st.column_text(0));
  return names;
}

bool has_table(const Database& db, const std::string& table) {
  Statement st = db.prepare(
      "SELECT 1 FROM sqlite_schema WHERE type = 'table' AND name = ? AND name NOT LIKE 'sqlite_%'");
  st.bind_all(table);
  return st.step();
}

TableDump dump_table(const Database& db, const std::string& table) {
  if (!has_table(db, table))
    throw StoreError(db.path() + ": no table '" + table + "' in this store");
  const std::vector<ColumnInfo> cols = table_columns(db, table);
  TableDump dump;
  dump.table = table;
  // typeof() beside each value keeps INTEGER, REAL, TEXT and NULL apart.
  std::string select = "SELECT ";
  for (std::size_t i = 0; i < cols.size(); ++i) {
    dump.columns.push_back(cols[i].name);
    if (i) select += ", ";
    select += "typeof(" + quoted(cols[i].name) + "), " + quoted(cols[i].name);
  }
  std::vector<std::pair<int, std::string>> pk;
  for (const auto& c : cols)
    if (c.pk_position > 0) pk.emplace_back(c.pk_position, c.name);
  std::sort(pk.begin(), pk.end());
  std::string order;
  for (const auto& [pos, name] : pk) order += (order.empty() ? "" : ", ") + quoted(name);
  if (order.empty()) order = "rowid";
  Statement st = db.prepare(select + " FROM " + quoted(table) + " ORDER BY " + order);
  while (st.step()) {
    std::vector<Cell> row;
    row.reserve(cols.size());
    for (int i = 0; i < static_cast<int>(cols.size()); ++i) {
      const std::string type = st.column_text(2 * i);
      const int v = 2 * i + 1;
      if (type == "null")
        row.emplace_back(std::monostate{});
      else if (type == "integer")
        row.emplace_back(st.column_int(v));
      else if (type == "real")
        row.emplace_back(st.column_double(v));
      else
        row.emplace_back(st.column_text(v));
    }
    dump.rows.push_back(std::move(row));
  }
  return dump;
}

void insert_rows(const Database& db, const TableDump& dump) {
  if (!has_table(db, dump.table))
    throw StoreError(db.path() + ": no table '" + dump.table + "' in this store");
  std::string names, marks;
  for (std::size_t i = 0; i < dump.columns.size(); ++i) {
    names += (i ? ", " : "") + quoted(dump.columns[i]);
    marks += i ? ", ?" : "?";
  }
  Statement st =
      db.prepare("INSERT INTO " + quoted(dump.table) + " (" + names + ") VALUES (" + marks + ")");
  for (const auto& row : dump.rows) {
    if (row.size() != dump.columns.size())
      throw StoreError(db.path() + ": table '" + dump.table + "': a row has " +
                       std::to_string(row.size()) + " values for " +
                       std::to_string(dump.columns.size()) + " columns");
    for (std::size_t i = 0; i < row.size(); ++i) {
      const int index = static_cast<int>(i) + 1;
      std::visit(
          [&](const auto& value) {
            using V = std::decay_t<decltype(value)>;
            if constexpr (std::is_same_v<V, std::monostate>)
              st.bind_null(index);
            else
              st.bind(index, value);
          },
          row[i]);
    }
    st.run();
  }
}

RunDataCounts count_run_data(const Database& db, const std::string& run_id) {
  Statement st = db.prepare(
      "SELECT (SELECT count(*) FROM detection WHERE run_id = ?1), "
      "(SELECT count(*) FROM kinematics WHERE run_id = ?1 AND theta_rad IS NOT NULL)");
  st.bind_all(run_id);
  st.step();
  return {st.column_int(0), st.column_int(1)};
}

PixelTrack read_pixel_track(const Database& db, const std::string& run_id) {
  Statement st = db.prepare(
      "SELECT frame, t_s, cx_px, cy_px, radius_px, status FROM detection WHERE run_id = ? "
      "ORDER BY frame");
  st.bind_all(run_id);
  PixelTrack p;
  while (st.step()) {
    p.frame.push_back(st.column_int(0));
    p.t_s.push_back(st.column_double(1));
    p.cx_px.push_back(optional_or_nan(st, 2));
    p.cy_px.push_back(optional_or_nan(st, 3));
    p.radius_px.push_back(optional_or_nan(st, 4));
    p.status.push_back(st.column_text(5));
  }
  return p;
}

AngleTrack read_angle_track(const Database& db, const std::string& run_id) {
  Statement st = db.prepare(
      "SELECT frame, t_s, theta_rad, theta_dot_rad_s, theta_ddot_rad_s2 FROM kinematics "
      "WHERE run_id = ? ORDER BY frame");
  st.bind_all(run_id);
  AngleTrack a;
  while (st.step()) {
    a.frame.push_back(st.column_int(0));
    a.t_s.push_back(st.column_double(1));
    a.theta_rad.push_back(optional_or_nan(st, 2));
    a.theta_dot_rad_s.push_back(optional_or_nan(st, 3));
    a.theta_ddot_rad_s2.push_back(optional_or_nan(st, 4));
  }
  return a;
}

std::optional<ImageReference> read_image_reference(const Database& db, const std::string& run_id) {
  Statement st = db.prepare(
      "SELECT rest_x_px, rest_y_px, pivot_x_px, pivot_y_px, pivot_source FROM reference "
      "WHERE run_id = ?");
  st.bind_all(run_id);
  if (!st.step()) return std::nullopt;
  return ImageReference{st.column_double(0), st.column_double(1), st.column_double(2),
                        st.column_double(3), st.column_text(4)};
}

std::optional<FilterDescription> read_filter_description(const Database& db,
                                                         const std::string& run_id) {
  Statement st =
      db.prepare("SELECT method, cutoff_hz, order_n FROM kinematics_filter WHERE run_id = ?");
  st.bind_all(run_id);
  if (!st.step()) return std::nullopt;
  FilterDescription f;
  f.method = st.column_text(0);
  f.cutoff_hz = st.column_optional_double(1);
  if (!st.is_null(2)) f.order_n = st.column_int(2);
  return f;
}

}  // namespace windbob::store
