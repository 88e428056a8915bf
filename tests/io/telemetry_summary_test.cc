// SummarizeTelemetry on tests/data/good_telemetry (4 Hz attitude in windows of +-2 s
// around the exposures, 1 Hz ephemeris) and on edits of it: gaps, exposures outside a
// stream, speed from positions when the velocities are absent.
#include "io/telemetry_summary.h"

#include <gtest/gtest.h>

#include <string>

#include "ba/model/units.h"
#include "io/image_set_io.h"
#include "tests/io/test_dirs.h"

namespace boresight::io {
namespace {

ImageSet ReadGoodTelemetry() {
  ImageSet set;
  std::string error;
  EXPECT_TRUE(ReadImageSet(testing::DataDir() + "/good_telemetry", &set, &error))
      << error;
  return set;
}

TEST(TelemetrySummaryTest, DescribesTheGoodStreams) {
  const TelemetrySummary s = SummarizeTelemetry(ReadGoodTelemetry());
  EXPECT_EQ(s.num_exposures, 4);
  // I1 and I4 are CAM1's, 12 ms late.
  EXPECT_EQ(s.first_exposure_utc, "2026-06-21T10:15:03.262000Z");
  EXPECT_EQ(s.last_exposure_utc, "2026-06-21T10:15:24.262000Z");
  EXPECT_NEAR(s.exposure_span_s, 21.0, 1e-6);  // time arithmetic through two-part JDs

  EXPECT_EQ(s.attitude_frame, AttitudeFrame::kEarthFixed);
  EXPECT_EQ(s.attitude.num_samples, 68);
  EXPECT_NEAR(s.attitude.median_interval_s, 0.25, 1e-6);
  EXPECT_NEAR(s.attitude.largest_interval_s, 3.0, 1e-6);  // between the windows
  EXPECT_EQ(s.attitude.num_long_intervals, 3);
  EXPECT_EQ(s.attitude.first_t_utc, "2026-06-21T10:15:01.250000Z");
  EXPECT_EQ(s.attitude.last_t_utc, "2026-06-21T10:15:26.250000Z");
  EXPECT_EQ(s.attitude.num_exposures_outside, 0);
  // Inside a window the fixture turns at the orbital rate 7500 m/s / 7048137 m.
  EXPECT_NEAR(s.min_rate_rad_s, 7500.0 / 7048137.0, 1e-9);
  EXPECT_GT(s.max_rate_rad_s, 10 * s.min_rate_rad_s);  // across the 3 s gaps

  EXPECT_EQ(s.ephemeris.num_samples, 31);
  EXPECT_NEAR(s.ephemeris.median_interval_s, 1.0, 1e-6);
  EXPECT_EQ(s.ephemeris.num_long_intervals, 0);
  EXPECT_TRUE(s.speed_from_velocity);
  EXPECT_NEAR(s.min_speed_mps, 7500.0, 1e-9);
  EXPECT_NEAR(s.max_speed_mps, 7500.0, 1e-9);
  ASSERT_TRUE(s.noise.has_value());
  EXPECT_EQ(s.noise->gm_tau_s, 300.0);
}

TEST(TelemetrySummaryTest, CountsExposuresOutsideAStream) {
  ImageSet set = ReadGoodTelemetry();
  auto& attitude = set.telemetry->attitude.samples;
  attitude.erase(attitude.begin(), attitude.begin() + 17);  // I1's window
  auto& ephemeris = set.telemetry->ephemeris.samples;
  ephemeris.erase(ephemeris.end() - 5, ephemeris.end());  // ends at 10:15:24 < I4 + 12 ms
  const TelemetrySummary s = SummarizeTelemetry(set);
  EXPECT_EQ(s.attitude.num_exposures_outside, 1);
  EXPECT_EQ(s.ephemeris.num_exposures_outside, 1);
  EXPECT_EQ(s.attitude.num_long_intervals, 2);
}

TEST(TelemetrySummaryTest, SpeedFromPositionsWithoutVelocities) {
  ImageSet set = ReadGoodTelemetry();
  set.telemetry->ephemeris.has_velocity = false;
  const TelemetrySummary s = SummarizeTelemetry(set);
  EXPECT_FALSE(s.speed_from_velocity);
  // A 1 s chord of the circle: 7500 m/s * sinc(omega / 2), about 0.4 mm/s short.
  EXPECT_NEAR(s.min_speed_mps, 7500.0, 2e-3);
  EXPECT_LT(s.max_speed_mps, 7500.0);
}

}  // namespace
}  // namespace boresight::io
