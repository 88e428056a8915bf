// Summarize() on the good test set, whose values are chosen so every number is known
// (see the comments in tests/data/good/*.csv).
#include "ba/model/summary.h"

#include <gtest/gtest.h>

#include "ba/model/units.h"
#include "io/image_set_io.h"
#include "tests/io/test_dirs.h"

namespace boresight {
namespace {

ImageSet ReadSet(const std::string& overlay) {
  io::testing::ScratchDir scratch("summary");
  const std::string dir = scratch.path() + "/set";
  io::testing::MakeOverlaySet(overlay, dir);
  ImageSet set;
  std::string error;
  EXPECT_TRUE(io::ReadImageSet(dir, &set, &error)) << error;
  return set;
}

TEST(SummaryTest, GoodSet) {
  const ImageSetSummary s = Summarize(ReadSet(""));
  ASSERT_EQ(s.cameras.size(), 2u);
  EXPECT_EQ(s.cameras[1].id, "CAM2");
  EXPECT_EQ(s.cameras[1].focal_m, 0.75);
  EXPECT_EQ(s.cameras[1].pixel_m, 5.5e-6);
  EXPECT_EQ(s.cameras[0].cols, 4096);
  EXPECT_EQ(s.cameras[0].rows, 3072);
  EXPECT_EQ(s.num_images, 4);
  EXPECT_EQ(s.num_earth_fixed_attitude, 4);
  EXPECT_EQ(s.first_t_utc, "2026-06-21T10:15:03.250000Z");
  EXPECT_EQ(s.last_t_utc, "2026-06-21T10:15:24.250000Z");
  EXPECT_NEAR(s.time_span_s, 21.0, 1e-6);  // two-part JD: ~10 us resolution near 2026

  // Off-nadir 2.5, 0, 2.5 (CAM2 is turned about k3 only), 1 deg; 1e-12 rad is the
  // rounding of 17-digit quaternions.
  ASSERT_TRUE(s.off_nadir_error.empty()) << s.off_nadir_error;
  ASSERT_EQ(s.off_nadir_rad.size(), 4u);
  const double expected_deg[] = {2.5, 0.0, 2.5, 1.0};
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(s.off_nadir_rad[i], expected_deg[i] * kDegToRad, 1e-12) << i;
  EXPECT_NEAR(s.off_nadir_min_rad, 0.0, 1e-12);
  EXPECT_NEAR(s.off_nadir_max_rad, 2.5 * kDegToRad, 1e-12);

  EXPECT_EQ(s.num_control, 2);
  EXPECT_EQ(s.num_check, 1);
  EXPECT_EQ(s.num_object, 2);
  EXPECT_EQ(s.num_objects_with_position, 1);
  EXPECT_EQ(s.num_observations, 8);
  EXPECT_EQ(s.observations_per_image.min, 0);
  EXPECT_EQ(s.observations_per_image.median, 2.5);
  EXPECT_EQ(s.observations_per_image.max, 3);
  EXPECT_EQ(s.num_points_in_fewer_than_two_images, 2);
  EXPECT_EQ(s.points_in_fewer_than_two_images, (std::vector<std::string>{"O1", "O2"}));
  EXPECT_TRUE(s.eop_present);
  EXPECT_EQ(s.eop_rows, 3);
  EXPECT_EQ(s.eop_first_date, "2026-06-20");
  EXPECT_TRUE(s.truth_present);
}

TEST(SummaryTest, InertialAttitudesGoThroughEarthOrientation) {
  const ImageSetSummary s = Summarize(ReadSet(io::testing::DataDir() + "/good_inertial"));
  EXPECT_EQ(s.num_inertial_attitude, 4);
  ASSERT_TRUE(s.off_nadir_error.empty()) << s.off_nadir_error;
  ASSERT_EQ(s.off_nadir_rad.size(), 4u);
  for (double a : s.off_nadir_rad) EXPECT_TRUE(a >= 0.0 && a <= kPi) << a;
}

TEST(SummaryTest, ReportsMissingEopAndTruncatesIdLists) {
  ImageSet set = ReadSet("");
  set.eop = EopTable();
  for (int i = 0; i < 15; ++i) {
    Point p;
    p.id = "X";
    p.id += std::to_string(i);  // not "X" + ...: GCC 12 -Wrestrict false positive
    p.role = PointRole::kObject;
    set.points.push_back(p);
  }
  const ImageSetSummary s = Summarize(set);
  EXPECT_FALSE(s.eop_present);
  EXPECT_EQ(s.num_points_in_fewer_than_two_images, 17);
  ASSERT_EQ(s.points_in_fewer_than_two_images.size(), 10u);
  EXPECT_EQ(s.points_in_fewer_than_two_images[2], "X0");
}

TEST(SummaryTest, ImageOutsideTheEopTableLeavesNoAngles) {
  ImageSet set = ReadSet(io::testing::DataDir() + "/good_inertial");
  set.images[0].time = AddSeconds(set.images[0].time, 5 * 86400.0);
  const ImageSetSummary s = Summarize(set);
  EXPECT_TRUE(s.off_nadir_rad.empty());
  EXPECT_NE(s.off_nadir_error.find("image 'I1'"), std::string::npos) << s.off_nadir_error;
}

}  // namespace
}  // namespace boresight
