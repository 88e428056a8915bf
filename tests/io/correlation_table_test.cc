// The correlation table against a covariance computed by hand:
//   C = [[4, 2, 0], [2, 9, -3], [0, -3, 1]] (t1 in rad^2 scaled below, t2, df)
//   rho_12 = 2 / (2 x 3) = 1/3, rho_23 = -3 / (3 x 1) = -1, rho_13 = 0.
#include "io/correlation_table.h"

#include <gtest/gtest.h>

#include "ba/model/units.h"

namespace boresight::io {
namespace {

TEST(CorrelationTableTest, CorrelationsAndSdsByHand) {
  Eigen::Matrix3d c;
  c << 4, 2, 0, 2, 9, -3, 0, -3, 1;
  const Eigen::MatrixXd rho = CorrelationOf(c);
  EXPECT_NEAR(rho(0, 1), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(rho(1, 0), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(rho(1, 2), -1.0, 1e-15);
  EXPECT_EQ(rho(0, 2), 0.0);
  EXPECT_EQ(rho(2, 2), 1.0);
  // A zero variance (a held parameter) correlates with nothing.
  Eigen::Matrix2d held;
  held << 0, 0, 0, 4;
  EXPECT_EQ(CorrelationOf(held)(0, 1), 0.0);
  EXPECT_EQ(CorrelationOf(held)(1, 0), 0.0);

  ImageSet set;
  set.cameras.emplace_back();
  set.cameras[0].id = "CAM1";
  CalibrationResult r;
  r.cameras.emplace_back();
  r.cameras[0].camera = 0;
  const double arcsec2 = kArcsecToRad * kArcsecToRad;
  Eigen::Matrix3d in_units = c;
  in_units.topLeftCorner<2, 2>() *= arcsec2;  // t1, t2 in rad: sds 2" and 3"
  in_units(0, 2) *= kArcsecToRad * 1e-6;      // df in units of 1: sd 1e-6 = 1 ppm
  in_units(2, 0) = in_units(0, 2);
  in_units(1, 2) *= kArcsecToRad * 1e-6;
  in_units(2, 1) = in_units(1, 2);
  in_units(2, 2) *= 1e-12;
  r.cameras[0].parameter_covariance = Eigen::MatrixXd(in_units);
  r.cameras[0].parameter_names = {"t1", "t2", "df"};
  const std::string md = ParameterCorrelationMarkdown(set, r);
  EXPECT_NE(md.find("| t1 | 2 arcsec | +1.000 | +0.333 | +0.000 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| t2 | 3 arcsec |  | +1.000 | -1.000 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| df | 1 ppm |  |  | +1.000 |"), std::string::npos) << md;
  // Nothing without a joint covariance.
  r.cameras[0].parameter_covariance.reset();
  EXPECT_EQ(ParameterCorrelationMarkdown(set, r), "");
}

}  // namespace
}  // namespace boresight::io
