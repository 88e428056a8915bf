// The collinearity residual with its interior-orientation block: against the autodiff
// twin (tests/residuals/collinearity_twin.h, FLIGHT-DATA.md's formulas written out) and
// ceres::GradientChecker on a wide-field edge-case set (60 deg diagonal field, corner
// distortion 5 % of the radius; theta 0 / 1e-6 / 10' / 1 deg; near-zero depth); the
// piece J_x_d against numerical differences; DirectionOfPixel against ProjectPoint over
// the whole frame; and the pinhole case bit for bit against a copy of the residual as
// it was before the interior block (LegacyPinholeResidual below).
#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "ba/geometry/rotation.h"
#include "residuals/collinearity_residual.h"
#include "tests/residuals/collinearity_twin.h"
#include "tests/residuals/residual_test_util.h"

namespace boresight {
namespace testing {
namespace {

const Eigen::Vector3d kPositionCorrection(1.5, -2.0, 0.7);  // m
constexpr double kRangeM = 690e3;
constexpr double kSigmaPx = 0.3;
const Eigen::Vector2d kMeasurementOffset(0.4, -0.25);
// As in collinearity_test.cc; the interior block adds 1/sigma = 3.3 (dcx, dcy) and
// f_px/sigma x (r2 ... r2^3 x, 2 x y, r2 + 2 x^2) ~ 1e2 - 1e4 (k1 ... p2) at the corners.
constexpr double kJacobianFloor = 1.0;
constexpr double kCheckerPrecision = 1e-6;

// Barrel distortion of a wide-angle lens: at the pinhole corner radius tan 30 deg the
// radial displacement is -4.98 % of the radius (k1 r2 + k2 r2^2 + k3 r2^3 with r2 = 1/3),
// -5.7 % at the distorted frame corner; decentering a few 1e-4.
InteriorVector WideInterior() {
  return (InteriorVector() << 1.7, -2.3, -0.12, -0.08, -0.025, 5e-4, -3e-4).finished();
}

ceres::NumericDiffOptions CheckerOptions() {
  ceres::NumericDiffOptions options;
  options.ridders_relative_initial_step_size = 1e-5;  // see collinearity_test.cc
  return options;
}

// The largest per-block NormRelativeError(floor) between the analytic Jacobians and
// GradientChecker's Ridders ones (the figure ExpectGradientCheckerPasses bounds).
double CheckerDisagreement(const ceres::CostFunction& cost,
                           const std::vector<const double*>& parameters,
                           const ceres::NumericDiffOptions& options) {
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  const ceres::GradientChecker checker(&cost, no_manifolds, options);
  ceres::GradientChecker::ProbeResults results;
  checker.Probe(parameters.data(), 1.0, &results);
  double worst = 0.0;
  for (size_t k = 0; k < results.jacobians.size(); ++k)
    worst =
        std::max(worst, NormRelativeError(results.jacobians[k],
                                          results.numeric_jacobians[k], kJacobianFloor));
  return worst;
}

struct Parameters {
  Parameters(const Scene& s, const InteriorVector& i, const Eigen::Vector3d& p)
      : theta(s.theta),
        focal_rel(s.focal_rel),
        interior(i),
        delta(s.delta),
        position_correction(s.position_correction),
        point(p) {}
  std::vector<const double*> Blocks() const {
    return {theta.data(),
            &focal_rel,
            interior.data(),
            delta.data(),
            position_correction.data(),
            point.data()};
  }
  Eigen::Vector3d theta;
  double focal_rel;
  InteriorVector interior;
  Eigen::Vector3d delta;
  Eigen::Vector3d position_correction;
  Eigen::Vector3d point;
};

// The point the scene's true camera (with `interior`) sees at `pixel`.
Eigen::Vector3d PointAtDistortedPixel(const Scene& scene, const InteriorVector& interior,
                                      const Eigen::Vector2d& pixel) {
  Eigen::Vector3d dir_k;
  std::string error;
  EXPECT_TRUE(
      DirectionOfPixel(scene.camera, scene.focal_rel, interior, pixel, &dir_k, &error))
      << error;
  return scene.PointInDirection(dir_k, kRangeM);
}

TEST(CollinearityInteriorTest, WideFieldCornerDistortionIsFivePercent) {
  const BrownConrady d = DistortionOf(WideInterior().data());
  const double r = WideCornerRadius();
  const Eigen::Vector2d corner(r / std::sqrt(2.0), r / std::sqrt(2.0));
  const double ratio = d.Displacement(corner).norm() / r;
  EXPECT_GT(ratio, 0.049);
  EXPECT_LT(ratio, 0.051);
  std::string why;
  EXPECT_TRUE(IsInvertibleOver(d, 1.1 * r, &why)) << why;
}

TEST(CollinearityInteriorTest, MatchesTwinAndGradientCheckerOnWideFieldEdgeCases) {
  int cases = 0;
  double worst_value = 0.0, worst_jacobian = 0.0, worst_checker = 0.0;
  for (const Eigen::Vector3d& theta : EdgeThetas()) {
    for (const Eigen::Vector3d& delta : EdgeDeltas()) {
      for (double focal_rel : {0.0, 2.5e-3}) {
        const Scene scene =
            MakeScene(theta, focal_rel, delta, kPositionCorrection, WideFieldCamera());
        for (const Eigen::Vector2d& pixel : WideEdgePixels()) {
          SCOPED_TRACE("theta " + Describe(theta) + " delta " + Describe(delta) + " df " +
                       std::to_string(focal_rel) + " pixel " + std::to_string(pixel.x()) +
                       "," + std::to_string(pixel.y()));
          const Parameters p(scene, WideInterior(),
                             PointAtDistortedPixel(scene, WideInterior(), pixel));
          const PixelObservation obs{pixel.x() + kMeasurementOffset.x(),
                                     pixel.y() + kMeasurementOffset.y(), kSigmaPx};
          const CollinearityResidual residual(scene.camera, scene.pose, obs);
          const auto twin = MakeTwin(scene.camera, scene.pose, obs);
          // Values: whitened px of a ~2e3 px pixel, rounding ~1e-12.
          ExpectMatchesTwin(residual, *twin, p.Blocks(), 1e-9, 1e-9, kJacobianFloor);
          ExpectGradientCheckerPasses(residual, p.Blocks(), kCheckerPrecision,
                                      CheckerOptions(), kJacobianFloor);
          worst_checker = std::max(
              worst_checker, CheckerDisagreement(residual, p.Blocks(), CheckerOptions()));
          const Evaluation a = EvaluateAll(residual, p.Blocks());
          const Evaluation t = EvaluateAll(*twin, p.Blocks());
          worst_value =
              std::max(worst_value, (a.residuals - t.residuals).cwiseAbs().maxCoeff());
          for (size_t k = 0; k < a.jacobians.size(); ++k)
            worst_jacobian = std::max(
                worst_jacobian,
                NormRelativeError(a.jacobians[k], t.jacobians[k], kJacobianFloor));
          // DirectionOfPixel placed the point: the residual is the measurement offset.
          EXPECT_NEAR(a.residuals[0], -kMeasurementOffset.x() / kSigmaPx, 1e-6);
          EXPECT_NEAR(a.residuals[1], -kMeasurementOffset.y() / kSigmaPx, 1e-6);
          ++cases;
        }
      }
    }
  }
  EXPECT_EQ(cases, 13 * 2 * 2 * 5);
  std::printf(
      "[ measured ] wide field: twin values %.3g (whitened px), twin Jacobians %.3g, "
      "GradientChecker %.3g (relative per block)\n",
      worst_value, worst_jacobian, worst_checker);
}

TEST(CollinearityInteriorTest, NarrowCameraWithDistortionMatchesTwin) {
  // Our 12000 px camera (corner radius 0.038) with a mild distortion, all five pixels.
  const InteriorVector interior =
      (InteriorVector() << -0.6, 0.9, -2e-2, 0.3, -4.0, 2e-5, -1e-5).finished();
  const Scene scene = MakeScene(Eigen::Vector3d(1, -2, 3) * kArcmin, 2.5e-3,
                                Eigen::Vector3d(2, -3, 5) * kArcsec, kPositionCorrection);
  for (const Eigen::Vector2d& pixel : EdgePixels()) {
    const Parameters p(scene, interior, PointAtDistortedPixel(scene, interior, pixel));
    const PixelObservation obs{pixel.x() + 0.4, pixel.y() - 0.25, kSigmaPx};
    const CollinearityResidual residual(scene.camera, scene.pose, obs);
    const auto twin = MakeTwin(scene.camera, scene.pose, obs);
    ExpectMatchesTwin(residual, *twin, p.Blocks(), 1e-9, 1e-9, kJacobianFloor);
    ExpectGradientCheckerPasses(residual, p.Blocks(), kCheckerPrecision, CheckerOptions(),
                                kJacobianFloor);
  }
}

TEST(CollinearityInteriorTest, NearZeroDepthWithDistortionMatchesTwin) {
  // Far outside the frame the distortion polynomial grows like r^7 (r = tan(angle) up to
  // 6e4 at 89.999 deg): values are compared relative to the residual itself, Jacobians
  // relative per block, with the conditioning 1/cos(angle) of d3's cancellation.
  const Scene scene = MakeScene(Eigen::Vector3d(10, -10, 10) * kArcmin, 2.5e-3,
                                Eigen::Vector3d(2, -3, 5) * kArcsec, kPositionCorrection,
                                WideFieldCamera());
  double worst_checker = 0.0;
  for (double angle_deg : {45.0, 80.0, 89.0, 89.9, 89.999}) {
    SCOPED_TRACE("angle " + std::to_string(angle_deg));
    const double angle = angle_deg * kDeg;
    const Eigen::Vector3d dir_k(std::sin(angle) * 0.6, std::sin(angle) * 0.8,
                                -std::cos(angle));
    const Parameters p(scene, WideInterior(), scene.PointInDirection(dir_k, kRangeM));
    const Eigen::Vector2d pixel = scene.PixelOfDirection(dir_k);
    const PixelObservation obs{pixel.x() + 0.4, pixel.y() - 0.25, kSigmaPx};
    const CollinearityResidual residual(scene.camera, scene.pose, obs);
    const auto twin = MakeTwin(scene.camera, scene.pose, obs);
    const Evaluation e = EvaluateAll(residual, p.Blocks());
    ASSERT_TRUE(e.ok);
    const double conditioning = 1.0 / std::cos(angle);
    ExpectMatchesTwin(residual, *twin, p.Blocks(),
                      1e-14 * e.residuals.cwiseAbs().maxCoeff() * conditioning,
                      1e-12 * conditioning, kJacobianFloor);
    ceres::NumericDiffOptions options = CheckerOptions();
    options.ridders_relative_initial_step_size *= std::cos(angle);
    ExpectGradientCheckerPasses(residual, p.Blocks(), 5e-4, options, kJacobianFloor);
    worst_checker =
        std::max(worst_checker, CheckerDisagreement(residual, p.Blocks(), options));
  }
  std::printf("[ measured ] near-zero depth with distortion: GradientChecker %.3g\n",
              worst_checker);
}

// s J_x_d of NormalisedCoordinates against central differences of x(d) = (-d1/d3,
// d2/d3) (4th order, step 1e-6 |d|: truncation ~1e-24, rounding ~1e-10 relative).
TEST(CollinearityInteriorTest, JacobianPieceJxdMatchesNumericalDifferences) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto x_of = [](const Eigen::Vector3d& d) {
    return Eigen::Vector2d(-d.x() / d.z(), d.y() / d.z());
  };
  for (int n = 0; n < 200; ++n) {
    const Eigen::Vector3d d(u(rng), u(rng), -0.2 - std::abs(u(rng)));
    Eigen::Matrix<double, 2, 3> j;
    const Eigen::Vector2d x = NormalisedCoordinates(d, 1.0, &j);
    EXPECT_LT((x - x_of(d)).norm(), 1e-15 * x.norm());  // d1 (1/d3) vs d1 / d3
    Eigen::Matrix<double, 2, 3> numeric;
    const double h = 1e-6 * d.norm();
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[i] = h;
      numeric.col(i) =
          (8.0 * (x_of(d + e) - x_of(d - e)) - (x_of(d + 2 * e) - x_of(d - 2 * e))) /
          (12.0 * h);
    }
    EXPECT_LT((j - numeric).norm(), 1e-8 * j.norm()) << "d " << d.transpose();
    // The scaled piece is the unscaled one times s, to rounding.
    Eigen::Matrix<double, 2, 3> js;
    NormalisedCoordinates(d, 7.5e4, &js);
    EXPECT_LT((js - 7.5e4 * j).norm(), 1e-15 * js.norm());
  }
}

// Pixel -> DirectionOfPixel -> ProjectPoint over a 33 x 25 grid of the wide frame (its
// corners included), for the wide lens and for a pincushion one: the pixel comes back.
TEST(CollinearityInteriorTest, DirectionOfPixelRoundTripsOverTheFrame) {
  const PinholeCamera camera = [] {
    PinholeCamera c = WideFieldCamera();
    c.c_ek_model.setIdentity();  // K = E = J: the direction is the point
    return c;
  }();
  const MeasuredPose pose;  // identity, at the origin
  const InteriorVector pincushion =
      (InteriorVector() << -3.1, 0.8, 0.09, 0.02, 0.01, -4e-4, 6e-4).finished();
  double worst = 0.0;
  for (const InteriorVector& interior : {WideInterior(), pincushion}) {
    for (double focal_rel : {0.0, -3e-3}) {
      for (int i = 0; i <= 32; ++i) {
        for (int j = 0; j <= 24; ++j) {
          const Eigen::Vector2d pixel((kWideCols - 1) * i / 32.0,
                                      (kWideRows - 1) * j / 24.0);
          Eigen::Vector3d dir_k;
          std::string error;
          ASSERT_TRUE(
              DirectionOfPixel(camera, focal_rel, interior, pixel, &dir_k, &error))
              << error;
          EXPECT_NEAR(dir_k.norm(), 1.0, 1e-15);
          Eigen::Vector2d back;
          ASSERT_TRUE(ProjectPoint(camera, pose, Eigen::Vector3d::Zero(), focal_rel,
                                   interior, Eigen::Vector3d::Zero(),
                                   Eigen::Vector3d::Zero(), 1e3 * dir_k, &back));
          const double error_px = (back - pixel).norm();
          EXPECT_LT(error_px, 1e-6) << "pixel " << pixel.transpose();
          worst = std::max(worst, error_px);
        }
      }
    }
  }
  std::printf("[ measured ] DirectionOfPixel -> ProjectPoint round trip: max %.3g px\n",
              worst);
}

TEST(CollinearityInteriorTest, DirectionOfPixelBeyondAFoldIsRefusedNamingCoefficients) {
  // k1 = -0.5: r (1 - 0.5 r^2) peaks at r = 0.816, xd = 0.544; the frame corner is at
  // xd ~ 0.577 (pinhole radius), beyond it.
  InteriorVector folding = InteriorVector::Zero();
  folding[kInteriorDistortion] = -0.5;
  Eigen::Vector3d dir_k;
  std::string error;
  EXPECT_FALSE(DirectionOfPixel(WideFieldCamera(), 0.0, folding,
                                Eigen::Vector2d(kWideCols - 1, kWideRows - 1), &dir_k,
                                &error));
  EXPECT_NE(error.find("k1=-0.5, k2=0, k3=0, p1=0, p2=0"), std::string::npos) << error;
  EXPECT_NE(error.find("pixel (4095"), std::string::npos) << error;
  // Inside the fold the same camera is fine.
  EXPECT_TRUE(DirectionOfPixel(WideFieldCamera(), 0.0, folding,
                               Eigen::Vector2d(2047.5 + 1000, 1535.5), &dir_k, &error))
      << error;
}

// ---------------------------------------------------------------------------------------
// The residual as it was before the interior block (commit d22b946), copied verbatim
// apart from the names: the pinhole case of the new residual must equal it bit for bit.
class LegacyRotation {
 public:
  explicit LegacyRotation(const Eigen::Vector3d& v) : v_(v) {
    const double t2 = v.squaredNorm();
    if (t2 < 1e-4 * 1e-4) {
      a_ = 1.0 - t2 / 6.0 + t2 * t2 / 120.0;
      b_ = 0.5 - t2 / 24.0 + t2 * t2 / 720.0;
      c_ = 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0;
    } else {
      const double t = std::sqrt(t2);
      const double s = std::sin(t), co = std::cos(t);
      a_ = s / t;
      b_ = (1.0 - co) / t2;
      c_ = (t - s) / (t2 * t);
    }
  }
  Eigen::Vector3d Rotate(const Eigen::Vector3d& x) const { return Apply(x, a_, b_); }
  Eigen::Vector3d RotateInverse(const Eigen::Vector3d& x) const {
    return Apply(x, -a_, b_);
  }
  Eigen::Vector3d LeftJacobian(const Eigen::Vector3d& x) const {
    return Apply(x, b_, c_);
  }
  Eigen::Vector3d LeftJacobianTranspose(const Eigen::Vector3d& x) const {
    return Apply(x, -b_, c_);
  }

