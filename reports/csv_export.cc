#include "reports/csv_export.h"
#include "pipeline/store/storage_problem.h"

#include <cmath>
#include <fstream>
#include <istream>
#include <ostream>
#include <stdexcept>

#include <fmt/format.h>

namespace windbob::reports {

namespace {

std::string quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

bool needs_quotes(const std::string& s) {
  return s.empty() || s.find_first_of(",\"\n\r") != std::string::npos || s.front() == ' ' ||
         s.back() == ' ';
}

}  // namespace

std::string csv_cell(const store::Cell& cell) {
  if (std::holds_alternative<std::monostate>(cell)) return "";
  if (const auto* i = std::get_if<std::int64_t>(&cell)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&cell)) {
    if (std::isnan(*d)) return "NaN";
    if (std::isinf(*d)) return *d > 0 ? "Infinity" : "-Infinity";
    return fmt::format("{:.17g}", *d);
  }
  const std::string& s = std::get<std::string>(cell);
  return needs_quotes(s) ? quote(s) : s;
}

std::string display_text(const store::Cell& cell) {
  if (const auto* d = std::get_if<double>(&cell)) {
    return fmt::format("{:.6g}", *d);
  }
  if (const auto* s = std::get_if<std::string>(&cell)) return *s;
  return csv_cell(cell);
}

void write_csv(std::ostream& out, const store::TableDump& table) {
  for (std::size_t i = 0; i < table.columns.size(); ++i) out << (i ? "," : "") << table.columns[i];
  out << '\n';
  for (const auto& row : table.rows) {
    for (std::size_t i = 0; i < row.size(); ++i) out << (i ? "," : "") << csv_cell(row[i]);
    out << '\n';
  }
}

CsvDocument parse_csv(std::istream& in, const std::string& source) {
  CsvDocument doc;
  std::vector<CsvField> record;
  CsvField field;
  bool in_quotes = false, after_quote = false, any = false;
  long line = 1, record_line = 1;
  const auto fail = [&](const std::string& problem) {
    throw std::invalid_argument(source + ": line " + std::to_string(line) + ": " + problem);
  };
  const auto end_record = [&] {
    record.push_back(std::move(field));
    field = {};
    if (doc.header.empty() && doc.rows.empty() && record_line == 1) {
      for (auto& f : record) doc.header.push_back(f.text);
    } else {
      if (record.size() != doc.header.size())
        throw std::invalid_argument(source + ": line " + std::to_string(record_line) + ": " +
                                    std::to_string(record.size()) + " fields, the header has " +
                                    std::to_string(doc.header.size()));
      doc.rows.push_back(std::move(record));
    }
    record.clear();
    any = false;
    after_quote = false;
  };
  char c;
  while (in.get(c)) {
    if (in_quotes) {
      if (c == '"') {
        if (in.peek() == '"') {
          in.get(c);
          field.text += '"';
        } else {
          in_quotes = false;
          after_quote = true;
        }
      } else {
        if (c == '\n') ++line;
        field.text += c;
      }
      continue;
    }
    if (c == ',') {
      record.push_back(std::move(field));
      field = {};
      after_quote = false;
      any = true;
    } else if (c == '\n') {
      end_record();
      ++line;
      record_line = line;
    } else if (c == '"') {
      if (!field.text.empty() || after_quote) fail("a quote inside an unquoted field");
      in_quotes = true;
      field.quoted = true;
      any = true;
    } else if (c != '\r') {
      if (after_quote) fail("text after a closing quote");
      field.text += c;
      any = true;
    }
  }
  if (in_quotes) fail("unterminated quoted field");
  if (any || !field.text.empty() || field.quoted) end_record();
  return doc;
}

std::vector<CsvExport> export_tables(const store::Database& db, const std::filesystem::path& dir) {
  std::vector<CsvExport> out;
  for (const std::string& table : store::list_tables(db)) {
    const store::TableDump dump = store::dump_table(db, table);
    const auto path = dir / (table + ".csv");
    std::ofstream f(path, std::ios::binary);
    if (!f) throw std::runtime_error(path.string() + ": cannot open for writing");
    write_csv(f, dump);
    if (!f.flush())
      throw std::runtime_error(path.string() + ": write failed" +
                               store::storage_problem(path.string()));
    out.push_back({table, path, dump.rows.size()});
  }
  return out;
}

}  // namespace windbob::reports
