// Summarize() on the good test set, whose values are chosen so every number is known
// (see the comments in tests/data/good/*.csv).
#include "ba/model/summary.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "ba/geometry/earth_orientation.h"
#include "ba/geometry/utc_time.h"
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

// The off-nadir angles of tests/data/good_inertial, built here from its construction:
// O at (0 N, 0 E), so the geodetic nadir is -x_J exactly; both cameras look along their
// k3 (CAM2 is turned about k3 only), so the look is -C_JI C_IE k3, with C_IE k3 the third
// column of the Hamilton matrix of each file quaternion; C_JI at the image time with the
// EOP of tests/data/good/eop.csv interpolated by hand between 2026-06-21 and -22 (C_JI
// itself is held to the SOFA cookbook in tests/geometry/earth_orientation_test.cc).
std::vector<double> ExpectedInertialOffNadirRad() {
  const double q[4][4] = {
      {0.5107884560572351, 0.488973571022674, 0.488973571022674, 0.5107884560572351},
      {0.5, 0.5, 0.5, 0.5},
      {1, 0, 0, 0},
      {0, 1, 0, 0}};
  std::vector<double> angles;
  for (int k = 0; k < 4; ++k) {
    const double w = q[k][0], x = q[k][1], y = q[k][2], z = q[k][3];
    const Eigen::Vector3d k3_in_i(2 * (x * z + w * y), 2 * (y * z - w * x),
                                  1 - 2 * (x * x + y * y));
    const double f = (10 * 3600 + 15 * 60 + 3.25 + 7 * k) / 86400.0;  // of 2026-06-21
    EarthOrientation eop;
    eop.ut1_utc_s = 0.0119871 + f * (0.0116012 - 0.0119871);
    eop.xp_rad = (0.1551 + f * (0.1570 - 0.1551)) * kArcsecToRad;
    eop.yp_rad = (0.4003 + f * (0.3995 - 0.4003)) * kArcsecToRad;
    UtcTime t;
    std::string error;
    EXPECT_TRUE(ParseIsoUtc("2026-06-21T10:15:03.250000Z", &t, &error)) << error;
    const Eigen::Vector3d look =
        -(CelestialToTerrestrial(AddSeconds(t, 7.0 * k), eop) * k3_in_i);
    const Eigen::Vector3d nadir = -Eigen::Vector3d::UnitX();
    angles.push_back(std::atan2(look.cross(nadir).norm(), look.dot(nadir)));
  }
  return angles;
}

TEST(SummaryTest, InertialAttitudesGoThroughEarthOrientation) {
  const ImageSetSummary s = Summarize(ReadSet(io::testing::DataDir() + "/good_inertial"));
  EXPECT_EQ(s.num_inertial_attitude, 4);
  ASSERT_TRUE(s.off_nadir_error.empty()) << s.off_nadir_error;
  ASSERT_EQ(s.off_nadir_rad.size(), 4u);
  // The same rounded inputs enter both sides, so their rounding cancels and what is left
  // is double rounding (~1e-15 rad). 1e-12 rad is below the finest step the files resolve
  // (UT1-UTC to 0.1 us: 7.3e-12 rad of Earth rotation, seen 1:1 by I1 and I2, which look
  // near the equator; polar motion to 0.1 mas: 4.8e-10 rad, seen through xp by I3 and I4,
  // which look along the celestial pole), so ignoring the EOP or not interpolating them
  // (1.2e-8 rad for I1), a transposed C_JI or the wrong image time fails.
  const std::vector<double> expected = ExpectedInertialOffNadirRad();
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(s.off_nadir_rad[i], expected[i], 1e-12) << i;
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
