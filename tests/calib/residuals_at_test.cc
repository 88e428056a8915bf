// The reports' residuals at chosen values (ba/calib/residuals_at.h) on a noise-free
// Table 1 set: at the true angles every control residual vanishes (the pixel
// chi-square is 0 to rounding), at the model (theta 0) the residuals are those of
// ResidualsAtAngles without a camera, and a theta model makes the common measure
// unavailable rather than wrong.
#include "ba/calib/residuals_at.h"

#include <gtest/gtest.h>

#include "calib_test_util.h"

namespace boresight {
namespace {

TEST(ResidualsAtTest, TruthGivesZeroModelGivesTheUncalibratedResiduals) {
  const auto c = testing::Simulated(testing::NoiseFree(testing::Table1()), 7, 0);
  const ImageSet& set = c->set;
  CameraCalibration truth;
  truth.camera = 0;
  truth.theta_rad = c->report.truth.theta_rad;
  truth.focal_m = set.cameras[0].focal_m;
  const auto at_truth = ResidualsAtAngles(c->data, {truth});
  ASSERT_TRUE(at_truth);
  ASSERT_EQ(at_truth->size(), c->data.sightings.size());
  // 1e-6 px: the projection's rounding at a 1.5 m focal length, far below any noise.
  for (const ObservationResidual& r : *at_truth) {
    EXPECT_NEAR(r.res_col_px, 0.0, 1e-6);
    EXPECT_NEAR(r.res_row_px, 0.0, 1e-6);
  }
  EXPECT_LT(PixelChiSquare(*at_truth), 1e-9);

  const auto at_zero = ResidualsAtAngles(c->data, {});
  const std::vector<ObservationResidual> model = ResidualsAtModel(c->data, {});
  ASSERT_TRUE(at_zero);
  ASSERT_EQ(model.size(), at_zero->size());
  for (size_t k = 0; k < model.size(); ++k) {
    EXPECT_EQ(model[k].observation, (*at_zero)[k].observation);
    EXPECT_EQ(model[k].res_col_px, (*at_zero)[k].res_col_px);
    EXPECT_EQ(model[k].res_row_px, (*at_zero)[k].res_row_px);
  }
  // The true angles are arc-minutes: at theta 0 the markers are pixels off.
  EXPECT_GT(PixelChiSquare(model), 1.0);
  // Outliers do not count.
  std::vector<ObservationResidual> marked = model;
  for (ObservationResidual& r : marked) r.outlier = true;
  EXPECT_EQ(PixelChiSquare(marked), 0.0);

  CameraCalibration drifting = truth;
  drifting.theta_terms_rad.push_back(Eigen::Vector3d::Zero());
  EXPECT_FALSE(ResidualsAtAngles(c->data, {drifting}));
}

}  // namespace
}  // namespace boresight
