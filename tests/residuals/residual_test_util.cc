// Scene construction uses ba/geometry (independent of the residual code under test);
// the comparisons use only the ceres::CostFunction interface.
#include "tests/residuals/residual_test_util.h"

#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ba/geometry/rotation.h"
#include "ba/geometry/wgs84.h"

namespace boresight {
namespace testing {

PinholeCamera OurCamera() {
  PinholeCamera camera;
  // A model mounting far from identity so that frame mix-ups cannot cancel.
  camera.c_ek_model = ExpRotation(Eigen::Vector3d(0.02, -0.01, 0.3));
  camera.focal_m = kFocalM;
  camera.pixel_m = kPixelM;
  camera.cx_px = kCentrePx;
  camera.cy_px = kCentrePx;
  return camera;
}

PinholeCamera WideFieldCamera() {
  PinholeCamera camera;
  camera.c_ek_model = ExpRotation(Eigen::Vector3d(0.02, -0.01, 0.3));
  camera.pixel_m = kWidePixelM;
  camera.cx_px = 0.5 * (kWideCols - 1);
  camera.cy_px = 0.5 * (kWideRows - 1);
  camera.focal_m =
      std::hypot(camera.cx_px, camera.cy_px) * kWidePixelM / WideCornerRadius();
  return camera;
}

double WideCornerRadius() { return std::tan(kWideHalfDiagonalDeg * kDeg); }

std::vector<Eigen::Vector2d> WideEdgePixels() {
  const double c = 0.5 * (kWideCols - 1), r = 0.5 * (kWideRows - 1);
  return {{c, r},
          {0, 0},
          {kWideCols - 1, 0},
          {0, kWideRows - 1},
          {kWideCols - 1, kWideRows - 1}};
}

std::vector<Eigen::Vector2d> EdgePixels() {
  const double last = kSensorPx - 1;
  return {{kCentrePx, kCentrePx}, {0, 0}, {last, 0}, {0, last}, {last, last}};
}

std::vector<Eigen::Vector3d> EdgeThetas() {
  std::vector<Eigen::Vector3d> thetas = {Eigen::Vector3d::Zero()};
  for (double m : {1e-6, 10 * kArcmin, 1 * kDeg}) {
    thetas.emplace_back(m, 0, 0);
    thetas.emplace_back(0, m, 0);
    thetas.emplace_back(0, 0, m);
    thetas.emplace_back(m, -m, m);
  }
  return thetas;
}

std::vector<Eigen::Vector3d> EdgeDeltas() {
  return {Eigen::Vector3d::Zero(), Eigen::Vector3d(2, -3, 5) * kArcsec};
}

Scene MakeScene(const Eigen::Vector3d& theta, double focal_rel,
                const Eigen::Vector3d& delta,
                const Eigen::Vector3d& position_correction) {
  return MakeScene(theta, focal_rel, delta, position_correction, OurCamera());
}

Scene MakeScene(const Eigen::Vector3d& theta, double focal_rel,
                const Eigen::Vector3d& delta, const Eigen::Vector3d& position_correction,
                const PinholeCamera& camera) {
  Scene s;
  s.camera = camera;
  s.theta = theta;
  s.focal_rel = focal_rel;
  s.delta = delta;
  s.position_correction = position_correction;
  const double lat = 50 * kDeg, lon = 10 * kDeg;
  s.pose.position_m = EcefFromGeodetic(Geodetic{lat, lon, kAltitudeM});
  s.o_true = s.pose.position_m + position_correction;
  // K axes east, north, up (k3 from the scene to the camera), pitched about east.
  s.c_jk_true = EcefFromEnu(lat, lon) * ExpRotation(Eigen::Vector3d(2.5 * kDeg, 0, 0));
  const Eigen::Matrix3d c_ek_true = ExpRotation(-theta) * s.camera.c_ek_model;
  const Eigen::Matrix3d c_je_true = s.c_jk_true * c_ek_true.transpose();
  s.pose.c_je_measured = c_je_true * ExpRotation(-delta);
  return s;
}

Eigen::Vector3d Scene::PointInDirection(const Eigen::Vector3d& dir_k,
                                        double range_m) const {
  return o_true + range_m * (c_jk_true * dir_k.normalized());
}

Eigen::Vector3d Scene::PointAtPixel(const Eigen::Vector2d& pixel, double range_m) const {
  const double u = (pixel.x() - camera.cx_px) * camera.pixel_m;
  const double v = (pixel.y() - camera.cy_px) * camera.pixel_m;
  return PointInDirection(Eigen::Vector3d(u, -v, -camera.focal_m * (1 + focal_rel)),
                          range_m);
}

Eigen::Vector2d Scene::PixelOfDirection(const Eigen::Vector3d& d) const {
  const double f = camera.focal_m * (1 + focal_rel);
  return {camera.cx_px - f * d.x() / d.z() / camera.pixel_m,
          camera.cy_px + f * d.y() / d.z() / camera.pixel_m};
}

Evaluation EvaluateAll(const ceres::CostFunction& cost,
                       const std::vector<const double*>& parameters) {
  Evaluation e;
  const int n = cost.num_residuals();
  const std::vector<int32_t>& sizes = cost.parameter_block_sizes();
  e.residuals.setZero(n);
  std::vector<double*> jacobians;
  for (int32_t size : sizes) {
    e.jacobians.emplace_back(RowMajorMatrix::Zero(n, size));
    jacobians.push_back(e.jacobians.back().data());
  }
  e.ok = cost.Evaluate(parameters.data(), e.residuals.data(), jacobians.data());
  return e;
}

double NormRelativeError(const RowMajorMatrix& a, const RowMajorMatrix& b, double floor) {
  const double diff = (a - b).norm();
  return diff == 0.0 ? 0.0 : diff / std::max(b.norm(), floor);
}

void ExpectMatchesTwin(const ceres::CostFunction& analytic,
                       const ceres::CostFunction& twin,
                       const std::vector<const double*>& parameters, double value_tol,
                       double jacobian_tol, double jacobian_floor) {
  const Evaluation a = EvaluateAll(analytic, parameters);
  const Evaluation t = EvaluateAll(twin, parameters);
  ASSERT_TRUE(t.ok) << "twin rejected the parameters";
  ASSERT_TRUE(a.ok) << "analytic rejected the parameters";
  EXPECT_LE((a.residuals - t.residuals).cwiseAbs().maxCoeff(), value_tol)
      << "analytic " << a.residuals.transpose() << "\ntwin     "
      << t.residuals.transpose();
  for (size_t k = 0; k < a.jacobians.size(); ++k) {
    EXPECT_LE(NormRelativeError(a.jacobians[k], t.jacobians[k], jacobian_floor),
              jacobian_tol)
        << "block " << k << "\nanalytic\n"
        << a.jacobians[k] << "\ntwin\n"
        << t.jacobians[k];
  }
}

void ExpectGradientCheckerPasses(const ceres::CostFunction& cost,
                                 const std::vector<const double*>& parameters,
                                 double relative_precision,
                                 const ceres::NumericDiffOptions& options, double floor) {
  // Both constructors take a pointer: name the manifold one to resolve nullptr.
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  const ceres::GradientChecker checker(&cost, no_manifolds, options);
  ceres::GradientChecker::ProbeResults results;
  if (checker.Probe(parameters.data(), relative_precision, &results)) return;
  ASSERT_TRUE(results.return_value) << results.error_log;
  ASSERT_NE(results.error_log.find("bad Jacobian component"), std::string::npos)
      << results.error_log;
  for (size_t k = 0; k < results.jacobians.size(); ++k) {
    EXPECT_LE(
        NormRelativeError(results.jacobians[k], results.numeric_jacobians[k], floor),
        relative_precision)
        << "block " << k << "\n"
        << results.error_log;
  }
}

std::string Describe(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out.precision(6);
  out << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return out.str();
}

}  // namespace testing
}  // namespace boresight
