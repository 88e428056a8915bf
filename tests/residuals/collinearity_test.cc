// CollinearityResidual against its autodiff twin (tests/residuals/collinearity_twin.h,
// written from ceres/rotation.h with no call into the analytic code), against
// ceres::GradientChecker, on the edge-case set:
// image centre and corners, theta 0 / 1e-6 / 10' / 1 deg, delta 0 / a few arcsec, a point
// at 670 km, near-zero depth, and points on or behind the camera plane.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "residuals/collinearity_residual.h"
#include "tests/residuals/collinearity_twin.h"
#include "tests/residuals/residual_test_util.h"

namespace boresight {
namespace testing {
namespace {

// Parameters of the scene's truth, in block order; the interior orientation is the
// pinhole's (tests/residuals/collinearity_interior_test.cc covers the others).
struct Parameters {
  explicit Parameters(const Scene& s, const Eigen::Vector3d& p)
      : theta(s.theta),
        focal_rel(s.focal_rel),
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
  InteriorVector interior = InteriorVector::Zero();
  Eigen::Vector3d delta;
  Eigen::Vector3d position_correction;
  Eigen::Vector3d point;
};

const Eigen::Vector3d kPositionCorrection(1.5, -2.0, 0.7);  // m
constexpr double kRangeM = 690e3;
constexpr double kSigmaPx = 0.3;
// The measurement is off the true pixel, so residuals are not zero.
const Eigen::Vector2d kMeasurementOffset(0.4, -0.25);
// Typical block sizes (whitened px per unit): theta, delta 7e5 /rad, df 2e4 at the
// corners (0 at the centre: rounding noise ~1e-10 there), dR and P 1 /m. The floor is
// the smallest of these, so every non-zero block is still compared relative to itself.
constexpr double kJacobianFloor = 1.0;
// Ridders differences on P (|P| ~ 6e6 m) and dR (~1 m, but P - R* rounds at ~1e-9 m).
constexpr double kCheckerPrecision = 1e-6;

// Ridders starts at 32 x (relative step) x |x|; the default 1e-2 would move P by 1300 km,
// behind the camera. 1e-5 starts P at ~1.3 km and theta at ~3e-4 rad.
ceres::NumericDiffOptions CheckerOptions() {
  ceres::NumericDiffOptions options;
  options.ridders_relative_initial_step_size = 1e-5;
  return options;
}

TEST(CollinearityResidualTest, MatchesTwinAndGradientCheckerOnEdgeCases) {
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
          const PixelObservation obs{pixel.x() + kMeasurementOffset.x(),
                                     pixel.y() + kMeasurementOffset.y(), kSigmaPx};
          const CollinearityResidual residual(scene.camera, scene.pose, obs);
          const auto twin = MakeTwin(scene.camera, scene.pose, obs);
          // Values: whitened px; the pixel itself is ~1e4, so rounding is ~1e-12.
          ExpectMatchesTwin(residual, *twin, p.Blocks(), 1e-9, 1e-9, kJacobianFloor);
          ExpectGradientCheckerPasses(residual, p.Blocks(), kCheckerPrecision,
                                      CheckerOptions(), kJacobianFloor);

          // At the truth the residual is exactly the measurement offset.
          const Evaluation e = EvaluateAll(residual, p.Blocks());
          EXPECT_NEAR(e.residuals[0], -kMeasurementOffset.x() / kSigmaPx, 1e-6);
          EXPECT_NEAR(e.residuals[1], -kMeasurementOffset.y() / kSigmaPx, 1e-6);
          ++cases;
        }
      }
    }
  }
  EXPECT_EQ(cases, 13 * 2 * 2 * 5);
}

TEST(CollinearityResidualTest, ProjectPointAgreesWithResidual) {
  const Scene scene = MakeScene(Eigen::Vector3d(1, -2, 3) * kArcmin, 2.5e-3,
                                Eigen::Vector3d(2, -3, 5) * kArcsec, kPositionCorrection);
  for (const Eigen::Vector2d& pixel : EdgePixels()) {
    const Parameters p(scene, scene.PointAtPixel(pixel, kRangeM));
    Eigen::Vector2d predicted;
    ASSERT_TRUE(ProjectPoint(scene.camera, scene.pose, p.theta, p.focal_rel, p.delta,
                             p.position_correction, p.point, &predicted));
    EXPECT_LT((predicted - pixel).norm(), 1e-6);  // the scene's truth, ~1e-8 rounding
    const PixelObservation obs{100.0, 200.0, kSigmaPx};
    const CollinearityResidual residual(scene.camera, scene.pose, obs);
    Eigen::Vector2d r;
    ASSERT_TRUE(residual.Evaluate(p.Blocks().data(), r.data(), nullptr));
    EXPECT_LT((kSigmaPx * r + Eigen::Vector2d(100.0, 200.0) - predicted).norm(), 1e-9);
  }
}

