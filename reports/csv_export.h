#pragma once
// CSV exports of store tables (RFC 4180: comma separated, CRLF-free "\n" lines,
// fields with a comma, quote or line break quoted). NULL is an empty unquoted
// field, the empty string "" quoted, so the two stay apart; reals are written
// with 17 significant digits so that they read back to the same double.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "pipeline/store/report_queries.h"

namespace windbob::reports {

std::string csv_cell(const store::Cell& cell);
// A value for a table on the page: reals at 6 significant digits, NULL as "".
std::string display_text(const store::Cell& cell);
void write_csv(std::ostream& out, const store::TableDump& table);

// One parsed field: its text and whether it was quoted (an unquoted empty field
// is NULL).
struct CsvField {
  std::string text;
  bool quoted = false;
  bool is_null() const { return !quoted && text.empty(); }
};
struct CsvDocument {
  std::vector<std::string> header;
  std::vector<std::vector<CsvField>> rows;
};
// Throws std::invalid_argument naming `source` and the line on malformed input
// (an unterminated quote, a row with the wrong number of fields).
CsvDocument parse_csv(std::istream& in, const std::string& source);

// Every user table of the store as DIR/<table>.csv. Returns the tables written,
// sorted by name.
struct CsvExport {
  std::string table;
  std::filesystem::path path;
  std::size_t n_rows = 0;
};
std::vector<CsvExport> export_tables(const store::Database& db, const std::filesystem::path& dir);

}  // namespace windbob::reports
