// The Cramer-Rao bound of geo-referenced objects (ba/experiment/cramer_rao_objects.h) against
// independent computations:
// (1) the inverse of J^T J with J from central differences of the model written out by
//     hand (ProjectPoint, the priors' definitions, the geodetic height), for an object in
//     two images (Table 3) and one image with a height prior (Table 4);
// (2) a closed form: one image with the GPS position the only uncertain quantity, where
//     the object's error is the GPS error moved along the line of sight to the surface;
// (3) the Monte-Carlo scatter of Ceres georef (RunGeoref) over many runs with the
//     calibration drawn from the covariance it declares, within the chi-square interval
//     of a sample variance;
// and the camera bound of the calibration against CramerRaoTheta.
#include "ba/experiment/cramer_rao_objects.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "ba/calib/problem_terms.h"
#include "ba/calib/sightings.h"
#include "ba/experiment/cramer_rao.h"
#include "ba/geometry/wgs84.h"
#include "ba/model/units.h"
#include "ba/sim/paper_scenarios.h"
#include "ba/sim/simulator.h"
#include "ba/stats/chi_square.h"
#include "residuals/collinearity_residual.h"

namespace boresight {
namespace {

// Table 3 row 1: no markers, the 4 x 4 object grid, two images at +-2.5 deg aimed at O7;
// Table 4: one image.
ScenarioOptions Table3() { return PaperTable3(); }
ScenarioOptions Table4() { return PaperTable4(); }

struct Case {
  ImageSet set;
  SimulationReport report;
  GeorefContext context;
};

// A calibration input with a covariance of theta and an sd of the focal length, centred
// on the truth (the centre does not enter the information).
std::vector<CameraCalibrationInput> Calibration(const ImageSet& set,
                                                const SimTruth& truth,
                                                const Eigen::Vector3d& theta_sd_rad,
                                                double focal_sd_rel) {
  std::vector<CameraCalibrationInput> cal(set.cameras.size());
  for (CameraCalibrationInput& c : cal) {
    c.theta_rad = truth.theta_rad;
    c.covariance_rad2 = theta_sd_rad.cwiseAbs2().asDiagonal();
    (*c.covariance_rad2)(0, 2) = (*c.covariance_rad2)(2, 0) =
        0.3 * theta_sd_rad[0] * theta_sd_rad[2];  // some correlation
    c.focal_m = set.cameras[0].focal_m;
    if (focal_sd_rel > 0) c.sd_focal_m = focal_sd_rel * c.focal_m;
  }
  return cal;
}

void Make(const ScenarioOptions& o, uint64_t seed, int run,
          const std::vector<CameraCalibrationInput>* cal, Case* c) {
  std::string error;
  ASSERT_TRUE(Simulate(o, seed, run, &c->set, &error, &c->report)) << error;
  const std::vector<CameraCalibrationInput> inputs =
      cal ? *cal
          : Calibration(c->set, c->report.truth,
                        Eigen::Vector3d(0.6, 0.6, 120.0) * kArcsecToRad, 5e-4);
  ASSERT_TRUE(MakeGeorefContext(c->set, inputs, &c->context, &error)) << error;
}

GeorefOptions Options(const ImageSet& set, double height_sigma_m) {
  GeorefOptions o;
  o.method = set.images.size() >= 2 ? GeorefMethod::kMulti : GeorefMethod::kSingle;
  o.height.sigma_m = height_sigma_m;
  return o;
}

Eigen::MatrixXd JacobiInverse(const Eigen::MatrixXd& information) {
  const Eigen::VectorXd d = information.diagonal().cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd scaled = d.asDiagonal() * information * d.asDiagonal();
  return d.asDiagonal() *
         scaled.ldlt().solve(
             Eigen::MatrixXd::Identity(information.rows(), information.cols())) *
         d.asDiagonal();
}

// The information of object point k at the truth, by hand: x = [theta, df, (delta, dR)
// per image of the object, P].
Eigen::Matrix3d NumericBound(const Case& c, int k, double height_sigma_m) {
  const ImageSet& set = c.set;
  const CameraCalibrationInput& cal = c.context.calibration[0];
  const GeorefTruth truth = GeorefTruthOfSimulation(c.context, c.report.truth);
  std::vector<int> obs, images;
  for (size_t o = 0; o < set.observations.size(); ++o)
    if (set.observations[o].point == k) {
      obs.push_back(static_cast<int>(o));
      if (std::find(images.begin(), images.end(), set.observations[o].image) ==
          images.end())
        images.push_back(set.observations[o].image);
    }
  const int n = 4 + 6 * static_cast<int>(images.size()) + 3;
  auto slot = [&](int image) {
    return static_cast<int>(std::find(images.begin(), images.end(), image) -
                            images.begin());
  };
  Eigen::VectorXd x(n);
  x.head<3>() = truth.theta_rad[0];
  x[3] = truth.focal_m[0] / cal.focal_m - 1.0;
  for (int image : images) {
    x.segment<3>(4 + 6 * slot(image)) = truth.attitude_rad[image];
    x.segment<3>(7 + 6 * slot(image)) = truth.position_m[image];
  }
  x.tail<3>() = truth.point_m[k];
  PinholeCamera pinhole = PinholeOf(set.cameras[0]);
  pinhole.focal_m = cal.focal_m;
  const bool single = images.size() == 1;
  auto residuals = [&](const Eigen::VectorXd& v) {
    std::vector<double> r;
    for (int o : obs) {
      const Observation& ob = set.observations[o];
      Eigen::Vector2d pixel;
      EXPECT_TRUE(ProjectPoint(pinhole, PoseOf(c.context.exposures[ob.image]),
                               v.head<3>(), v[3], v.segment<3>(4 + 6 * slot(ob.image)),
                               v.segment<3>(7 + 6 * slot(ob.image)), v.tail<3>(),
                               &pixel));
      r.push_back((pixel.x() - ob.col_px) / ob.sigma_px);
      r.push_back((pixel.y() - ob.row_px) / ob.sigma_px);
    }
    if (single) r.push_back(GeodeticFromEcef(v.tail<3>()).h_m / height_sigma_m);
    return Eigen::VectorXd(Eigen::Map<Eigen::VectorXd>(r.data(), r.size()));
  };
  Eigen::VectorXd step = Eigen::VectorXd::Constant(n, 1e-3);
  step.head<3>().setConstant(1e-8);
  step[3] = 1e-7;
  for (size_t i = 0; i < images.size(); ++i) step.segment<3>(4 + 6 * i).setConstant(1e-8);
  const Eigen::VectorXd r0 = residuals(x);
  Eigen::MatrixXd jacobian(r0.size(), n);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd plus = x, minus = x;
    plus[j] += step[j];
    minus[j] -= step[j];
    jacobian.col(j) = (residuals(plus) - residuals(minus)) / (2 * step[j]);
  }
  Eigen::MatrixXd information = jacobian.transpose() * jacobian;
  // The priors' information, from their definitions.
  information.topLeftCorner<3, 3>() += cal.covariance_rad2->inverse();
  information(3, 3) += std::pow(cal.focal_m / *cal.sd_focal_m, 2);
  for (int image : images) {
    const Eigen::Vector3d st = set.images[image].SigmaStRad();
    for (int a = 0; a < 3; ++a) {
      information(4 + 6 * slot(image) + a, 4 + 6 * slot(image) + a) +=
          1.0 / (st[a] * st[a]);
      information(7 + 6 * slot(image) + a, 7 + 6 * slot(image) + a) +=
          1.0 / std::pow(set.images[image].sigma_pos_m, 2);
    }
  }
  return JacobiInverse(information).bottomRightCorner<3, 3>();
}

void ExpectSameCovariance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b, double tol,
                          const std::string& what) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(std::sqrt(a(i, i)) / std::sqrt(b(i, i)), 1.0, tol)
        << what << " axis " << i;
    for (int j = 0; j < i; ++j)
      EXPECT_NEAR(a(i, j) / std::sqrt(a(i, i) * a(j, j)),
                  b(i, j) / std::sqrt(b(i, i) * b(j, j)), tol)
          << what << " correlation " << i << j;
  }
}

