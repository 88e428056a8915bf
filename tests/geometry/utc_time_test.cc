// ISO 8601 UTC parsing and printing, leap seconds through ERFA.
#include "ba/geometry/utc_time.h"

#include <gtest/gtest.h>

namespace boresight {
namespace {

TEST(UtcTimeTest, ParsesAndPrintsRoundTrip) {
  UtcTime t;
  std::string error;
  ASSERT_TRUE(ParseIsoUtc("2026-06-21T10:15:03.250000Z", &t, &error)) << error;
  EXPECT_EQ(FormatIsoUtc(t, 6), "2026-06-21T10:15:03.250000Z");
  ASSERT_TRUE(ParseIsoUtc("2026-06-21T10:15:03Z", &t, &error)) << error;
  EXPECT_EQ(FormatIsoUtc(t, 3), "2026-06-21T10:15:03.000Z");
}

TEST(UtcTimeTest, CountsTheLeapSecondAtTheEndOf2016) {
  UtcTime before, after, leap;
  std::string error;
  ASSERT_TRUE(ParseIsoUtc("2016-12-31T23:59:59Z", &before, &error));
  ASSERT_TRUE(ParseIsoUtc("2017-01-01T00:00:00Z", &after, &error));
  ASSERT_TRUE(ParseIsoUtc("2016-12-31T23:59:60.5Z", &leap, &error)) << error;
  EXPECT_NEAR(SecondsBetween(before, after), 2.0, 1e-9);
  EXPECT_NEAR(SecondsBetween(before, leap), 1.5, 1e-9);
  EXPECT_EQ(FormatIsoUtc(AddSeconds(before, 1.0), 0), "2016-12-31T23:59:60Z");
}

// docs/flight-data.md: TAI - UTC = 36 s in 2016 and 37 s since 2017-01-01 (IERS
// Bulletin C 52, the last leap second so far); GPS - UTC is 19 s less.
TEST(UtcTimeTest, TaiMinusUtcIsErfasLeapSecondTable) {
  EXPECT_EQ(TaiMinusUtcS(57753.5), 36.0);  // 2016-12-31T12:00
  EXPECT_EQ(TaiMinusUtcS(57754.0), 37.0);  // 2017-01-01T00:00
  EXPECT_EQ(TaiMinusUtcS(61212.0), 37.0);  // 2026-06-21, the examples' epoch
  EXPECT_EQ(TaiMinusUtcS(61212.0) - 19.0, 18.0);
}

TEST(UtcTimeTest, RejectsMalformedTimes) {
  UtcTime t;
  std::string error;
  for (const char* bad :
       {"", "2026-06-21 10:15:03Z", "2026-06-21T10:15:03", "2026-13-01T00:00:00Z",
        "2026-02-30T00:00:00Z", "2026-06-21T24:00:00Z", "2026-06-21T10:61:00Z",
        "2026-06-21T10:15:60Z", "2026-06-21T10:15:03.Z", "2026-06-21T10:15:03.5xZ",
        "26-06-21T10:15:03Z", "2026-06-21T10:15:03+00:00"}) {
    EXPECT_FALSE(ParseIsoUtc(bad, &t, &error)) << bad;
    EXPECT_NE(error.find("expected"), std::string::npos) << bad;
  }
}

}  // namespace
}  // namespace boresight
