// Coverage of an epoch by a stream (before, after, inside, on a sample, in a gap), the
// interval an interpolator uses, the median interval and the checks on sample times.
#include "ba/telemetry/stream_coverage.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

namespace boresight {
namespace {

using Kind = Coverage::Kind;

// 1 Hz with one 7 s gap between 3 and 10.
const std::vector<double> kTimes = {0.0, 1.0, 2.0, 3.0, 10.0, 11.0, 12.0};

TEST(StreamCoverageTest, OutsideTheSpan) {
  EXPECT_EQ(FindCoverage(kTimes, -1e-9, 5.0).kind, Kind::kBefore);
  EXPECT_EQ(FindCoverage(kTimes, -100.0, 5.0).lower, -1);
  EXPECT_EQ(FindCoverage(kTimes, 12.0 + 1e-9, 5.0).kind, Kind::kAfter);
  EXPECT_EQ(FindCoverage(kTimes, std::numeric_limits<double>::quiet_NaN(), 5.0).kind,
            Kind::kBefore);
  EXPECT_EQ(FindCoverage({}, 0.0, 5.0).kind, Kind::kBefore);
}

TEST(StreamCoverageTest, InsideAndOnSamples) {
  const Coverage c = FindCoverage(kTimes, 1.5, 5.0);
  EXPECT_EQ(c.kind, Kind::kInside);
  EXPECT_EQ(c.lower, 1);
  // Exactly on samples, the ends and both edges of the gap included.
  for (int k = 0; k < static_cast<int>(kTimes.size()); ++k) {
    const Coverage on = FindCoverage(kTimes, kTimes[k], 5.0);
    EXPECT_EQ(on.kind, Kind::kInside) << "sample " << k;
    EXPECT_EQ(on.lower, k) << "sample " << k;
  }
  EXPECT_EQ(FindCoverage({4.0}, 4.0, 5.0).kind, Kind::kInside);
}

TEST(StreamCoverageTest, InAGap) {
  const Coverage c = FindCoverage(kTimes, 3.0 + 1e-9, 5.0);
  EXPECT_EQ(c.kind, Kind::kInGap);
  EXPECT_EQ(c.lower, 3);
  EXPECT_DOUBLE_EQ(c.gap_s, 7.0);
  EXPECT_EQ(FindCoverage(kTimes, 9.9, 5.0).kind, Kind::kInGap);
  // "Longer than": an interval of exactly max_gap_s is not a gap.
  EXPECT_EQ(FindCoverage(kTimes, 6.0, 7.0).kind, Kind::kInside);
  EXPECT_EQ(FindCoverage(kTimes, 6.0, 6.999).kind, Kind::kInGap);
}

TEST(StreamCoverageTest, MedianIntervalIgnoresAFewGaps) {
  EXPECT_DOUBLE_EQ(MedianInterval(kTimes), 1.0);           // 6 intervals: 1 1 1 7 1 1
  EXPECT_DOUBLE_EQ(MedianInterval({0.0, 1.0, 3.0}), 1.5);  // even count: mean of middle
  EXPECT_DOUBLE_EQ(MedianInterval({0.0, 0.25, 0.5, 2.5}), 0.25);  // odd count
  EXPECT_DOUBLE_EQ(MedianInterval({0.0, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(MedianInterval({0.0}), 0.0);
}

TEST(StreamCoverageTest, IntervalIndexClampsToTheLastInterval) {
  EXPECT_EQ(IntervalIndex(kTimes, 0.0), 0);
  EXPECT_EQ(IntervalIndex(kTimes, 0.5), 0);
  EXPECT_EQ(IntervalIndex(kTimes, 1.0), 1);
  EXPECT_EQ(IntervalIndex(kTimes, 12.0), 5);  // back: the last interval, not past it
  EXPECT_EQ(IntervalIndex(kTimes, -3.0), 0);
  EXPECT_EQ(IntervalIndex(kTimes, 30.0), 5);
}

TEST(StreamCoverageTest, CheckSampleTimesNamesTheFirstBadSample) {
  std::string error;
  EXPECT_TRUE(CheckSampleTimes(kTimes, &error));
  EXPECT_FALSE(CheckSampleTimes({1.0}, &error));
  EXPECT_NE(error.find("at least 2"), std::string::npos) << error;
  EXPECT_FALSE(CheckSampleTimes({0.0, 1.0, 1.0}, &error));
  EXPECT_NE(error.find("at sample 2"), std::string::npos) << error;
  EXPECT_FALSE(CheckSampleTimes({0.0, std::numeric_limits<double>::infinity()}, &error));
  EXPECT_NE(error.find("finite"), std::string::npos) << error;
}

}  // namespace
}  // namespace boresight