TEST(CramerRaoObjectsTest, MatchesNumericFisherInformationTwoImagesAndOne) {
  for (const bool two : {true, false}) {
    Case c;
    Make(two ? Table3() : Table4(), 7, 2, nullptr, &c);
    const double height_sigma_m = 1.5;
    std::vector<ObjectBound> bounds;
    std::string error;
    ASSERT_TRUE(CramerRaoObjects(c.context, Options(c.set, height_sigma_m),
                                 GeorefTruthOfSimulation(c.context, c.report.truth),
                                 &bounds, &error))
        << error;
    ASSERT_EQ(bounds.size(), 16u);
    for (int j : {0, 6, 15}) {  // a corner, the aim point O7, the far corner
      const ObjectBound& b = bounds[j];
      ASSERT_EQ(b.method, two ? "multi" : "single");
      ASSERT_EQ(b.n_images, two ? 2 : 1);
      // 1e-4: central differences of a smooth model at these steps agree to ~1e-7; the
      // margin covers the conditioning of the inverse (rad and m mixed, 1e12 apart).
      ExpectSameCovariance(
          b.covariance_m2, NumericBound(c, b.point, height_sigma_m), 1e-4,
          (two ? "two images, " : "one image, ") + c.set.points[b.point].id);
      // ENU is the same covariance rotated.
      EXPECT_NEAR(b.covariance_enu_m2.trace(), b.covariance_m2.trace(),
                  1e-9 * b.covariance_m2.trace());
    }
  }
}

