// --scale_covariance_by_sigma0 on a fixed-seed Table 2 set (12 images, every error
// source of the paper): with every stated sigma understated by k the solution is the
// same, the unscaled sds shrink by exactly k, sigma0 grows by exactly k, and the scaled
// sds are sigma0 times the unscaled ones and equal the scaled sds of the honest set.
// The honest set's sigma0 lies in its chi-square interval, so "about k" is a statement
// with a stated tolerance, not a hope.
#include "ba/calib/sigma0_scaling.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ba/calib/ceres_calibration.h"
#include "ba/stats/chi_square.h"
#include "calib_test_util.h"

namespace boresight {
namespace {

constexpr double kK = 4.0;

// Every sigma of the set divided by k: pixels, star tracker, GPS, markers, focal.
ImageSet Understated(ImageSet set, double k) {
  for (Observation& o : set.observations) o.sigma_px /= k;
  for (Image& i : set.images) {
    i.sigma_pos_m /= k;
    i.sigma_st_arcsec /= k;
  }
  for (Point& p : set.points)
    for (std::optional<double>* s : {&p.sigma_e_m, &p.sigma_n_m, &p.sigma_u_m})
      if (*s) **s /= k;
  for (Camera& c : set.cameras) c.sigma_focal_rel /= k;
  return set;
}

double Sd(const CameraCalibration& c, int i) {
  return std::sqrt((*c.covariance_rad2)(i, i));
}

TEST(Sigma0ScalingTest, UnderstatedSigmasGiveSigma0TimesTheUnscaledSd) {
  const auto honest = testing::Simulated(testing::Table2(), 2021, 3);
  const ImageSet low_set = Understated(honest->set, kK);
  CalibrationData low;
  std::string error;
  ASSERT_TRUE(BuildCalibrationData(low_set, &low, &error)) << error;
  CeresCalibrationOptions options;
  CalibrationResult a, b;
  ASSERT_TRUE(SolveCeres(honest->data, options, &a, &error)) << error;
  ASSERT_TRUE(SolveCeres(low, options, &b, &error)) << error;
  ASSERT_TRUE(a.sigma0 && b.sigma0);
  ASSERT_TRUE(a.cameras[0].covariance_rad2 && b.cameras[0].covariance_rad2);
  ASSERT_FALSE(a.covariance_scaled_by_sigma0);  // off unless asked for

  // A uniform scale of every weight moves neither the minimum nor the degrees of
  // freedom: sigma0 scales by k and the covariance by 1 / k^2, up to the solver's
  // stopping tolerance (1e-6 relative is far above it).
  EXPECT_EQ(a.degrees_of_freedom, b.degrees_of_freedom);
  EXPECT_NEAR(*b.sigma0 / *a.sigma0, kK, 1e-6 * kK);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(Sd(b.cameras[0], i) * kK / Sd(a.cameras[0], i), 1.0, 1e-6) << i;

  // The honest set's sigma0 in its two-sided 99.9 % interval: dof sigma0^2 ~ chi2(dof).
  const double dof = a.degrees_of_freedom;
  const double lo = std::sqrt(ChiSquareQuantile(0.0005, dof) / dof);
  const double hi = std::sqrt(ChiSquareQuantile(0.9995, dof) / dof);
  EXPECT_GT(*a.sigma0, lo);
  EXPECT_LT(*a.sigma0, hi);

  const CalibrationResult b_unscaled = b;
  CalibrationResult a_scaled = a;
  std::string why;
  ASSERT_TRUE(ScaleCovarianceBySigma0(&b, &why)) << why;
  ASSERT_TRUE(ScaleCovarianceBySigma0(&a_scaled, &why)) << why;
  ASSERT_TRUE(b.covariance_scaled_by_sigma0);
  EXPECT_EQ(*b.covariance_scaled_by_sigma0, *b.sigma0);
  for (int i = 0; i < 3; ++i) {
    const double ratio = Sd(b.cameras[0], i) / Sd(b_unscaled.cameras[0], i);
    EXPECT_NEAR(ratio, *b.sigma0, 1e-12 * *b.sigma0) << i;  // exactly sigma0
    EXPECT_GT(ratio, kK * lo) << i;                         // about k
    EXPECT_LT(ratio, kK * hi) << i;
    // Scaling undoes the understatement: the same sds as the honest set's scaled ones.
    EXPECT_NEAR(Sd(b.cameras[0], i) / Sd(a_scaled.cameras[0], i), 1.0, 1e-6) << i;
  }
  // The focal length's sd and the markers' covariances scale with it.
  ASSERT_TRUE(b.cameras[0].sd_focal_m && b_unscaled.cameras[0].sd_focal_m);
  EXPECT_NEAR(*b.cameras[0].sd_focal_m / *b_unscaled.cameras[0].sd_focal_m, *b.sigma0,
              1e-12 * *b.sigma0);
  int points = 0;
  for (size_t k = 0; k < b.point_covariances_m2.size(); ++k) {
    if (!b.point_covariances_m2[k]) continue;
    ++points;
    EXPECT_NEAR(
        (*b.point_covariances_m2[k])(0, 0) / (*b_unscaled.point_covariances_m2[k])(0, 0),
        *b.sigma0 * *b.sigma0, 1e-12 * *b.sigma0 * *b.sigma0);
  }
  EXPECT_GT(points, 0);
}

TEST(Sigma0ScalingTest, WithoutRedundancyNothingIsScaled) {
  CalibrationResult r;
  r.degrees_of_freedom = 0;
  r.cameras.emplace_back();
  r.cameras[0].covariance_rad2 = Eigen::Matrix3d::Identity();
  std::string why;
  EXPECT_FALSE(ScaleCovarianceBySigma0(&r, &why));
  EXPECT_NE(why.find("no redundancy"), std::string::npos) << why;
  EXPECT_EQ(*r.cameras[0].covariance_rad2, Eigen::Matrix3d::Identity());
  EXPECT_FALSE(r.covariance_scaled_by_sigma0);
}

}  // namespace
}  // namespace boresight
