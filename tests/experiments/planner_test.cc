// The planner's rules (ba/experiment/planner.h) on small inputs: which calibration a
// geo-referencing plan needs, the calibration inputs georef gets from the bound for each
// --plan_theta / --plan_focal choice, the camera check shared with the series, and the
// bound of the objects against the calibration's bound it is built from.
#include "ba/experiment/planner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ba/experiment/calibration_before.h"
#include "ba/experiment/cramer_rao.h"
#include "ba/model/units.h"
#include "ba/sim/calibration_field.h"
#include "ba/sim/paper_scenarios.h"

namespace boresight {
namespace {

ImageSet OneCameraSet(double focal_m, double sigma_focal_rel) {
  ImageSet set;
  Camera c;
  c.id = "K";
  c.focal_m = focal_m;
  c.pixel_m = 7e-6;
  c.sigma_focal_rel = sigma_focal_rel;
  set.cameras.push_back(c);
  return set;
}

TEST(PlannerTest, AGeorefPlanNeedsACalibrationOnlyWhenItAsksForOne) {
  ScenarioOptions no_markers = PaperTable3();
  no_markers.n_markers = 0;
  PlanOptions o;
  EXPECT_FALSE(o.HasCalibrationFor(no_markers));  // theta and focal from a calibration
  ScenarioOptions with_markers = no_markers;
  with_markers.n_markers = 2;
  EXPECT_TRUE(o.HasCalibrationFor(with_markers));  // the set calibrates itself
  o.calibration = PaperTable1();
  EXPECT_TRUE(o.HasCalibrationFor(no_markers));
  PlanOptions stated;
  stated.theta = PlanTheta::kKnown;
  stated.focal = PlanFocal::kPrior;
  EXPECT_FALSE(stated.NeedsCalibration());
  EXPECT_TRUE(stated.HasCalibrationFor(no_markers));
  EXPECT_TRUE(IsGeorefScenario(no_markers));
  EXPECT_FALSE(IsGeorefScenario(PaperTable1()));
}

TEST(PlannerTest, CalibrationInputsFollowTheThetaAndFocalChoices) {
  const double f = 1.5, prior = 0.0025, bound_rel = 1e-4;
  const ImageSet set = OneCameraSet(f, prior);
  const Eigen::Vector3d theta(1e-3, -2e-3, 3e-3);
  CameraBound b;
  b.camera = 0;
  b.theta_covariance_rad2 = Eigen::Matrix3d::Identity() * 1e-10;
  b.sd_focal_rel = bound_rel;

  PlanOptions o;  // both from the calibration's bound
  auto in = PlannedCalibrationInputs(set, theta, {b}, o);
  ASSERT_EQ(in.size(), 1u);
  EXPECT_EQ(in[0].theta_rad, theta);
  EXPECT_EQ(in[0].focal_m, f);  // the model focal length: the bound is at the truth
  ASSERT_TRUE(in[0].covariance_rad2);
  EXPECT_EQ(*in[0].covariance_rad2, b.theta_covariance_rad2);
  ASSERT_TRUE(in[0].sd_focal_m);
  EXPECT_DOUBLE_EQ(*in[0].sd_focal_m, bound_rel * f);

  o.focal = PlanFocal::kPrior;  // the camera's prior, not the bound
  in = PlannedCalibrationInputs(set, theta, {b}, o);
  ASSERT_TRUE(in[0].sd_focal_m);
  EXPECT_DOUBLE_EQ(*in[0].sd_focal_m, prior * f);

  o.theta = PlanTheta::kKnown;
  o.focal = PlanFocal::kKnown;
  in = PlannedCalibrationInputs(set, theta, {b}, o);
  EXPECT_FALSE(in[0].covariance_rad2);
  EXPECT_FALSE(in[0].sd_focal_m);

  // A calibration that does not estimate the focal length leaves it exact.
  b.sd_focal_rel.reset();
  in = PlannedCalibrationInputs(set, theta, {b}, PlanOptions{});
  EXPECT_FALSE(in[0].sd_focal_m);
}

TEST(PlannerTest, ACalibrationOfAnotherCameraDoesNotApply) {
  std::string why;
  EXPECT_TRUE(CalibrationFitsCamera(OneCameraSet(1.5, 0), OneCameraSet(1.5, 0), &why));
  EXPECT_FALSE(CalibrationFitsCamera(OneCameraSet(1.5, 0), OneCameraSet(4.5, 0), &why));
  EXPECT_NE(why.find("model focal length"), std::string::npos) << why;
  ImageSet two = OneCameraSet(1.5, 0);
  two.cameras.push_back(two.cameras[0]);
  EXPECT_FALSE(CalibrationFitsCamera(OneCameraSet(1.5, 0), two, &why));
}

TEST(PlannerTest, TheGeorefSetDrawsErrorsOtherThanTheCalibrations) {
  ScenarioOptions calibration = PaperTable1(), georef = PaperTable3();
  EXPECT_EQ(GeorefScenarioOf(calibration, georef).error_pass, calibration.error_pass + 1);
  georef.error_pass = calibration.error_pass + 5;
  EXPECT_EQ(GeorefScenarioOf(calibration, georef).error_pass, georef.error_pass);
}

TEST(PlannerTest, ObjectBoundIsFedByTheCalibrationsBound) {
  // Table 3 row 1: the calibration before is Table 1 with exact aiming.
  PlanOptions o;
  o.draws = 2;
  o.calibration = PaperTable1();
  o.calibration->pointing_error_m = 0.0;
  ObjectsBound with_calibration;
  std::string why;
  ASSERT_TRUE(BoundObjects(PaperTable3(), o, &with_calibration, &why)) << why;
  EXPECT_EQ(with_calibration.images, 2);
  EXPECT_EQ(with_calibration.Bounded(), 16);
  ASSERT_TRUE(with_calibration.theta_sd_rad);
  // The theta prior is the calibration's own bound, averaged over the same draws.
  ThetaBound theta;
  ASSERT_TRUE(BoundTheta(*o.calibration, o, &theta, &why)) << why;
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR((*with_calibration.theta_sd_rad)[i], theta.sd_rad[i],
                1e-9 * theta.sd_rad[i]);  // the same sums in the same order
  // Theta known exactly: every object's bound can only shrink.
  o.theta = PlanTheta::kKnown;
  ObjectsBound known;
  ASSERT_TRUE(BoundObjects(PaperTable3(), o, &known, &why)) << why;
  EXPECT_FALSE(known.theta_sd_rad);
  for (int i = 0; i < 3; ++i) EXPECT_LT(known.XyzMax()[i], with_calibration.XyzMax()[i]);

  // A calibration at another resolution is another camera.
  o.calibration->ground_resolution_m = 1.0;
  EXPECT_FALSE(BoundObjects(PaperTable3(), o, &known, &why));
  EXPECT_NE(why.find("the calibration set's camera"), std::string::npos) << why;
}

}  // namespace
}  // namespace boresight