 private:
  Eigen::Vector3d Apply(const Eigen::Vector3d& x, double p, double q) const {
    const Eigen::Vector3d vx = v_.cross(x);
    return x + p * vx + q * v_.cross(vx);
  }
  Eigen::Vector3d v_;
  double a_, b_, c_;
};

void LegacyStoreRows(const Eigen::Vector3d& row0, const Eigen::Vector3d& row1,
                     double* jacobian) {
  jacobian[0] = row0.x();
  jacobian[1] = row0.y();
  jacobian[2] = row0.z();
  jacobian[3] = row1.x();
  jacobian[4] = row1.y();
  jacobian[5] = row1.z();
}

class LegacyPinholeResidual final : public ceres::SizedCostFunction<2, 3, 1, 3, 3, 3> {
 public:
  enum Block { kTheta = 0, kFocal = 1, kAttitude = 2, kPosition = 3, kPoint = 4 };
  LegacyPinholeResidual(const PinholeCamera& camera, const MeasuredPose& pose,
                        const PixelObservation& observation)
      : c_ke_model_(camera.c_ek_model.transpose()),
        c_ej_measured_(pose.c_je_measured.transpose()),
        position_m_(pose.position_m) {
    scale_ = camera.focal_m / (camera.pixel_m * observation.sigma_px);
    col_offset_ = (camera.cx_px - observation.col_px) / observation.sigma_px;
    row_offset_ = (camera.cy_px - observation.row_px) / observation.sigma_px;
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Map<const Eigen::Vector3d> theta(parameters[kTheta]);
    const double focal_rel = parameters[kFocal][0];
    const Eigen::Map<const Eigen::Vector3d> delta(parameters[kAttitude]);
    const Eigen::Map<const Eigen::Vector3d> position_correction(parameters[kPosition]);
    const Eigen::Map<const Eigen::Vector3d> point(parameters[kPoint]);

    const LegacyRotation exp_theta(theta);
    const LegacyRotation exp_delta(delta);
    const Eigen::Vector3d w_j = point - position_m_ - position_correction;
    const Eigen::Vector3d a = c_ej_measured_ * w_j;
    const Eigen::Vector3d b = exp_delta.RotateInverse(a);
    const Eigen::Vector3d c = exp_theta.Rotate(b);
    const Eigen::Vector3d d_k = c_ke_model_ * c;
    if (!IsInFront(d_k)) return false;

    const double inv_d3 = 1.0 / d_k.z();
    const double x = d_k.x() * inv_d3;
    const double y = d_k.y() * inv_d3;
    const double k = scale_ * (1.0 + focal_rel);
    residuals[0] = col_offset_ - k * x;
    residuals[1] = row_offset_ + k * y;
    if (jacobians == nullptr) return true;

    if (jacobians[kFocal] != nullptr) {
      jacobians[kFocal][0] = -scale_ * x;
      jacobians[kFocal][1] = scale_ * y;
    }
    const bool need_b = jacobians[kAttitude] != nullptr ||
                        jacobians[kPosition] != nullptr || jacobians[kPoint] != nullptr;
    if (jacobians[kTheta] == nullptr && !need_b) return true;

    const double g = k * inv_d3;
    const Eigen::Vector3d r_d0(-g, 0.0, g * x);
    const Eigen::Vector3d r_d1(0.0, g, -g * y);
    const Eigen::Vector3d r_c0 = c_ke_model_.transpose() * r_d0;
    const Eigen::Vector3d r_c1 = c_ke_model_.transpose() * r_d1;
    if (jacobians[kTheta] != nullptr) {
      LegacyStoreRows(-exp_theta.LeftJacobianTranspose(r_c0.cross(c)),
                      -exp_theta.LeftJacobianTranspose(r_c1.cross(c)), jacobians[kTheta]);
    }
    if (!need_b) return true;

    const Eigen::Vector3d r_b0 = exp_theta.RotateInverse(r_c0);
    const Eigen::Vector3d r_b1 = exp_theta.RotateInverse(r_c1);
    if (jacobians[kAttitude] != nullptr) {
      LegacyStoreRows(exp_delta.LeftJacobian(r_b0.cross(b)),
                      exp_delta.LeftJacobian(r_b1.cross(b)), jacobians[kAttitude]);
    }
    if (jacobians[kPosition] != nullptr || jacobians[kPoint] != nullptr) {
      const Eigen::Vector3d r_w0 = c_ej_measured_.transpose() * exp_delta.Rotate(r_b0);
      const Eigen::Vector3d r_w1 = c_ej_measured_.transpose() * exp_delta.Rotate(r_b1);
      if (jacobians[kPosition] != nullptr)
        LegacyStoreRows(-r_w0, -r_w1, jacobians[kPosition]);
      if (jacobians[kPoint] != nullptr) LegacyStoreRows(r_w0, r_w1, jacobians[kPoint]);
    }
    return true;
  }

