// Anemometer logs in every unit and both time forms, and malformed files that
// must be refused with their file and line.

#include "pipeline/anemometer/anemometer_log.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pipeline/core/error.h"

namespace windbob::anemometer {
namespace {

// Speeds that are round numbers in each unit, with their SI values from the
// unit definitions (1 mi = 1609.344 m, 1 ft = 0.3048 m, 1 nmi = 1852 m).
struct UnitCase {
  std::string header;
  double reading, m_s;
};

TEST(AnemometerLog, EveryUnitConvertsToMetresPerSecond) {
  const UnitCase cases[] = {
      {"speed_m_s", 4.35, 4.35},          {"speed_km_h", 36.0, 10.0},
      {"speed_mph", 10.0, 4.4704},        {"speed_ft_min", 1000.0, 5.08},
      {"speed_knots", 10.0, 5.144444444}, {"wind (m/s)", 2.5, 2.5},
      {"Speed [km/h]", 18.0, 5.0},        {"wind_speed_kts", 1.0, 0.514444444},
      {"speed (ft/min)", 500.0, 2.54},    {"WIND_MPH", 1.0, 0.44704}};
  for (const UnitCase& c : cases) {
    const std::string text = "time_s," + c.header + "\n0.0," + std::to_string(c.reading) +
                             "\n0.5," + std::to_string(2 * c.reading) + "\n";
    const AnemometerLog log = parse_anemometer_csv(text, "a.csv", std::nullopt);
    ASSERT_EQ(log.t_s.size(), 2u) << c.header;
    EXPECT_NEAR(log.speed_m_s[0], c.m_s, 1e-6 * c.m_s) << c.header;
    EXPECT_NEAR(log.speed_m_s[1], 2 * c.m_s, 2e-6 * c.m_s) << c.header;
    EXPECT_DOUBLE_EQ(log.t_s[1], 0.5);
    EXPECT_FALSE(log.clock_time);
  }
}

TEST(AnemometerLog, ClockTimesBecomeSecondsFromTheFirstFrame) {
  const std::string text =
      "clock,speed_m_s\n"
      "14:03:58.5,0.0\n"
      "14:04:00,1.0\n"
      "14:04:10.25,4.0\n";
  const AnemometerLog log = parse_anemometer_csv(text, "a.csv", std::string("14:04:00"));
  ASSERT_EQ(log.t_s.size(), 3u);
  EXPECT_DOUBLE_EQ(log.t_s[0], -1.5);  // the meter started before the camera
  EXPECT_DOUBLE_EQ(log.t_s[1], 0.0);
  EXPECT_DOUBLE_EQ(log.t_s[2], 10.25);
  EXPECT_TRUE(log.clock_time);
  // Dates on either side, and a log running past midnight.
  const AnemometerLog dated = parse_anemometer_csv(
      "timestamp,speed_km_h\n2026-12-11T23:59:59,3.6\n2026-12-12 00:00:04,7.2\n", "b.csv",
      std::string("2026-12-11T23:59:58Z"));
  EXPECT_DOUBLE_EQ(dated.t_s[0], 1.0);
  EXPECT_DOUBLE_EQ(dated.t_s[1], 6.0);
  EXPECT_NEAR(dated.speed_m_s[1], 2.0, 1e-12);
  const AnemometerLog midnight = parse_anemometer_csv("clock,speed_m_s\n23:59:59,1\n00:00:04,2\n",
                                                      "c.csv", std::string("23:59:58"));
  EXPECT_DOUBLE_EQ(midnight.t_s[1], 6.0);
}

TEST(AnemometerLog, ReadsTheSyntheticGeneratorsFormats) {
  // datasets/anemometer_log.cc: "time_s" with 2 decimals, or "clock" as ISO
  // local time in whole seconds; speed columns speed_m_s … speed_knots.
  const AnemometerLog a =
      parse_anemometer_csv("time_s,speed_mph\n0.00,0.0\n0.50,9.8\n", "a.csv", {});
  EXPECT_NEAR(a.speed_m_s[1], 9.8 * 0.44704, 1e-12);
  const AnemometerLog b =
      parse_anemometer_csv("clock,speed_ft_min\n2026-03-14T10:00:05,984\n2026-03-14T10:00:05,990\n",
                           "b.csv", std::string("2026-03-14T10:00:00"));
  EXPECT_DOUBLE_EQ(b.t_s[0], 5.0);
  EXPECT_DOUBLE_EQ(b.t_s[1], 5.0);  // repeated whole seconds are fine
  EXPECT_NEAR(b.speed_m_s[0], 984 * 0.00508, 1e-12);
}

TEST(AnemometerLog, SemicolonsDecimalCommasCrlfCommentsAndExtraColumns) {
  const std::string text =
      "\xEF\xBB\xBF# exported by a handheld meter\r\n"
      "time_s;temp_c;speed_m_s\r\n"
      "\r\n"
      "0,0;21,5;3,25\r\n"
      "1,0;21,5;3,5\r\n";
  const AnemometerLog log = parse_anemometer_csv(text, "a.csv", std::nullopt);
  ASSERT_EQ(log.t_s.size(), 2u);
  EXPECT_DOUBLE_EQ(log.speed_m_s[0], 3.25);
  EXPECT_DOUBLE_EQ(log.t_s[1], 1.0);
}

// The InputError thrown by parsing `text`.
InputError error_of(const std::string& text, const std::optional<std::string>& clock = {}) {
  try {
    parse_anemometer_csv(text, "/logs/run40.csv", clock);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError("", "", "");
}

TEST(AnemometerLog, JunkLinesAreReportedWithFileAndLineNeverDropped) {
  const InputError e = error_of(
      "time_s,speed_m_s\n"
      "0.0,3.1\n"
      "0.5,3.2\n"
      "1.0,abc\n"    // line 4
      "1.5\n"        // line 5
      "2.0,3.3,9\n"  // line 6
      "2.5,-1\n"     // line 7
      "0.2,3.0\n");  // line 8: backwards
  EXPECT_EQ(e.file(), "/logs/run40.csv");
  EXPECT_EQ(e.where(), "line 4");
  const std::string msg = e.what();
  EXPECT_NE(msg.find("/logs/run40.csv: line 4: speed 'abc'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("4 more bad line(s): 5 6 7 8"), std::string::npos) << msg;
}

TEST(AnemometerLog, BadHeadersAndMissingClockAreClearErrors) {
  EXPECT_NE(
      std::string(error_of("time_s,speed_furlongs\n0,1\n").what()).find("unknown unit 'furlongs'"),
      std::string::npos);
  EXPECT_NE(std::string(error_of("t,v\n0,1\n").what()).find("needs a time column"),
            std::string::npos);
  EXPECT_NE(std::string(error_of("time_s,speed_m_s,speed_mph\n0,1,2\n").what()).find("two speed"),
            std::string::npos);
  EXPECT_NE(std::string(error_of("clock,speed_m_s\n12:00:00,1\n").what()).find("video_start_clock"),
            std::string::npos);
  EXPECT_NE(std::string(error_of("clock,speed_m_s\n12:00:00,1\n", std::string("noon")).what())
                .find("'noon' is not a clock time"),
            std::string::npos);
  EXPECT_EQ(error_of("clock,speed_m_s\n12:00:61,1\n", std::string("12:00:00")).where(), "line 2");
  EXPECT_NE(std::string(error_of("time_s,speed_m_s\n").what()).find("no readings"),
            std::string::npos);
  EXPECT_NE(std::string(error_of("").what()).find("no header"), std::string::npos);
}

TEST(AnemometerLog, ReadsAFileAndNamesAMissingOne) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("windbob_anemometer_" + std::to_string(::getpid()) + ".csv");
  {
    std::ofstream f(path);
    f << "time_s,speed_km_h\n0,7.2\n1,10.8\n";
  }
  const AnemometerLog log = read_anemometer_log(path.string(), std::nullopt);
  EXPECT_EQ(log.path, path.string());
  EXPECT_EQ(log.unit, "km_h");
  EXPECT_NEAR(log.speed_m_s[1], 3.0, 1e-12);
  std::filesystem::remove(path);
  try {
    read_anemometer_log(path.string(), std::nullopt);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
  }
}

}  // namespace
}  // namespace windbob::anemometer
