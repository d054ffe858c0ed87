#include "pipeline/store/table_rebuild.h"

#include <fmt/format.h>

#include <regex>
#include <stdexcept>
#include <vector>

namespace windbob::store {

namespace {

// The one match of `pattern` in `text`; an edit that finds none, or several,
// would change the wrong thing.
std::smatch only_match(const std::string& text, const std::regex& pattern,
                       const std::string& what) {
  auto it = std::sregex_iterator(text.begin(), text.end(), pattern);
  if (it == std::sregex_iterator()) throw std::invalid_argument("no " + what);
  std::smatch found = *it;
  if (++it != std::sregex_iterator()) throw std::invalid_argument("more than one " + what);
  return found;
}

std::string splice(const std::string& text, std::ptrdiff_t at, std::ptrdiff_t length,
                   const std::string& with) {
  return text.substr(0, at) + with + text.substr(at + length);
}

}  // namespace

void rebuild_table(const Database& db, const std::string& table, const TableEdit& edit) {
  // Both reads end before the table is dropped: SQLite refuses to drop a table
  // that an unfinished statement still reads.
  std::string old_sql;
  {
    Statement stored =
        db.query("SELECT sql FROM sqlite_master WHERE type = 'table' AND name = ?", table);
    if (!stored.step()) throw StoreError(db.path() + ": no table '" + table + "' to rebuild");
    old_sql = stored.column_text(0);
  }
  std::vector<std::string> columns;
  {
    Statement info = db.query("SELECT name FROM pragma_table_info(?)", table);
    while (info.step()) columns.push_back(info.column_text(0));
  }

  const std::string rebuilt = table + "_rebuilt";
  std::string new_sql;
  try {
    new_sql = edit(old_sql);
    const std::smatch head =
        only_match(new_sql, std::regex("^CREATE TABLE " + table + "\\b"), "CREATE TABLE head");
    new_sql = splice(new_sql, head.position(0), head.length(0), "CREATE TABLE " + rebuilt);
  } catch (const std::invalid_argument& e) {
    throw StoreError(fmt::format("{}: cannot rebuild table '{}': {} in its definition", db.path(),
                                 table, e.what()));
  }
  const std::string names = fmt::format("{}", fmt::join(columns, ", "));
  db.exec(new_sql);
  db.exec(fmt::format("INSERT INTO {0} ({1}) SELECT {1} FROM {2}", rebuilt, names, table));
  db.exec("DROP TABLE " + table);
  db.exec(fmt::format("ALTER TABLE {} RENAME TO {}", rebuilt, table));
}

TableEdit admit_check_value(std::string column, std::string value) {
  return [column = std::move(column), value = std::move(value)](const std::string& sql) {
    const std::smatch list =
        only_match(sql, std::regex("CHECK \\(" + column + " IN \\(([^)]*)\\)\\)"),
                   "CHECK on " + column);
    return splice(sql, list.position(1) + list.length(1), 0, ", " + value);
  };
}

TableEdit add_key_column(std::string definition, std::string before) {
  return [definition = std::move(definition), before = std::move(before)](const std::string& sql) {
    const std::string name = definition.substr(0, definition.find(' '));
    // Each column stands on a line of its own in windbob's schema files.
    const std::smatch column =
        only_match(sql, std::regex("\n([ \t]*)" + before + "[ \t][^\n]*"), "column " + before);
    std::string out = column.str(0);
    const std::string indent = column.str(1);
    std::smatch inline_key;
    const bool key_on_column = std::regex_search(out, inline_key, std::regex("\\bPRIMARY KEY\\b"));
    if (key_on_column) out = splice(out, inline_key.position(0), inline_key.length(0), "NOT NULL");
    out = "\n" + indent + definition + "," + out;
    std::string edited = splice(sql, column.position(0), column.length(0), out);
    if (key_on_column) {
      // The table's own closing parenthesis: the last one before any table option.
      const std::size_t close = edited.rfind(')');
      edited = splice(edited, static_cast<std::ptrdiff_t>(close), 0,
                      fmt::format(",\n{}PRIMARY KEY ({}, {})\n", indent, name, before));
      return edited;
    }
    const std::smatch key =
        only_match(edited, std::regex("PRIMARY KEY \\(([^)]*)\\)"), "PRIMARY KEY");
    const std::string list = key.str(1);
    const std::smatch in_key =
        only_match(list, std::regex("\\b" + before + "\\b"), before + " in the key");
    return splice(edited, key.position(1) + in_key.position(0), 0, name + ", ");
  };
}

}  // namespace windbob::store
