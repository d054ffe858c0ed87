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

// One cell of a column-oriented history: NaN for NULL in the numbers.
void append_cell(const Statement& st, int column, std::vector<double>& values) {
  values.push_back(st.is_null(column) ? kNaN : st.column_double(column));
}
void append_cell(const Statement& st, int column, std::vector<std::int64_t>& values) {
  values.push_back(st.column_int(column));
}
void append_cell(const Statement& st, int column, std::vector<std::string>& values) {
  values.push_back(st.column_text(column));
}

// A run's rows of `table` in frame order, `columns` appended to one vector each
// after frame and t_s.
template <typename... Columns>
void read_frame_history(const Database& db, const std::string& table, const std::string& run_id,
                        const std::string& columns, std::vector<std::int64_t>& frame,
                        std::vector<double>& t_s, std::vector<Columns>&... values) {
  Statement st = db.query("SELECT frame, t_s, " + columns + " FROM " + table +
                              " WHERE run_id = ? ORDER BY frame",
                          run_id);
  while (st.step()) {
    int column = 0;
    append_cell(st, column++, frame);
    append_cell(st, column++, t_s);
    (append_cell(st, column++, values), ...);
  }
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
  return st.all_rows<std::string>([&](std::string& name) { st.read_all(name); });
}

bool has_table(const Database& db, const std::string& table) {
  Statement st = db.query(
      "SELECT 1 FROM sqlite_schema WHERE type = 'table' AND name = ? AND name NOT LIKE 'sqlite_%'",
      table);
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
  Statement st = db.query(
      "SELECT (SELECT count(*) FROM detection WHERE run_id = ?1), "
      "(SELECT count(*) FROM kinematics WHERE run_id = ?1 AND theta_rad IS NOT NULL)",
      run_id);
  st.step();
  RunDataCounts counts;
  st.read_all(counts.detections, counts.angles);
  return counts;
}

PixelTrack read_pixel_track(const Database& db, const std::string& run_id) {
  PixelTrack p;
  read_frame_history(db, "detection", run_id, "cx_px, cy_px, radius_px, status", p.frame, p.t_s,
                     p.cx_px, p.cy_px, p.radius_px, p.status);
  return p;
}

AngleTrack read_angle_track(const Database& db, const std::string& run_id) {
  AngleTrack a;
  read_frame_history(db, "kinematics", run_id, "theta_rad, theta_dot_rad_s, theta_ddot_rad_s2",
                     a.frame, a.t_s, a.theta_rad, a.theta_dot_rad_s, a.theta_ddot_rad_s2);
  return a;
}

std::optional<ImageReference> read_image_reference(const Database& db, const std::string& run_id) {
  Statement st = db.query(
      "SELECT rest_x_px, rest_y_px, pivot_x_px, pivot_y_px, pivot_source FROM reference "
      "WHERE run_id = ?",
      run_id);
  return st.next_row<ImageReference>([&](ImageReference& r) {
    st.read_all(r.rest_x_px, r.rest_y_px, r.pivot_x_px, r.pivot_y_px, r.pivot_source);
  });
}

std::optional<FilterDescription> read_filter_description(const Database& db,
                                                         const std::string& run_id) {
  Statement st =
      db.query("SELECT method, cutoff_hz, order_n FROM kinematics_filter WHERE run_id = ?", run_id);
  return st.next_row<FilterDescription>(
      [&](FilterDescription& f) { st.read_all(f.method, f.cutoff_hz, f.order_n); });
}

}  // namespace windbob::store
