// Clock-time parsing against hand-computed values.

#include "pipeline/anemometer/clock_time.h"

#include <gtest/gtest.h>

namespace windbob::anemometer {
namespace {

TEST(ClockTime, ParsesTimesOfDayAndDates) {
  const auto a = parse_clock_time("07:15:03.125");
  ASSERT_TRUE(a);
  EXPECT_FALSE(a->day);
  EXPECT_DOUBLE_EQ(a->seconds_of_day, 7 * 3600 + 15 * 60 + 3.125);
  const auto b = parse_clock_time("2026-12-12T07:15:03Z");
  ASSERT_TRUE(b && b->day);
  EXPECT_EQ(*b->day, 20799);  // 2026-12-12 is day 20799 of the Unix epoch
  EXPECT_EQ(*parse_clock_time("1970-01-01 00:00:00")->day, 0);
  EXPECT_EQ(*parse_clock_time("2000-03-01T00:00:00")->day, 11017);
  for (const char* bad :
       {"7:15:03", "25:00:00", "12:60:00", "12:00:00.", "2026-13-01T00:00:00", "12:00", "noon", ""})
    EXPECT_FALSE(parse_clock_time(bad)) << bad;
}

TEST(ClockTime, DifferencesAcrossMidnightAndDays) {
  EXPECT_DOUBLE_EQ(seconds_between(*parse_clock_time("23:59:50"), *parse_clock_time("00:00:10")),
                   20);
  EXPECT_DOUBLE_EQ(seconds_between(*parse_clock_time("00:00:10"), *parse_clock_time("23:59:50")),
                   -20);
  EXPECT_DOUBLE_EQ(seconds_between(*parse_clock_time("2026-12-10T12:00:00"),
                                   *parse_clock_time("2026-12-12T12:00:01")),
                   2 * 86400 + 1);
}

}  // namespace
}  // namespace windbob::anemometer
