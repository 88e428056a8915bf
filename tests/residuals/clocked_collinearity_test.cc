// ClockedCollinearityResidual against an autodiff twin that moves the pose itself (the
// FLIGHT-DATA.md clock model written out with ceres/rotation.h, no call into the analytic
// code) and against ceres::GradientChecker, over dt 0 / 1 ms / -10 ms / 0.1 s on the
// edge pixels and a distorted wide camera; dt = 0 must be CollinearityResidual bit for
// bit.
#include <gtest/gtest.h>

#include <ceres/autodiff_cost_function.h>
#include <ceres/rotation.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>

#include "residuals/clocked_collinearity_residual.h"
#include "tests/residuals/collinearity_twin.h"
#include "tests/residuals/residual_test_util.h"

namespace boresight {
namespace testing {
namespace {

// The twin: the pose at dt built from the rates, then the collinearity twin's model.
struct ClockedTwin {
  PinholeCamera camera;
  MeasuredPose pose;
  PixelObservation observation;

  template <typename T>
  bool operator()(const T* theta, const T* focal_rel, const T* interior, const T* delta,
                  const T* dr, const T* point, const T* dt, T* residual) const {
    T phi[3], o[3];
    for (int i = 0; i < 3; ++i) {
      phi[i] = dt[0] * (pose.rate_rad_s[i] + 0.5 * dt[0] * pose.rate_dot_rad_s2[i]);
      o[i] = pose.position_m[i] +
             dt[0] * (pose.velocity_mps[i] + 0.5 * dt[0] * pose.acceleration_mps2[i]);
    }
    // a = Exp(-phi) C_JE*^T (P - O(dt) - dR).
    T w[3], u[3], a[3];
    for (int i = 0; i < 3; ++i) w[i] = point[i] - o[i] - dr[i];
    for (int i = 0; i < 3; ++i) {
      u[i] = T(0.0);
      for (int j = 0; j < 3; ++j) u[i] += pose.c_je_measured(j, i) * w[j];
    }
    const T minus_phi[3] = {-phi[0], -phi[1], -phi[2]};
    ceres::AngleAxisRotatePoint(minus_phi, u, a);
    // Hand a to the collinearity twin through an identity pose at the origin.
    CollinearityTwin plain{camera, MeasuredPose{}, observation};
    const T zero[3] = {T(0.0), T(0.0), T(0.0)};
    return plain(theta, focal_rel, interior, delta, zero, a, residual);
  }
};

struct Parameters {
  std::vector<const double*> Blocks() const {
    return {theta.data(), &focal_rel,     interior.data(), delta.data(),
            dr.data(),    point.data(),   &dt};
  }
  Eigen::Vector3d theta, delta, dr, point;
  double focal_rel = 0.0;
  InteriorVector interior = InteriorVector::Zero();
  double dt = 0.0;
};

// The scene's true corrections with the point at `pixel` and clock dt (pinhole).
Parameters AtPixel(const Scene& scene, const Eigen::Vector2d& pixel, double range_m,
                   double dt) {
  Parameters p;
  p.theta = scene.theta;
  p.focal_rel = scene.focal_rel;
  p.delta = scene.delta;
  p.dr = scene.position_correction;
  p.point = scene.PointAtPixel(pixel, range_m);
  p.dt = dt;
  return p;
}

// A low-orbit pose in motion: 7.5 km/s with gravity's 8 m/s^2, a pitch manoeuvre of
// 0.5 deg/s with 0.05 deg/s^2 on top of the orbital rate.
MeasuredPose Moving(MeasuredPose pose) {
  pose.velocity_mps = Eigen::Vector3d(-1200.0, 7300.0, 1500.0);
  pose.acceleration_mps2 = Eigen::Vector3d(-5.0, 1.0, -6.2);
  pose.rate_rad_s = Eigen::Vector3d(1.1e-3, 8.7e-3, -4e-4);
  pose.rate_dot_rad_s2 = Eigen::Vector3d(2e-5, 8.7e-4, -1e-5);
  return pose;
}

ceres::NumericDiffOptions CheckerOptions() {
  ceres::NumericDiffOptions options;
  options.ridders_relative_initial_step_size = 1e-5;  // as tests/residuals/collinearity
  return options;
}

constexpr double kRangeM = 690e3;
constexpr double kSigmaPx = 0.3;
// dt (s) moves the line of sight by |rate| dt and O by |v| dt: 7.5e3 m/s / 3 m px /
// 0.3 px = 8e3 whitened px per second; the Jacobian floor of the plain test (1) stays
// far below every block's size.
constexpr double kJacobianFloor = 1.0;

TEST(ClockedCollinearityTest, MatchesTwinAndGradientCheckerOverClockOffsets) {
  int cases = 0;
  for (double dt : {0.0, 1e-3, -1e-2, 0.1}) {
    for (bool wide : {false, true}) {
      const Scene scene = wide ? MakeScene(Eigen::Vector3d(1, -2, 3) * kArcmin, 1e-3,
                                           Eigen::Vector3d(2, -3, 5) * kArcsec,
                                           Eigen::Vector3d(1.5, -2.0, 0.7), WideFieldCamera())
                               : MakeScene(Eigen::Vector3d(1, -2, 3) * kArcmin, 1e-3,
                                           Eigen::Vector3d(2, -3, 5) * kArcsec,
                                           Eigen::Vector3d(1.5, -2.0, 0.7));
      const MeasuredPose pose = Moving(scene.pose);
      for (const Eigen::Vector2d& pixel : wide ? WideEdgePixels() : EdgePixels()) {
        SCOPED_TRACE("dt " + std::to_string(dt) + (wide ? " wide" : " narrow") + " pixel " +
                     std::to_string(pixel.x()) + "," + std::to_string(pixel.y()));
        Parameters p = AtPixel(scene, pixel, kRangeM, dt);
        if (wide) p.interior << 1.7, -2.3, -0.12, -0.08, -0.025, 5e-4, -3e-4;
        const PixelObservation obs{pixel.x() + 0.4, pixel.y() - 0.25, kSigmaPx};
        const ClockedCollinearityResidual residual(scene.camera, pose, obs);
        const ceres::AutoDiffCostFunction<ClockedTwin, 2, 3, 1, 7, 3, 3, 3, 1> twin(
            new ClockedTwin{scene.camera, pose, obs});
        // dt moves O by up to 750 m at 0.1 s: the whitened residual is then ~1e3 and
        // rounds at ~1e-12; the twin's angle-axis path rounds differently at ~1e-10.
        ExpectMatchesTwin(residual, twin, p.Blocks(), 1e-8, 1e-8, kJacobianFloor);
        ExpectGradientCheckerPasses(residual, p.Blocks(), 1e-6, CheckerOptions(),
                                    kJacobianFloor);
        ++cases;
      }
    }
  }
  EXPECT_EQ(cases, 4 * (5 + 5));
}

TEST(ClockedCollinearityTest, ZeroClockIsThePlainResidualBitForBit) {
  const Scene scene = MakeScene(Eigen::Vector3d(1, 2, 3) * kArcmin, 1e-3,
                                Eigen::Vector3d(2, -3, 5) * kArcsec,
                                Eigen::Vector3d(1.5, -2.0, 0.7));
  const MeasuredPose pose = Moving(scene.pose);
  const Parameters p = AtPixel(scene, Eigen::Vector2d(10, 11000), kRangeM, 0.0);
  const PixelObservation obs{12.0, 10990.0, kSigmaPx};
  const ClockedCollinearityResidual clocked(scene.camera, pose, obs);
  const CollinearityResidual plain(scene.camera, pose, obs);
  const Evaluation a = EvaluateAll(clocked, p.Blocks());
  std::vector<const double*> six = p.Blocks();
  six.pop_back();
  const Evaluation b = EvaluateAll(plain, six);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_EQ(a.residuals, b.residuals);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(a.jacobians[k], b.jacobians[k]) << "block " << k;
}

TEST(ClockedCollinearityTest, PartialJacobianRequestsMatchFullOnes) {
  const Scene scene = MakeScene(Eigen::Vector3d(1, 2, 3) * kArcmin, 1e-3,
                                Eigen::Vector3d(2, -3, 5) * kArcsec,
                                Eigen::Vector3d(1.5, -2.0, 0.7));
  const MeasuredPose pose = Moving(scene.pose);
  const Parameters p = AtPixel(scene, Eigen::Vector2d(5000, 300), kRangeM, 4e-3);
  const ClockedCollinearityResidual residual(scene.camera, pose, {5001.0, 299.0, kSigmaPx});
  const Evaluation full = EvaluateAll(residual, p.Blocks());
  for (int k = 0; k < 7; ++k) {
    RowMajorMatrix j = RowMajorMatrix::Zero(2, residual.parameter_block_sizes()[k]);
    double* jacobians[7] = {nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr};
    jacobians[k] = j.data();
    Eigen::Vector2d r;
    ASSERT_TRUE(residual.Evaluate(p.Blocks().data(), r.data(), jacobians));
    EXPECT_EQ(r, full.residuals);
    EXPECT_EQ(j, full.jacobians[k]) << "block " << k;
  }
}

TEST(ClockedCollinearityTest, ShiftedPoseFollowsAConstantMotionExactly) {
  // Constant rate and velocity (no second-order terms): the shifted pose is the motion
  // itself, C(dt) = C Exp(rate dt), O(dt) = O + v dt, for any dt.
  MeasuredPose pose;
  pose.c_je_measured = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized())
                           .toRotationMatrix();
  pose.position_m = Eigen::Vector3d(4e6, 3e6, 4.2e6);
  pose.velocity_mps = Eigen::Vector3d(1e3, -7e3, 2e3);
  pose.rate_rad_s = Eigen::Vector3d(0.0, 1e-3, 0.0);
  const MeasuredPose moved = ShiftedPose(pose, 2.0);
  const Eigen::Matrix3d expected =
      pose.c_je_measured * Eigen::AngleAxisd(2e-3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_LT((moved.c_je_measured - expected).norm(), 1e-15);
  EXPECT_LT((moved.position_m - Eigen::Vector3d(4.002e6, 2.986e6, 4.204e6)).norm(), 1e-8);
  const MeasuredPose same = ShiftedPose(pose, 0.0);
  EXPECT_EQ(same.c_je_measured, pose.c_je_measured);
  EXPECT_EQ(same.position_m, pose.position_m);
}

}  // namespace
}  // namespace testing
}  // namespace boresight