 private:
  Eigen::Matrix3d c_ke_model_;
  Eigen::Matrix3d c_ej_measured_;
  Eigen::Vector3d position_m_;
  double scale_;
  double col_offset_;
  double row_offset_;
};

// Random cameras, poses, parameters and points: angles log-uniform 1e-9 .. 0.3 rad (both
// sides of the 1e-4 series branch), fields up to 40 deg off the axis, any sigma.
TEST(CollinearityInteriorTest, PinholeCaseIsBitIdenticalToTheResidualBeforeIt) {
  std::mt19937_64 rng(20240613);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> log_angle(std::log(1e-9), std::log(0.3));
  auto angle_vector = [&] {
    Eigen::Vector3d v(u(rng), u(rng), u(rng));
    return Eigen::Vector3d(v.normalized() * std::exp(log_angle(rng)));
  };
  int compared = 0;
  for (int n = 0; n < 20000; ++n) {
    PinholeCamera camera;
    camera.c_ek_model = ExpRotation(Eigen::Vector3d(u(rng), u(rng), u(rng)) * 3.0);
    camera.focal_m = 0.01 + 2.0 * std::abs(u(rng));
    camera.pixel_m = 3e-6 + 1e-5 * std::abs(u(rng));
    camera.cx_px = 6000.0 * (1.0 + u(rng));
    camera.cy_px = 6000.0 * (1.0 + u(rng));
    MeasuredPose pose;
    pose.c_je_measured = ExpRotation(Eigen::Vector3d(u(rng), u(rng), u(rng)) * 3.0);
    pose.position_m = 7e6 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const PixelObservation obs{12000.0 * (1.0 + u(rng)), 12000.0 * (1.0 + u(rng)),
                               0.05 + std::abs(u(rng))};
    const Eigen::Vector3d theta = angle_vector(), delta = angle_vector();
    const double focal_rel = 1e-2 * u(rng);
    const Eigen::Vector3d dr = 10.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    // A point in front of the true camera, up to 40 deg off its axis.
    const Eigen::Vector3d dir_k =
        Eigen::Vector3d(0.84 * u(rng), 0.84 * u(rng), -1.0).normalized();
    const Eigen::Matrix3d c_jk = pose.c_je_measured * ExpRotation(delta) *
                                 (ExpRotation(-theta) * camera.c_ek_model);
    const Eigen::Vector3d point =
        pose.position_m + dr + (1e3 + 1e6 * std::abs(u(rng))) * (c_jk * dir_k);
    const InteriorVector interior = InteriorVector::Zero();

    const CollinearityResidual now(camera, pose, obs);
    const LegacyPinholeResidual before(camera, pose, obs);
    const double* blocks_now[6] = {theta.data(), &focal_rel, interior.data(),
                                   delta.data(), dr.data(),  point.data()};
    const double* blocks_before[5] = {theta.data(), &focal_rel, delta.data(), dr.data(),
                                      point.data()};
    double r_now[2], r_before[2];
    double j_now[6][14], j_before[5][6];
    double* jac_now[6] = {j_now[0], j_now[1], j_now[2], j_now[3], j_now[4], j_now[5]};
    double* jac_before[5] = {j_before[0], j_before[1], j_before[2], j_before[3],
                             j_before[4]};
    const bool ok_before = before.Evaluate(blocks_before, r_before, jac_before);
    // Both with the interior Jacobian requested and, as Ceres asks for a held block,
    // without it.
    for (bool held : {false, true}) {
      jac_now[2] = held ? nullptr : j_now[2];
      ASSERT_EQ(now.Evaluate(blocks_now, r_now, jac_now), ok_before);
      if (!ok_before) continue;
      ASSERT_EQ(r_now[0], r_before[0]) << n;
      ASSERT_EQ(r_now[1], r_before[1]) << n;
      const int map[5] = {0, 1, 3, 4, 5};
      for (int k = 0; k < 5; ++k) {
        const int size = k == 1 ? 2 : 6;
        for (int e = 0; e < size; ++e)
          ASSERT_EQ(j_now[map[k]][e], j_before[k][e]) << "case " << n << " block " << k;
      }
      ++compared;
    }
    // Residual only (no Jacobians).
    if (ok_before) {
      ASSERT_TRUE(now.Evaluate(blocks_now, r_now, nullptr));
      ASSERT_EQ(r_now[0], r_before[0]);
      ASSERT_EQ(r_now[1], r_before[1]);
    }
    // ProjectPoint with zero interior against the pinhole overload.
    Eigen::Vector2d p_now(-1, -1), p_before(-2, -2);
    const bool in_now =
        ProjectPoint(camera, pose, theta, focal_rel, interior, delta, dr, point, &p_now);
    const bool in_before =
        ProjectPoint(camera, pose, theta, focal_rel, delta, dr, point, &p_before);
    ASSERT_EQ(in_now, in_before);
    if (in_now) {
      ASSERT_EQ(p_now.x(), p_before.x()) << n;
      ASSERT_EQ(p_now.y(), p_before.y()) << n;
    }
  }
  EXPECT_GT(compared, 2 * 19000);
}

}  // namespace
}  // namespace testing
}  // namespace boresight
