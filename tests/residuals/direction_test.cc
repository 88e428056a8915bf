// DirectionResidual (paper eq. 1) against an autodiff twin written here from
// ceres/rotation.h, against ceres::GradientChecker, on the edge-case set; and the
// reference solvers' z, G (EvaluateDirectionEquation) against the Jacobian block of theta
// and the paper's G = -C_JE Phi(e_E).
#include <ceres/autodiff_cost_function.h>
#include <ceres/rotation.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "ba/geometry/rotation.h"
#include "residuals/direction_residual.h"
#include "tests/residuals/residual_test_util.h"

namespace boresight {
namespace testing {
namespace {

struct DirectionTwin {
  PinholeCamera camera;
  MeasuredPose pose;
  double col_px, row_px, sigma_rad;

  template <typename T>
  bool operator()(const T* theta, const T* focal_rel, const T* delta, const T* dr,
                  const T* point, T* residual) const {
    using std::sqrt;
    const T q[3] = {T((col_px - camera.cx_px) * camera.pixel_m),
                    T(-(row_px - camera.cy_px) * camera.pixel_m),
                    -camera.focal_m * (1.0 + focal_rel[0])};
    const T q_norm = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    T e_k[3], g[3], h[3], m[3];
    for (int i = 0; i < 3; ++i) e_k[i] = -q[i] / q_norm;
    for (int i = 0; i < 3; ++i) {
      g[i] = T(0.0);
      for (int j = 0; j < 3; ++j) g[i] += camera.c_ek_model(i, j) * e_k[j];
    }
    const T minus_theta[3] = {-theta[0], -theta[1], -theta[2]};
    ceres::AngleAxisRotatePoint(minus_theta, g, h);
    ceres::AngleAxisRotatePoint(delta, h, m);
    T y[3];
    for (int i = 0; i < 3; ++i) y[i] = pose.position_m[i] + dr[i] - point[i];
    const T range = sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
    if (!(range > 0.0)) return false;
    for (int i = 0; i < 3; ++i) {
      T e_j_model(0.0);
      for (int j = 0; j < 3; ++j) e_j_model += pose.c_je_measured(i, j) * m[j];
      residual[i] = (e_j_model - y[i] / range) / sigma_rad;
    }
    return true;
  }
};

std::unique_ptr<ceres::CostFunction> MakeTwin(const PinholeCamera& camera,
                                              const MeasuredPose& pose, double col,
                                              double row, double sigma) {
  return std::make_unique<ceres::AutoDiffCostFunction<DirectionTwin, 3, 3, 1, 3, 3, 3>>(
      new DirectionTwin{camera, pose, col, row, sigma});
}

struct Parameters {
  Parameters(const Scene& s, const Eigen::Vector3d& p)
      : theta(s.theta),
        focal_rel(s.focal_rel),
        delta(s.delta),
        position_correction(s.position_correction),
        point(p) {}
  std::vector<const double*> Blocks() const {
    return {theta.data(), &focal_rel, delta.data(), position_correction.data(),
            point.data()};
  }
  Eigen::Vector3d theta;
  double focal_rel;
  Eigen::Vector3d delta;
  Eigen::Vector3d position_correction;
  Eigen::Vector3d point;
};

const Eigen::Vector3d kPositionCorrection(1.5, -2.0, 0.7);  // m
constexpr double kRangeM = 690e3;
constexpr double kSigmaRad = 2e-6;  // ~ pixel / focal
const Eigen::Vector2d kMeasurementOffset(0.4, -0.25);

TEST(DirectionResidualTest, MatchesTwinAndGradientCheckerOnEdgeCases) {
  int cases = 0;
  for (const Eigen::Vector3d& theta : EdgeThetas()) {
    for (const Eigen::Vector3d& delta : EdgeDeltas()) {
      for (double focal_rel : {0.0, 2.5e-3}) {
        const Scene scene = MakeScene(theta, focal_rel, delta, kPositionCorrection);
        for (const Eigen::Vector2d& pixel : EdgePixels()) {
          SCOPED_TRACE("theta " + Describe(theta) + " delta " + Describe(delta) + " df " +
                       std::to_string(focal_rel) + " pixel " + std::to_string(pixel.x()) +
                       "," + std::to_string(pixel.y()));
          const Parameters p(scene, scene.PointAtPixel(pixel, kRangeM));
          const Eigen::Vector2d measured = pixel + kMeasurementOffset;
          const DirectionResidual residual(scene.camera, scene.pose, measured.x(),
                                           measured.y(), kSigmaRad);
          const auto twin =
              MakeTwin(scene.camera, scene.pose, measured.x(), measured.y(), kSigmaRad);
          ExpectMatchesTwin(residual, *twin, p.Blocks(), 1e-9, 1e-9);
          ExpectGradientCheckerPasses(residual, p.Blocks(), 1e-6);
          ++cases;
        }
      }
    }
  }
  EXPECT_EQ(cases, 13 * 2 * 2 * 5);
}

TEST(DirectionResidualTest, ZeroAtTruthAndNearZeroDepth) {
  // A direction 89.9 deg off the optical axis is still a fine direction (no projection).
  const Scene scene = MakeScene(Eigen::Vector3d(10, -10, 10) * kArcmin, 2.5e-3,
                                Eigen::Vector3d(2, -3, 5) * kArcsec, kPositionCorrection);
  for (const Eigen::Vector2d& pixel : EdgePixels()) {
    const Parameters p(scene, scene.PointAtPixel(pixel, kRangeM));
    const DirectionResidual residual(scene.camera, scene.pose, pixel.x(), pixel.y(),
                                     kSigmaRad);
    Eigen::Vector3d r;
    ASSERT_TRUE(residual.Evaluate(p.Blocks().data(), r.data(), nullptr));
    EXPECT_LT(kSigmaRad * r.norm(), 1e-14);  // rad; truth has no error
  }
  const double angle = 89.9 * kDeg;
  const Eigen::Vector3d dir_k(0.6 * std::sin(angle), 0.8 * std::sin(angle),
                              -std::cos(angle));
  const Parameters p(scene, scene.PointInDirection(dir_k, kRangeM));
  const DirectionResidual residual(scene.camera, scene.pose, 1.0, 2.0, kSigmaRad);
  const auto twin = MakeTwin(scene.camera, scene.pose, 1.0, 2.0, kSigmaRad);
  ExpectMatchesTwin(residual, *twin, p.Blocks(), 1e-9, 1e-9);
  ExpectGradientCheckerPasses(residual, p.Blocks(), 1e-6);
}

TEST(DirectionResidualTest, PointAtOIsRejectedWithoutNan) {
  const Scene scene = MakeScene(Eigen::Vector3d::Zero(), 0.0, Eigen::Vector3d::Zero(),
                                kPositionCorrection);
  const Parameters p(scene, scene.o_true);
  const DirectionResidual residual(scene.camera, scene.pose, kCentrePx, kCentrePx,
                                   kSigmaRad);
  const Evaluation e = EvaluateAll(residual, p.Blocks());
  EXPECT_FALSE(e.ok);
  EXPECT_TRUE(e.residuals.allFinite());
  for (const RowMajorMatrix& j : e.jacobians) EXPECT_TRUE(j.allFinite());
  DirectionLinearization eq;
  eq.z.setConstant(7.0);
  EXPECT_FALSE(EvaluateDirectionEquation(scene.camera, scene.pose, kCentrePx, kCentrePx,
                                         p.theta, p.focal_rel, p.delta,
                                         p.position_correction, p.point, &eq));
  EXPECT_EQ(eq.z, Eigen::Vector3d::Constant(7.0));
}

TEST(DirectionResidualTest, PaperGMatchesThetaJacobian) {
  // The reference solvers' G is -dz/dtheta; at theta = 0, delta = 0 it is the paper's
  // -C_JE Phi(e_E) with e_E = C_EK* e_K and C_JE = C_JE*.
  const Eigen::Vector3d theta_true = Eigen::Vector3d(10, -10, 10) * kArcmin;
  const Scene scene =
      MakeScene(theta_true, 0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  for (const Eigen::Vector2d& pixel : EdgePixels()) {
    const Eigen::Vector3d point = scene.PointAtPixel(pixel, kRangeM);
    for (const Eigen::Vector3d& theta : {Eigen::Vector3d::Zero().eval(), theta_true}) {
      Parameters p(scene, point);
      p.theta = theta;
      DirectionLinearization eq;
      ASSERT_TRUE(EvaluateDirectionEquation(scene.camera, scene.pose, pixel.x(),
                                            pixel.y(), p.theta, p.focal_rel, p.delta,
                                            p.position_correction, p.point, &eq));
      const DirectionResidual residual(scene.camera, scene.pose, pixel.x(), pixel.y(),
                                       kSigmaRad);
      const Evaluation e = EvaluateAll(residual, p.Blocks());
      ASSERT_TRUE(e.ok);
      EXPECT_LT((eq.z - kSigmaRad * e.residuals).norm(), 1e-18);
      EXPECT_LT((eq.g + kSigmaRad * e.jacobians[DirectionResidual::kTheta]).norm(),
                1e-15);
      if (theta.isZero()) {
        const double u = (pixel.x() - kCentrePx) * kPixelM;
        const double v = (pixel.y() - kCentrePx) * kPixelM;
        const Eigen::Vector3d e_k = -Eigen::Vector3d(u, -v, -kFocalM).normalized();
        const Eigen::Vector3d e_e = scene.camera.c_ek_model * e_k;
        const Eigen::Matrix3d paper_g = -scene.pose.c_je_measured * Phi(e_e);
        EXPECT_LT((eq.g - paper_g).norm(), 1e-15);
        // Paper eq. (1): z(0) = G theta_true up to second order (theta_true ~ 3e-3 rad).
        EXPECT_LT((eq.z - eq.g * theta_true).norm(), 2 * theta_true.squaredNorm());
      } else {
        EXPECT_LT(eq.z.norm(), 1e-14);  // at the truth
      }
    }
  }
}

}  // namespace
}  // namespace testing
}  // namespace boresight
