#include "pipeline/store/database.h"

#include <fmt/format.h>
#include <sqlite3.h>

#include <chrono>
#include <ctime>
#include <filesystem>

#include "pipeline/store/schema_sql.h"
#include "pipeline/store/schema_steps.h"
#include "pipeline/store/storage_problem.h"

namespace windbob::store {

namespace {

[[noreturn]] void throw_sqlite(sqlite3* db, const std::string& path, const std::string& what) {
  throw StoreError(path + ": " + what + ": " + (db ? sqlite3_errmsg(db) : "out of memory") +
                   storage_problem(path));
}

void check(int rc, sqlite3* db, const std::string& path, const std::string& what) {
  if (rc != SQLITE_OK && rc != SQLITE_DONE && rc != SQLITE_ROW) throw_sqlite(db, path, what);
}

}  // namespace

// ---- Statement ----

Statement::Statement(sqlite3* db, const std::string& db_path, std::string_view sql)
    : db_(db), db_path_(db_path) {
  const int rc = sqlite3_prepare_v2(db_, sql.data(), static_cast<int>(sql.size()), &stmt_, nullptr);
  if (rc != SQLITE_OK) throw_sqlite(db_, db_path_, "preparing '" + std::string(sql) + "'");
}

Statement::~Statement() {
  if (stmt_) sqlite3_finalize(stmt_);
}

Statement::Statement(Statement&& o) noexcept
    : db_(o.db_), db_path_(std::move(o.db_path_)), stmt_(o.stmt_) {
  o.stmt_ = nullptr;
}

void Statement::fail(const std::string& what) const {
  throw_sqlite(db_, db_path_, what + " in '" + std::string(sqlite3_sql(stmt_)) + "'");
}

Statement& Statement::bind(int i, double v) {
  if (sqlite3_bind_double(stmt_, i, v) != SQLITE_OK) fail("binding parameter " + std::to_string(i));
  return *this;
}
Statement& Statement::bind(int i, std::int64_t v) {
  if (sqlite3_bind_int64(stmt_, i, v) != SQLITE_OK) fail("binding parameter " + std::to_string(i));
  return *this;
}
Statement& Statement::bind(int i, const std::string& v) {
  if (sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT) !=
      SQLITE_OK)
    fail("binding parameter " + std::to_string(i));
  return *this;
}
Statement& Statement::bind_null(int i) {
  if (sqlite3_bind_null(stmt_, i) != SQLITE_OK) fail("binding parameter " + std::to_string(i));
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  fail("executing");
}

void Statement::run() {
  while (step()) {
  }
  reset();
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

bool Statement::is_null(int c) const { return sqlite3_column_type(stmt_, c) == SQLITE_NULL; }
double Statement::column_double(int c) const { return sqlite3_column_double(stmt_, c); }
std::int64_t Statement::column_int(int c) const { return sqlite3_column_int64(stmt_, c); }
std::string Statement::column_text(int c) const {
  const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, c));
  return p ? std::string(p, static_cast<size_t>(sqlite3_column_bytes(stmt_, c))) : std::string();
}
std::optional<double> Statement::column_optional_double(int c) const {
  if (is_null(c)) return std::nullopt;
  return column_double(c);
}
std::optional<std::string> Statement::column_optional_text(int c) const {
  if (is_null(c)) return std::nullopt;
  return column_text(c);
}

// ---- Database ----

Database Database::open(const std::string& path) {
  return open_at_version(path, latest_schema_version());
}

Database Database::open_at_version(const std::string& path, int version) {
  sqlite3* db = nullptr;
  const int rc =
      sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  if (rc != SQLITE_OK) {
    const std::string msg = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    throw StoreError(path + ": cannot open store: " + msg + storage_problem(path));
  }
  Database out(db, path);
  check(sqlite3_busy_timeout(db, 60000), db, path, "setting busy timeout");
  out.exec("PRAGMA journal_mode = WAL");
  out.exec("PRAGMA synchronous = NORMAL");
  out.exec("PRAGMA foreign_keys = ON");
  out.migrate(version);
  return out;
}

Database Database::open_existing(const std::string& path) {
  if (!std::filesystem::exists(path))
    throw StoreError(path + ": no such store (run `windbob run MANIFEST` first)");
  return open(path);
}

Database::~Database() {
  if (db_) sqlite3_close_v2(db_);
}
Database::Database(Database&& o) noexcept : db_(o.db_), path_(std::move(o.path_)) {
  o.db_ = nullptr;
}
Database& Database::operator=(Database&& o) noexcept {
  if (this != &o) {
    if (db_) sqlite3_close_v2(db_);
    db_ = o.db_;
    path_ = std::move(o.path_);
    o.db_ = nullptr;
  }
  return *this;
}

Statement Database::prepare(std::string_view sql) const { return Statement(db_, path_, sql); }

void Database::exec(std::string_view sql) const {
  char* err = nullptr;
  const std::string s(sql);
  if (sqlite3_exec(db_, s.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    throw StoreError(path_ + ": " + msg + " in '" + s.substr(0, 200) + "'" +
                     storage_problem(path_));
  }
}

std::int64_t Database::last_insert_rowid() const { return sqlite3_last_insert_rowid(db_); }

int Database::schema_version() const {
  Statement st = prepare("PRAGMA user_version");
  st.step();
  return static_cast<int>(st.column_int(0));
}

std::string Database::integrity_check() const {
  Statement st = prepare("PRAGMA integrity_check");
  return st.step() ? st.column_text(0) : "no answer";
}

int Database::latest_schema_version() {
  int v = 0;
  for (const SchemaMigration& m : schema_migrations()) v = std::max(v, m.version);
  return v;
}

void Database::migrate(int up_to) {
  const int current = schema_version();
  const int latest = latest_schema_version();
  if (current > latest) {
    throw StoreError(path_ + ": store has schema version " + std::to_string(current) +
                     " but this windbob knows only up to " + std::to_string(latest) +
                     "; it was written by a newer windbob");
  }
  // Each migration and its version bump commit together: a crash mid-way leaves
  // the store at the previous version, and the next open retries.
  for (const SchemaMigration& m : schema_migrations()) {
    if (m.version <= current || m.version > up_to) continue;
    Transaction tx(*this);
    run_schema_steps(*this, m.version);
    exec(m.sql);
    exec("PRAGMA user_version = " + std::to_string(m.version));
    tx.commit();
  }
}

// ---- Transaction ----

Transaction::Transaction(const Database& db) : db_(db) { db_.exec("BEGIN IMMEDIATE"); }

Transaction::~Transaction() {
  if (open_) {
    try {
      db_.exec("ROLLBACK");
    } catch (...) {
      // Nothing sensible to do in a destructor; SQLite rolls back on close anyway.
    }
  }
}

void Transaction::commit() {
  db_.exec("COMMIT");
  open_ = false;
}

std::string utc_now_iso8601() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[40];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return fmt::format("{}.{:03}Z", buf, static_cast<int>(ms));
}

}  // namespace windbob::store
