// A calibrated theta model applied by geo-referencing (ba/georef/theta_model_input.h):
// each image's theta is the model at its exposure, counted from the calibration's t0;
// the prior on the whole [theta0; terms] gives a point exactly the uncertainty of the
// model's theta at its image (a linear Gaussian marginal: one image sees theta_i = B c
// only, so N(c, Sigma) acts as N(B c, B Sigma B^T)); an image far beyond the
// calibration's data is said; an orbital model without an argument of latitude is
// refused by name.
#include <gtest/gtest.h>

#include <cmath>

#include "ba/calib/theta_coefficients.h"
#include "ba/geometry/utc_time.h"
#include "ba/georef/georef.h"
#include "ba/model/units.h"
#include "tests/georef/georef_test_util.h"

namespace boresight::testing {
namespace {

// A 6 x 6 covariance of [theta0; rate] with sds of arcsec (rate arcsec per day) and a
// theta0-rate correlation of -0.8 on each axis, as a campaign gives it.
Eigen::MatrixXd DriftCovariance() {
  const Eigen::Vector3d sd0(1.0, 1.5, 8.0), sd_rate(0.02, 0.03, 0.1);
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(6, 6);
  for (int a = 0; a < 3; ++a) {
    cov(a, a) = sd0[a] * sd0[a];
    cov(3 + a, 3 + a) = sd_rate[a] * sd_rate[a];
    cov(a, 3 + a) = cov(3 + a, a) = -0.8 * sd0[a] * sd_rate[a];
  }
  cov(0, 1) = cov(1, 0) = 0.3 * sd0[0] * sd0[1];
  return cov * kArcsecToRad * kArcsecToRad;
}

// The true calibration with a drift model: theta0 and a rate chosen so that theta at
// the image, `days` after t0, is the simulator's theta.
std::vector<CameraCalibrationInput> DriftCalibration(const GeorefCase& c, double days,
                                                     double span_days) {
  std::vector<CameraCalibrationInput> cal = TrueCalibration(c.set, c.report);
  const Eigen::Vector3d rate = Eigen::Vector3d(0.05, -0.02, 0.3) * kArcsecToRad;
  ThetaModelInput m;
  m.model.drift = true;
  m.terms_rad = {rate};
  m.covariance_rad2 = DriftCovariance();
  m.t0 = AddSeconds(c.context.exposures.at(0).epoch, -days * kSecondsPerDay);
  m.span_days = span_days;
  cal[0].theta_rad = c.report.truth.theta_rad - days * rate;
  cal[0].theta_model = m;
  return cal;
}

TEST(ThetaModelGeorefTest, EachImageGetsTheModelsThetaAtItsExposure) {
  const auto c = SimulateGeoref(NoiseFree(Table4()), 31, 0);
  const double days = 12.5;
  GeorefContext context;
  std::string error;
  ASSERT_TRUE(
      MakeGeorefContext(c->set, DriftCalibration(*c, days, 20.0), &context, &error))
      << error;
  const ThetaModelInput& m = *context.calibration[0].theta_model;
  ASSERT_EQ(m.image_basis.size(), 1u);
  ASSERT_EQ(m.image_basis[0].size(), 1u);
  EXPECT_NEAR(m.image_basis[0][0], days, 1e-9);  // days from the calibration's t0
  EXPECT_LT((m.image_theta_rad[0] - c->report.truth.theta_rad).norm(), 1e-15);
  EXPECT_TRUE(context.warnings.empty());
  // theta at the image is the truth: the noise-free objects fall on theirs.
  GeorefResult r;
  ASSERT_TRUE(RunGeoref(context, GeorefOptions{}, &r, &error)) << error;
  for (const LocatedPoint& p : r.points)
    EXPECT_LT((p.position_m - c->report.truth.point_position_j[p.point]).norm(), 1e-3)
        << c->set.points[p.point].id;
}

TEST(ThetaModelGeorefTest, APointGetsTheUncertaintyOfTheModelsThetaAtItsImage) {
  const auto c = SimulateGeoref(NoiseFree(Table4()), 32, 0);
  const double days = 40.0;
  GeorefContext with_model, constant;
  std::string error;
  std::vector<CameraCalibrationInput> model = DriftCalibration(*c, days, 60.0);
  ASSERT_TRUE(MakeGeorefContext(c->set, model, &with_model, &error)) << error;
  // The same theta as a constant with covariance B Sigma B^T, B = [I, days I].
  Eigen::MatrixXd b(3, 6);
  b << Eigen::Matrix3d::Identity(), days * Eigen::Matrix3d::Identity();
  std::vector<CameraCalibrationInput> plain = TrueCalibration(c->set, c->report);
  plain[0].covariance_rad2 = Eigen::Matrix3d(b * DriftCovariance() * b.transpose());
  ASSERT_TRUE(MakeGeorefContext(c->set, plain, &constant, &error)) << error;
  GeorefResult rm, rc;
  ASSERT_TRUE(RunGeoref(with_model, GeorefOptions{}, &rm, &error)) << error;
  ASSERT_TRUE(RunGeoref(constant, GeorefOptions{}, &rc, &error)) << error;
  EXPECT_TRUE(rm.theta_propagated);
  ASSERT_EQ(rm.points.size(), rc.points.size());
  ASSERT_FALSE(rm.points.empty());
  for (size_t k = 0; k < rm.points.size(); ++k) {
    ASSERT_TRUE(rm.points[k].covariance_m2 && rc.points[k].covariance_m2);
    EXPECT_EQ(rm.points[k].method, "single");
    EXPECT_LT((rm.points[k].position_m - rc.points[k].position_m).norm(), 1e-6);
    const Eigen::Matrix3d& a = *rm.points[k].covariance_m2;
    const Eigen::Matrix3d& e = *rc.points[k].covariance_m2;
    EXPECT_LT((a - e).norm(), 1e-6 * e.norm()) << c->set.points[k].id;
  }
}

TEST(ThetaModelGeorefTest, HeldAnglesAreHeldInEveryTerm) {
  const auto c = SimulateGeoref(NoiseFree(Table4()), 33, 0);
  std::vector<CameraCalibrationInput> cal = DriftCalibration(*c, 5.0, 10.0);
  cal[0].held = Eigen::Vector3i(0, 0, 1);
  Eigen::MatrixXd cov = *cal[0].theta_model->covariance_rad2;
  for (int k : {2, 5}) cov.row(k).setZero(), cov.col(k).setZero();
  cal[0].theta_model->covariance_rad2 = cov;
  GeorefContext context;
  GeorefResult r;
  std::string error;
  ASSERT_TRUE(MakeGeorefContext(c->set, cal, &context, &error)) << error;
  ASSERT_TRUE(RunGeoref(context, GeorefOptions{}, &r, &error)) << error;
  EXPECT_TRUE(r.theta_propagated);
  for (const LocatedPoint& p : r.points) EXPECT_TRUE(p.covariance_m2.has_value());
}

TEST(ThetaModelGeorefTest, AnImageBeyondTheCalibrationsDataIsSaid) {
  const auto c = SimulateGeoref(NoiseFree(Table4()), 34, 0);
  GeorefContext context;
  std::string error;
  ASSERT_TRUE(
      MakeGeorefContext(c->set, DriftCalibration(*c, 30.0, 10.0), &context, &error))
      << error;
  ASSERT_EQ(context.warnings.size(), 1u);
  EXPECT_NE(context.warnings[0].find("lies 20.0 days after the calibration's exposures"),
            std::string::npos)
      << context.warnings[0];
  GeorefResult r;
  ASSERT_TRUE(RunGeoref(context, GeorefOptions{}, &r, &error)) << error;
  EXPECT_EQ(r.warnings, context.warnings);
}

TEST(ThetaModelGeorefTest, AnOrbitalModelNeedsEachImagesArgumentOfLatitude) {
  const auto c = SimulateGeoref(NoiseFree(Table4()), 35, 0);  // one image, no velocity
  std::vector<CameraCalibrationInput> cal = TrueCalibration(c->set, c->report);
  ThetaModelInput m;
  m.model.harmonics = 1;
  m.terms_rad.assign(2, Eigen::Vector3d::Zero());
  m.t0 = c->context.exposures.at(0).epoch;
  cal[0].theta_model = m;
  GeorefContext context;
  std::string error;
  EXPECT_FALSE(MakeGeorefContext(c->set, cal, &context, &error));
  EXPECT_NE(error.find("expected an argument of latitude for the theta model orbital:1"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("image '" + c->set.images[0].id + "'"), std::string::npos)
      << error;
}

TEST(ThetaModelGeorefTest, EveryCameraHasTheModelOrNone) {
  auto c = SimulateGeoref(NoiseFree(Table4()), 36, 0);
  Camera second = c->set.cameras[0];
  second.id = "CAM2";
  c->set.cameras.push_back(second);
  // A model for the first camera only; CAM2 keeps a constant theta.
  const std::vector<CameraCalibrationInput> cal = DriftCalibration(*c, 5.0, 10.0);
  ASSERT_EQ(cal.size(), 2u);
  ASSERT_FALSE(cal[1].theta_model.has_value());
  GeorefContext context;
  std::string error;
  EXPECT_FALSE(MakeGeorefContext(c->set, cal, &context, &error));
  EXPECT_EQ(error, "camera 'CAM2': expected a theta model as camera '" +
                       c->set.cameras[0].id +
                       "' has (the core estimates one list of terms), found none");
}

}  // namespace
}  // namespace boresight::testing
