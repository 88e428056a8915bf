// The finite checks of solver results (apps/finite_results.h): the first figure that is
// not finite is named by its owner and quantity, and a finite result passes. No real
// path gives a NaN once the flags are within their ranges, so the results are made here.
#include "apps/finite_results.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace boresight::app {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

ImageSet TwoPointSet() {
  ImageSet set;
  set.cameras.resize(1);
  set.cameras[0].id = "CAM1";
  set.points.resize(2);
  set.points[0].id = "M1";
  set.points[1].id = "O1";
  set.observations.resize(1);
  set.observations[0].image_id = "IMG1";
  set.observations[0].point_id = "O1";
  return set;
}

CalibrationResult FiniteResult() {
  CalibrationResult r;
  r.solver = "ceres";
  CameraCalibration c;
  c.camera = 0;
  c.focal_m = 0.5;
  c.covariance_rad2 = Eigen::Matrix3d::Identity();
  r.cameras.push_back(c);
  r.residuals.push_back({0, 0.1, -0.2, 0.3, false});
  return r;
}

TEST(FiniteResultsTest, FiniteResultPasses) {
  EXPECT_EQ(NonFiniteCalibration(TwoPointSet(), FiniteResult()), "");
}

TEST(FiniteResultsTest, NamesTheAngle) {
  CalibrationResult r = FiniteResult();
  r.cameras[0].theta_rad[1] = kNan;
  EXPECT_EQ(NonFiniteCalibration(TwoPointSet(), r),
            "ceres: camera 'CAM1': expected a finite theta t2, found nan (the solve "
            "diverged: no output written)");
}

TEST(FiniteResultsTest, NamesTheCovarianceAndTheResidual) {
  CalibrationResult r = FiniteResult();
  (*r.cameras[0].covariance_rad2)(2, 2) = INFINITY;
  EXPECT_EQ(
      NonFiniteCalibration(TwoPointSet(), r),
      "ceres: camera 'CAM1': expected a finite theta covariance, found inf (the solve "
      "diverged: no output written)");
  r = FiniteResult();
  r.residuals[0].norm_res = kNan;
  EXPECT_EQ(NonFiniteCalibration(TwoPointSet(), r),
            "observation of point 'O1' in image 'IMG1': expected a finite residual "
            "norm_res, found nan (the solve diverged: no output written)");
}

TEST(FiniteResultsTest, NamesThePoint) {
  std::vector<LocatedPoint> points(2);
  points[1].point = 1;
  points[1].located = true;
  points[1].covariance_m2 = Eigen::Matrix3d::Identity();
  EXPECT_EQ(NonFinitePoints(TwoPointSet(), points), "");
  (*points[1].covariance_m2)(0, 1) = -INFINITY;
  EXPECT_EQ(NonFinitePoints(TwoPointSet(), points),
            "point 'O1': expected a finite position covariance, found -inf (the solve "
            "diverged: no output written)");
  // A point not located is written without a position: its zeros are not looked at.
  points[1].located = false;
  points[1].position_m[0] = kNan;
  EXPECT_EQ(NonFinitePoints(TwoPointSet(), points), "");
}

}  // namespace
}  // namespace boresight::app