TEST(CollinearityResidualTest, NearZeroDepthMatchesTwin) {
  // Points almost in the camera plane but in front: d3 / |d| = -cos(angle). The pixel is
  // far off the sensor (1e8 px at 89.9 deg), so the values are compared relative to it:
  // d3 comes from cancellation between ~1e5 m terms, rounding ~1e-16 |d| / |d3|.
  const Scene scene = MakeScene(Eigen::Vector3d(10, -10, 10) * kArcmin, 2.5e-3,
                                Eigen::Vector3d(2, -3, 5) * kArcsec, kPositionCorrection);
  for (double angle_deg : {80.0, 89.0, 89.9, 89.999}) {
    SCOPED_TRACE("angle " + std::to_string(angle_deg));
    const double angle = angle_deg * kDeg;
    const Eigen::Vector3d dir_k(std::sin(angle) * 0.6, std::sin(angle) * 0.8,
                                -std::cos(angle));
    const Parameters p(scene, scene.PointInDirection(dir_k, kRangeM));
    const Eigen::Vector2d pixel = scene.PixelOfDirection(dir_k);
    const PixelObservation obs{pixel.x() + 0.4, pixel.y() - 0.25, kSigmaPx};
    const CollinearityResidual residual(scene.camera, scene.pose, obs);
    const auto twin = MakeTwin(scene.camera, scene.pose, obs);
    const double pixel_whitened = pixel.norm() / kSigmaPx;
    const double conditioning = 1.0 / std::cos(angle);
    ExpectMatchesTwin(residual, *twin, p.Blocks(), 1e-15 * pixel_whitened * conditioning,
                      1e-12 * conditioning, kJacobianFloor);
    // Ridders' first step must not cross the camera plane: scale it with the depth. The
    // steps on dR (~1 m) then shrink to ~1e-7 m against the ~1e-9 m rounding of
    // P - R* - dR, so the numeric Jacobian itself is good to only ~1e-4 here.
    ceres::NumericDiffOptions options = CheckerOptions();
    options.ridders_relative_initial_step_size *= std::cos(angle);
    ExpectGradientCheckerPasses(residual, p.Blocks(), 5e-4, options, kJacobianFloor);
  }
}

TEST(CollinearityResidualTest, PointOnOrBehindCameraIsRejectedWithoutNan) {
  const Scene scene = MakeScene(Eigen::Vector3d(10, -10, 10) * kArcmin, 0.0,
                                Eigen::Vector3d::Zero(), kPositionCorrection);
  const Eigen::Vector3d centre(0, 0, -1);
  const Eigen::Vector3d point_cases[] = {
      scene.PointInDirection(-centre, kRangeM),                        // behind
      scene.PointInDirection(Eigen::Vector3d(1, 0, 0), kRangeM),       // in the plane
      scene.PointInDirection(Eigen::Vector3d(1, 0, -1e-14), kRangeM),  // below 1e-12
      scene.o_true,                                                    // at O
  };
  const PixelObservation obs{kCentrePx, kCentrePx, kSigmaPx};
  const CollinearityResidual residual(scene.camera, scene.pose, obs);
  const auto twin = MakeTwin(scene.camera, scene.pose, obs);
  for (const Eigen::Vector3d& point : point_cases) {
    const Parameters p(scene, point);
    const double kSentinel = 12345.0;
    Eigen::Vector2d r = Eigen::Vector2d::Constant(kSentinel);
    Evaluation e = EvaluateAll(residual, p.Blocks());
    EXPECT_FALSE(e.ok);
    EXPECT_FALSE(twin->Evaluate(p.Blocks().data(), r.data(), nullptr));
    EXPECT_FALSE(residual.Evaluate(p.Blocks().data(), r.data(), nullptr));
    EXPECT_EQ(r, Eigen::Vector2d::Constant(kSentinel));  // nothing written
    EXPECT_TRUE(e.residuals.allFinite());
    for (const RowMajorMatrix& j : e.jacobians) EXPECT_TRUE(j.allFinite());
    Eigen::Vector2d pixel(kSentinel, kSentinel);
    EXPECT_FALSE(ProjectPoint(scene.camera, scene.pose, p.theta, p.focal_rel, p.delta,
                              p.position_correction, p.point, &pixel));
    EXPECT_EQ(pixel, Eigen::Vector2d::Constant(kSentinel));
  }
}

TEST(CollinearityResidualTest, PartialJacobianRequestsMatchFullOnes) {
  const Scene scene = MakeScene(Eigen::Vector3d(1, 2, 3) * kArcmin, 1e-3,
                                Eigen::Vector3d(2, -3, 5) * kArcsec, kPositionCorrection);
  const Parameters p(scene, scene.PointAtPixel(Eigen::Vector2d(10, 11000), kRangeM));
  const CollinearityResidual residual(scene.camera, scene.pose,
                                      {12.0, 10990.0, kSigmaPx});
  const Evaluation full = EvaluateAll(residual, p.Blocks());
  for (int k = 0; k < 6; ++k) {
    RowMajorMatrix j = RowMajorMatrix::Zero(2, residual.parameter_block_sizes()[k]);
    double* jacobians[6] = {nullptr, nullptr, nullptr, nullptr, nullptr, nullptr};
    jacobians[k] = j.data();
    Eigen::Vector2d r;
    ASSERT_TRUE(residual.Evaluate(p.Blocks().data(), r.data(), jacobians));
    EXPECT_EQ(r, full.residuals);
    EXPECT_EQ(j, full.jacobians[k]) << "block " << k;
  }
}

}  // namespace
}  // namespace testing
}  // namespace boresight
