// CSV exports: quoting, NULL against the empty string, exact reals, and parse
// errors that name the line.

#include "reports/csv_export.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace windbob::reports {
namespace {

TEST(CsvExport, WritesAndParsesBackEveryKindOfCell) {
  store::TableDump t{"x", {"id", "v", "s"}, {}};
  t.rows.push_back({std::int64_t{1}, 0.1, std::string("plain")});
  t.rows.push_back({std::int64_t{-7}, std::monostate{}, std::string("")});
  t.rows.push_back({std::monostate{}, 1.0 / 3.0, std::string("a, \"quoted\"\nline")});
  std::stringstream s;
  write_csv(s, t);
  EXPECT_EQ(s.str().substr(0, 21), "id,v,s\n1,0.1000000000");
  const CsvDocument d = parse_csv(s, "x.csv");
  ASSERT_EQ(d.header, t.columns);
  ASSERT_EQ(d.rows.size(), 3u);
  EXPECT_EQ(std::stoll(d.rows[1][0].text), -7);
  EXPECT_TRUE(d.rows[1][1].is_null());
  EXPECT_FALSE(d.rows[1][2].is_null());  // "" is an empty string, not NULL
  EXPECT_EQ(d.rows[1][2].text, "");
  EXPECT_TRUE(d.rows[2][0].is_null());
  EXPECT_EQ(std::strtod(d.rows[2][1].text.c_str(), nullptr), 1.0 / 3.0);  // exact
  EXPECT_EQ(d.rows[2][2].text, "a, \"quoted\"\nline");
}

TEST(CsvExport, MalformedInputNamesTheLine) {
  std::stringstream wrong_count("a,b\n1,2\n3\n");
  try {
    parse_csv(wrong_count, "t.csv");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv: line 3: 1 fields, the header has 2"),
              std::string::npos)
        << e.what();
  }
  std::stringstream open_quote("a\n\"x\n");
  EXPECT_THROW(parse_csv(open_quote, "t.csv"), std::invalid_argument);
}

TEST(CsvExport, DisplayTextIsShortForReals) {
  EXPECT_EQ(display_text(store::Cell{1.0 / 3.0}), "0.333333");
  EXPECT_EQ(display_text(store::Cell{std::string("a,b")}), "a,b");
  EXPECT_EQ(display_text(store::Cell{}), "");
}

}  // namespace
}  // namespace windbob::reports
