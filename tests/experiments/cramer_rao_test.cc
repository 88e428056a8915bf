// The Cramer-Rao bound of ba/experiment/cramer_rao.h against two independent computations:
// (1) the inverse of J^T J with J from central differences of the same model written
// out by hand (ProjectPoint and the priors' definitions), on a Table 1 run; (2) the
// closed form of the star-tracker-only case, sigma_st / sqrt(n images), when every other
// sigma is negligible.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "ba/calib/problem_terms.h"
#include "ba/calib/sightings.h"
#include "ba/estimation/estimation_problem.h"
#include "ba/experiment/cramer_rao.h"
#include "ba/sim/paper_scenarios.h"
#include "ba/geometry/wgs84.h"
#include "ba/model/units.h"
#include "ba/sim/simulator.h"
#include "residuals/collinearity_residual.h"

namespace boresight {
namespace {

struct Case {
  ImageSet set;
  SimulationReport report;
  CalibrationData data;
};

void Make(const ScenarioOptions& o, int run, Case* c) {
  std::string error;
  ASSERT_TRUE(Simulate(o, 7, run, &c->set, &error, &c->report)) << error;
  ASSERT_TRUE(BuildCalibrationData(c->set, &c->data, &error)) << error;
}

// Whitened residuals of the full model at x = [theta, df, (delta, dR) per image,
// point per marker], in any fixed order: only J^T J matters.
Eigen::VectorXd Residuals(const Case& c, const Eigen::VectorXd& x) {
  const ImageSet& set = c.set;
  const int n_images = static_cast<int>(set.images.size());
  auto image_block = [&](int i, int k) { return x.segment<3>(4 + 6 * i + 3 * k); };
  auto point_block = [&](int p) { return x.segment<3>(4 + 6 * n_images + 3 * p); };
  std::vector<double> r;
  for (const Sighting& s : c.data.sightings) {
    Eigen::Vector2d pixel;
    EXPECT_TRUE(ProjectPoint(PinholeOf(set.cameras[s.camera]), PoseOf(s), x.head<3>(), x[3],
                             image_block(s.image, 0), image_block(s.image, 1),
                             point_block(s.point), &pixel));
    r.push_back((pixel.x() - s.col_px) / s.sigma_px);
    r.push_back((pixel.y() - s.row_px) / s.sigma_px);
  }
  r.push_back(x[3] / set.cameras[0].sigma_focal_rel);
  for (int i = 0; i < n_images; ++i) {
    const Eigen::Vector3d st = set.images[i].SigmaStRad();
    for (int a = 0; a < 3; ++a) r.push_back(image_block(i, 0)[a] / st[a]);
    for (int a = 0; a < 3; ++a) r.push_back(image_block(i, 1)[a] / set.images[i].sigma_pos_m);
  }
  for (size_t p = 0; p < set.points.size(); ++p) {
    const Point& point = set.points[p];
    const Geodetic g = point.GeodeticRad();
    const Eigen::Vector3d enu =
        EcefFromEnu(g.lat_rad, g.lon_rad).transpose() * (point_block(p) - c.data.points_m[p]);
    r.push_back(enu[0] / *point.sigma_e_m);
    r.push_back(enu[1] / *point.sigma_n_m);
    r.push_back(enu[2] / *point.sigma_u_m);
  }
  return Eigen::Map<Eigen::VectorXd>(r.data(), r.size());
}

TEST(CramerRaoTest, MatchesNumericFisherInformationOfTheSameModel) {
  Case c;
  Make(ScenarioOptions{}, 3, &c);
  const CalibrationTruth t = TruthOfSimulation(c.data, c.report.truth);
  const int n_images = static_cast<int>(c.set.images.size());
  const int n_points = static_cast<int>(c.set.points.size());
  Eigen::VectorXd x(4 + 6 * n_images + 3 * n_points);
  x.head<3>() = t.theta_rad[0];
  x[3] = t.focal_rel[0];
  for (int i = 0; i < n_images; ++i) {
    x.segment<3>(4 + 6 * i) = t.attitude_rad[i];
    x.segment<3>(7 + 6 * i) = t.position_m[i];
  }
  for (int p = 0; p < n_points; ++p) x.segment<3>(4 + 6 * n_images + 3 * p) = t.point_m[p];
  // Steps sized per block: rad, relative, rad, m, m.
  Eigen::VectorXd step = Eigen::VectorXd::Constant(x.size(), 1e-3);
  step.head<3>().setConstant(1e-8);
  step[3] = 1e-7;
  for (int i = 0; i < n_images; ++i) step.segment<3>(4 + 6 * i).setConstant(1e-8);
  const Eigen::VectorXd r0 = Residuals(c, x);
  Eigen::MatrixXd jacobian(r0.size(), x.size());
  for (int j = 0; j < x.size(); ++j) {
    Eigen::VectorXd plus = x, minus = x;
    plus[j] += step[j];
    minus[j] -= step[j];
    jacobian.col(j) = (Residuals(c, plus) - Residuals(c, minus)) / (2 * step[j]);
  }
  const Eigen::MatrixXd information = jacobian.transpose() * jacobian;
  // Jacobi scaling before the inverse, as the units differ by 1e12.
  const Eigen::VectorXd d = information.diagonal().cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd scaled = d.asDiagonal() * information * d.asDiagonal();
  const Eigen::MatrixXd inverse =
      d.asDiagonal() * scaled.ldlt().solve(Eigen::MatrixXd::Identity(x.size(), x.size())) *
      d.asDiagonal();
  const Eigen::Matrix3d expected = inverse.topLeftCorner<3, 3>();

  std::vector<Eigen::Matrix3d> bound;
  std::string error;
  ASSERT_TRUE(CramerRaoTheta(c.data, CeresCalibrationOptions{}, t, &bound, &error)) << error;
  ASSERT_EQ(bound.size(), 1u);
  // 1e-4 relative: central differences of a smooth model at these steps agree to ~1e-7;
  // the margin covers the conditioning of the 22-parameter inverse.
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(std::sqrt(bound[0](i, i)) / std::sqrt(expected(i, i)), 1.0, 1e-4)
        << "axis " << i + 1 << ": " << std::sqrt(bound[0](i, i)) * kRadToArcsec << "\" vs "
        << std::sqrt(expected(i, i)) * kRadToArcsec << "\"";
}

TEST(CramerRaoTest, StarTrackerOnlyIsSigmaOverSqrtImages) {
  ScenarioOptions o;
  o.sigma_gps_m = 1e-3;
  o.sigma_marker_m = 1e-3;
  o.rounding = false;
  o.sigma_px_floor = 1e-4;
  o.star_tracker_error = o.gps_error = o.marker_error = false;
  for (int images : {2, 5}) {
    o.pitches_rad.clear();
    for (int i = 0; i < images; ++i)
      o.pitches_rad.push_back((2.5 - 5.0 * i / (images - 1)) * kDegToRad);
    Case c;
    Make(o, 0, &c);
    std::vector<Eigen::Matrix3d> bound;
    std::string error;
    ASSERT_TRUE(CramerRaoTheta(c.data, CeresCalibrationOptions{},
                               TruthOfSimulation(c.data, c.report.truth), &bound, &error))
        << error;
    const Eigen::Vector3d expected = o.sigma_st_rad / std::sqrt(static_cast<double>(images));
    // 1 %: the other sigmas are 1e-3 m and 1e-4 px (below 1e-3 arcsec), far below the star tracker's share.
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(std::sqrt(bound[0](i, i)) / expected[i], 1.0, 0.01)
          << images << " images, axis " << i + 1;
  }
}

// The bound is the information at the truth, so the truth must be the model's: on a
// noise-free telemetry set whose camera clock is 10 ms late, the truth in the problem's
// terms is the true dt and, for the images, corrections of zero (the streams carry no
// error): the poses moved by dt are the true ones. Taken from the unmoved poses, the
// corrections would be the 75 m the orbit moves in 10 ms, and the priors at the truth
// would weigh an error that is not there. The spec at the truth fits every marker.
TEST(CramerRaoTest, TheTruthOfAClockedTelemetrySetIsTheModels) {
  ScenarioOptions o = PaperTable2();
  o.star_tracker_error = o.gps_error = o.marker_error = o.rounding = o.focal_error = false;
  o.pointing_error_m = 0.0;
  o.marker_grid_n = 3;
  o.marker_grid_side_m = 5000.0;
  o.telemetry = true;
  o.clock_offset_true_s = 0.010;
  o.sigma_time_offset_s = 0.020;
  Case c;
  Make(o, 0, &c);
  const CalibrationTruth truth = TruthOfSimulation(c.data, c.report.truth);
  ASSERT_EQ(truth.clock_s.size(), 1u);
  EXPECT_NEAR(truth.clock_s[0], 0.010, 1e-15);
  double attitude = 0.0, position = 0.0;
  for (size_t i = 0; i < truth.attitude_rad.size(); ++i) {
    attitude = std::max(attitude, truth.attitude_rad[i].norm());
    position = std::max(position, truth.position_m[i].norm());
  }
  // The second-order shift's floor: jerk dt^3 / 6 (~1e-7 m) and the interpolants' (1e-8
  // m, 6e-5 arcsec = 3e-10 rad at worst, docs/telemetry.md).
  EXPECT_LT(position, 1e-5);
  EXPECT_LT(attitude, 1e-9);
  std::vector<Eigen::Vector3d> unmoved_attitude, unmoved_position;
  TrueImageCorrections(c.data.exposures, c.report.truth, &unmoved_attitude, &unmoved_position);
  EXPECT_GT(unmoved_position[0].norm(), 70.0);
  EstimationProblem p;
  std::string error;
  ASSERT_TRUE(BuildProblem(CalibrationSpecAtTruth(c.data, CeresCalibrationOptions{}, truth),
                           &p, &error))
      << error;
  double worst = 0.0;
  for (const ObservationResidual& r : p.PixelResiduals())
    worst = std::max({worst, std::fabs(r.res_col_px), std::fabs(r.res_row_px)});
  // 1e-4 px is 0.3 mm on the ground here (3 m pixels).
  EXPECT_LT(worst, 1e-4);
  RecordProperty("max_position_correction_m", std::to_string(position));
  RecordProperty("max_residual_px", std::to_string(worst));
}

}  // namespace
}  // namespace boresight
