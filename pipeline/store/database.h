#pragma once
// The SQLite store every stage reads and writes (docs/architecture.md). This file is the
// connection, prepared statements, transactions and schema migrations; the typed
// calls per concept live beside it (runs.h, stage_runs.h, …). No SQL outside
// pipeline/store.

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace windbob::store {

// A failed SQLite call: names the store file, what was being done and SQLite's
// own message.
class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A prepared statement, finalized on destruction. Bind indices start at 1.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& db_path, std::string_view sql);
  ~Statement();
  Statement(Statement&&) noexcept;
  Statement& operator=(Statement&&) = delete;
  Statement(const Statement&) = delete;

  Statement& bind(int index, double value);
  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
  Statement& bind(int index, const std::string& value);
  Statement& bind(int index, const char* value) { return bind(index, std::string(value)); }
  Statement& bind_null(int index);
  template <typename T>
  Statement& bind(int index, const std::optional<T>& value) {
    return value ? bind(index, *value) : bind_null(index);
  }
  // Binds every argument in order from index 1.
  template <typename... Args>
  Statement& bind_all(const Args&... args) {
    int i = 0;
    (bind(++i, args), ...);
    return *this;
  }

  // Advances; true while a row is available.
  bool step();
  // Runs a statement that returns no rows, then resets it for reuse.
  void run();
  // Ready for new bindings (keeps none of the old).
  void reset();

  bool is_null(int column) const;
  double column_double(int column) const;
  std::int64_t column_int(int column) const;
  std::string column_text(int column) const;
  std::optional<double> column_optional_double(int column) const;
  std::optional<std::string> column_optional_text(int column) const;

  // Reads one column of the current row into `value`; NULL reads as nullopt
  // into an optional (and as 0 or "" into anything else).
  void read(int column, double& value) const { value = column_double(column); }
  void read(int column, std::int64_t& value) const { value = column_int(column); }
  void read(int column, int& value) const { value = static_cast<int>(column_int(column)); }
  void read(int column, bool& value) const { value = column_int(column) != 0; }
  void read(int column, std::string& value) const { value = column_text(column); }
  template <typename T>
  void read(int column, std::optional<T>& value) const {
    if (is_null(column)) {
      value.reset();
      return;
    }
    T present{};
    read(column, present);
    value = std::move(present);
  }
  // Reads columns 0..n-1 of the current row into the arguments, in order: the
  // counterpart of bind_all.
  template <typename... Values>
  void read_all(Values&... values) const {
    int i = 0;
    (read(i++, values), ...);
  }

  // Every remaining row, each a default Row filled by read_row(row).
  template <typename Row, typename ReadRow>
  std::vector<Row> all_rows(ReadRow read_row) {
    std::vector<Row> rows;
    while (step()) {
      Row row{};
      read_row(row);
      rows.push_back(std::move(row));
    }
    return rows;
  }
  // The next row filled by read_row(row), or nullopt when there is none.
  template <typename Row, typename ReadRow>
  std::optional<Row> next_row(ReadRow read_row) {
    if (!step()) return std::nullopt;
    Row row{};
    read_row(row);
    return row;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const;
  sqlite3* db_;
  std::string db_path_;
  sqlite3_stmt* stmt_ = nullptr;
};

class Database {
 public:
  // Opens (creating if absent) and migrates to the newest schema. WAL mode, a
  // busy timeout (stages run side by side) and foreign keys on.
  static Database open(const std::string& path);
  // The same, migrating no further than `version`: an older windbob's store,
  // for the tests of what it becomes.
  static Database open_at_version(const std::string& path, int version);
  // Opens an existing store only; a missing file is an error, not a new store.
  static Database open_existing(const std::string& path);
  ~Database();
  Database(Database&&) noexcept;
  Database& operator=(Database&&) noexcept;
  Database(const Database&) = delete;

  Statement prepare(std::string_view sql) const;
  // Prepares `sql` and binds every argument in order from index 1.
  template <typename... Args>
  Statement query(std::string_view sql, const Args&... args) const {
    Statement st = prepare(sql);
    st.bind_all(args...);
    return st;
  }
  // Runs one statement that returns no rows (an insert, update or delete).
  template <typename... Args>
  void run(std::string_view sql, const Args&... args) const {
    query(sql, args...).run();
  }
  void exec(std::string_view sql) const;  // statements without results
  std::int64_t last_insert_rowid() const;
  int schema_version() const;
  // SQLite's PRAGMA integrity_check: "ok", or its first complaint.
  std::string integrity_check() const;
  const std::string& path() const { return path_; }
  sqlite3* handle() const { return db_; }

  // The newest schema version this build knows.
  static int latest_schema_version();

 private:
  Database(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
  void migrate(int up_to);
  sqlite3* db_ = nullptr;
  std::string path_;
};

// BEGIN IMMEDIATE … COMMIT; rolls back if destroyed before commit(), so a stage
// that throws halfway leaves the previous complete state.
class Transaction {
 public:
  explicit Transaction(const Database& db);
  ~Transaction();
  void commit();
  Transaction(const Transaction&) = delete;

 private:
  const Database& db_;
  bool open_ = true;
};

// UTC time as ISO 8601 with milliseconds, e.g. 2026-12-12T07:15:03.123Z.
std::string utc_now_iso8601();

}  // namespace windbob::store