TEST(CramerRaoObjectsTest, SingleImageGpsOnlyIsTheGpsErrorMovedAlongTheLineOfSight) {
  ScenarioOptions o = Table4();
  o.rounding = false;  // sigma_px = 1e-3 px: a few mm on the ground
  Case c;
  Make(o, 3, 1, nullptr, &c);
  for (CameraCalibrationInput& cal : c.context.calibration) {
    cal.covariance_rad2.reset();  // theta and focal known
    cal.sd_focal_m.reset();
  }
  GeorefOptions options = Options(c.set, 0.5);
  options.locate.estimate_attitudes = false;  // the star tracker exact
  std::vector<ObjectBound> bounds;
  std::string error;
  const GeorefTruth truth = GeorefTruthOfSimulation(c.context, c.report.truth);
  ASSERT_TRUE(CramerRaoObjects(c.context, options, truth, &bounds, &error)) << error;
  const double sigma_gps = c.set.images[0].sigma_pos_m;
  for (const ObjectBound& b : bounds) {
    // P = O + t d on the surface h = h0: a shift dR of O moves P by M dR, M = I - d u^T /
    // (u . d); a height error dh moves it by d dh / (u . d).
    const Eigen::Vector3d p = truth.point_m[b.point];
    const Eigen::Vector3d d = (p - c.report.truth.image_position_j[0]).normalized();
    const Geodetic g = GeodeticFromEcef(p);
    const Eigen::Vector3d u = EcefFromEnu(g.lat_rad, g.lon_rad).col(2);
    const Eigen::Matrix3d m = Eigen::Matrix3d::Identity() - d * u.transpose() / u.dot(d);
    const Eigen::Matrix3d expected = sigma_gps * sigma_gps * m * m.transpose() +
                                     0.25 * d * d.transpose() / std::pow(u.dot(d), 2);
    // 1e-4: the only other term is the pixel noise, (3 mm / 2 m)^2 = 2e-6 of the
    // variance.
    ExpectSameCovariance(b.covariance_m2, expected, 1e-4, c.set.points[b.point].id);
  }
}

TEST(CramerRaoObjectsTest, CameraBoundMatchesCramerRaoTheta) {
  ScenarioOptions o;  // Table 1
  ImageSet set;
  SimulationReport report;
  CalibrationData data;
  std::string error;
  ASSERT_TRUE(Simulate(o, 5, 0, &set, &error, &report)) << error;
  ASSERT_TRUE(BuildCalibrationData(set, &data, &error)) << error;
  const CalibrationTruth truth = TruthOfSimulation(data, report.truth);
  std::vector<Eigen::Matrix3d> theta;
  std::vector<CameraBound> cameras;
  ASSERT_TRUE(CramerRaoTheta(data, CeresCalibrationOptions{}, truth, &theta, &error))
      << error;
  ASSERT_TRUE(CramerRaoCameras(data, CeresCalibrationOptions{}, truth, &cameras, &error))
      << error;
  ASSERT_EQ(cameras.size(), 1u);
  EXPECT_TRUE(cameras[0].theta_covariance_rad2.isApprox(theta[0], 1e-12));
  ASSERT_TRUE(cameras[0].sd_focal_rel.has_value());
  // The markers carry scale information: the focal sd falls below its prior.
  EXPECT_LT(*cameras[0].sd_focal_rel, set.cameras[0].sigma_focal_rel);
  EXPECT_GT(*cameras[0].sd_focal_rel, 0.0);
  CeresCalibrationOptions no_focal;
  no_focal.estimate_focal = false;
  ASSERT_TRUE(CramerRaoCameras(data, no_focal, truth, &cameras, &error)) << error;
  EXPECT_FALSE(cameras[0].sd_focal_rel.has_value());
}