namespace boresight {
namespace {

// plan's interior columns: the bound of the interior block averaged as variances over
// the draws, held parameters (no prior) reported as 0, and below the prior's sd (the
// data can only add information).
TEST(PlannerInteriorTest, TheInteriorBoundIsTheMeanVarianceOfTheDrawsBelowThePriors) {
  const ScenarioOptions scenario = CalibrationFieldScenario(FieldCamera::kWide);
  PlanOptions options;
  options.draws = 2;
  ThetaBound bound;
  std::string error;
  ASSERT_TRUE(BoundTheta(scenario, options, &bound, &error)) << error;
  ASSERT_TRUE(bound.has_interior);
  Eigen::Matrix<double, 7, 1> mean = Eigen::Matrix<double, 7, 1>::Zero();
  for (int k = 0; k < options.draws; ++k) {
    ImageSet set;
    SimulationReport report;
    CalibrationData data;
    std::vector<Eigen::Matrix<double, 7, 7>> cov;
    ASSERT_TRUE(Simulate(scenario, options.seed, k, &set, &error, &report)) << error;
    ASSERT_TRUE(BuildCalibrationData(set, &data, &error)) << error;
    ASSERT_TRUE(CramerRaoInterior(data, PlanCalibrationModel(options),
                                  TruthOfSimulation(data, report.truth), &cov, &error))
        << error;
    mean += cov.at(0).diagonal() / options.draws;
  }
  for (int j = 0; j < 7; ++j) {
    EXPECT_NEAR(bound.interior_sd[j], std::sqrt(mean[j]), 1e-12 * std::sqrt(mean[j])) << j;
    if (scenario.sigma_interior[j] == 0.0) EXPECT_EQ(bound.interior_sd[j], 0.0) << j;
    else EXPECT_LT(bound.interior_sd[j], scenario.sigma_interior[j]) << j;
  }
  // Without interior priors the bound has no interior part.
  ScenarioOptions pinhole = scenario;
  pinhole.sigma_interior.setZero();
  ASSERT_TRUE(BoundTheta(pinhole, options, &bound, &error)) << error;
  EXPECT_FALSE(bound.has_interior);
}

}  // namespace
}  // namespace boresight