// Ceres georef's scatter over R runs against the bound averaged over the same runs. The
// calibration of run k is drawn from the Gaussian it declares (theta_cal = theta_true -
// L z, f_cal = f_true / (1 + sd z')), the pixel noise is Gaussian (no rounding), and the
// geometry (pointing error) changes from run to run as in the experiment.
void MonteCarloAgainstBound(const ScenarioOptions& base, double height_sigma_m,
                            int runs) {
  ScenarioOptions o = base;
  o.rounding = false;
  o.centroid_sigma_px = 0.4;
  const Eigen::Vector3d theta_sd = Eigen::Vector3d(0.6, 0.6, 100.0) * kArcsecToRad;
  const double focal_sd = 5e-4;
  std::mt19937_64 rng(20240611);
  std::normal_distribution<double> normal;
  const int n_objects = 16;
  std::vector<std::vector<Eigen::Vector3d>> errors(n_objects);
  std::vector<Eigen::Vector3d> bound_var(n_objects, Eigen::Vector3d::Zero());
  for (int k = 0; k < runs; ++k) {
    ImageSet set;
    SimulationReport report;
    std::string error;
    ASSERT_TRUE(Simulate(o, 11, k, &set, &error, &report)) << error;
    std::vector<CameraCalibrationInput> cal =
        Calibration(set, report.truth, theta_sd, focal_sd);
    const Eigen::Matrix3d l = cal[0].covariance_rad2->llt().matrixL();
    const Eigen::Vector3d z(normal(rng), normal(rng), normal(rng));
    cal[0].theta_rad = report.truth.theta_rad - l * z;
    cal[0].focal_m = report.truth.focal_m / (1.0 + focal_sd * normal(rng));
    cal[0].sd_focal_m = focal_sd * cal[0].focal_m;
    GeorefContext context;
    ASSERT_TRUE(MakeGeorefContext(set, cal, &context, &error)) << error;
    GeorefOptions options = Options(set, height_sigma_m);
    std::vector<ObjectBound> bounds;
    ASSERT_TRUE(CramerRaoObjects(context, options,
                                 GeorefTruthOfSimulation(context, report.truth), &bounds,
                                 &error))
        << error;
    options.locate.compute_covariance = false;
    GeorefResult result;
    ASSERT_TRUE(RunGeoref(context, options, &result, &error)) << error;
    int j = 0;
    for (const LocatedPoint& p : result.points) {
      if (set.points[p.point].role != PointRole::kObject) continue;
      ASSERT_TRUE(p.located) << set.points[p.point].id;
      ASSERT_EQ(bounds[j].point, p.point);
      errors[j].push_back(p.position_m - report.truth.point_position_j[p.point]);
      bound_var[j] += bounds[j].covariance_m2.diagonal() / runs;
      ++j;
    }
    ASSERT_EQ(j, n_objects);
  }
  // Per object and axis, the sample variance over the bound's: (R - 1) s^2 / sigma^2 is
  // chi2(R - 1). 48 comparisons at 0.1 % each: the family fails by chance with ~5 %,
  // and the seeds are fixed, so the outcome is deterministic.
  const double lo = ChiSquareQuantile(0.0005, runs - 1) / (runs - 1);
  const double hi = ChiSquareQuantile(0.9995, runs - 1) / (runs - 1);
  for (int j = 0; j < n_objects; ++j) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero(), var = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& e : errors[j]) mean += e / runs;
    for (const Eigen::Vector3d& e : errors[j]) var += (e - mean).cwiseAbs2() / (runs - 1);
    for (int a = 0; a < 3; ++a) {
      const double ratio = var[a] / bound_var[j][a];
      EXPECT_GT(ratio, lo) << "object " << j + 1 << " axis " << a << ": sd "
                           << std::sqrt(var[a]) << " m vs bound "
                           << std::sqrt(bound_var[j][a]);
      EXPECT_LT(ratio, hi) << "object " << j + 1 << " axis " << a << ": sd "
                           << std::sqrt(var[a]) << " m vs bound "
                           << std::sqrt(bound_var[j][a]);
    }
  }
}

TEST(CramerRaoObjectsTest, CeresMonteCarloScatterTwoImagesMatchesTheBound) {
  MonteCarloAgainstBound(Table3(), 1.0, 1000);
}

TEST(CramerRaoObjectsTest, CeresMonteCarloScatterOneImageMatchesTheBound) {
  // The simulated objects lie exactly on the ellipsoid; a tight height prior keeps the
  // estimator's assumption and the truth alike.
  MonteCarloAgainstBound(Table4(), 0.01, 1000);
}

}  // namespace
}  // namespace boresight
