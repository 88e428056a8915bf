// Shared pieces of the residual tests: a camera like ours (670 km, 3 m ground pixel,
// 12000 x 12000 px of 7 um, f0 = 1.5633 m), a scene that places a point at a chosen pixel
// under known true corrections, and checks of an analytic cost function against its
// autodiff twin and against ceres::GradientChecker.
#ifndef BORESIGHT_TESTS_RESIDUALS_RESIDUAL_TEST_UTIL_H_
#define BORESIGHT_TESTS_RESIDUALS_RESIDUAL_TEST_UTIL_H_

#include <ceres/cost_function.h>
#include <ceres/numeric_diff_options.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "residuals/observation.h"

namespace boresight {
namespace testing {

constexpr double kArcsec = M_PI / (180.0 * 3600.0);
constexpr double kArcmin = M_PI / (180.0 * 60.0);
constexpr double kDeg = M_PI / 180.0;

constexpr double kAltitudeM = 670e3;
constexpr double kPixelM = 7e-6;
constexpr double kFocalM = kAltitudeM / 3.0 * kPixelM;  // one pixel = 3 m at nadir
constexpr int kSensorPx = 12000;
constexpr double kCentrePx = 0.5 * (kSensorPx - 1);

PinholeCamera OurCamera();

// A wide-field camera for the interior-orientation tests: 4096 x 3072 px of 5.5 um with a
// 60 deg diagonal field (the corner pixel centres 30 deg off the axis, pinhole).
constexpr int kWideCols = 4096;
constexpr int kWideRows = 3072;
constexpr double kWidePixelM = 5.5e-6;
constexpr double kWideHalfDiagonalDeg = 30.0;
PinholeCamera WideFieldCamera();
// Normalised radius of the wide camera's corner pixel centres (tan 30 deg).
double WideCornerRadius();
// The wide camera's centre and four corner pixel centres (col, row).
std::vector<Eigen::Vector2d> WideEdgePixels();

// The image centre and the four corner pixel centres (col, row).
std::vector<Eigen::Vector2d> EdgePixels();
// 0, 1e-6 rad, 10 arcmin, 1 deg, each along every axis and as (m, -m, m).
std::vector<Eigen::Vector3d> EdgeThetas();
// 0 and a few arcsec.
std::vector<Eigen::Vector3d> EdgeDeltas();

// One exposure with known true corrections: the measured pose is built so that the true
// camera (C_EK = Exp(-theta) C_EK*, C_JE = C_JE* Exp(delta), O = R* + dR, f = f0 (1 +
// df)) looks at nadir from 670 km at 50 N, pitched by 2.5 deg.
struct Scene {
  PinholeCamera camera;
  MeasuredPose pose;
  Eigen::Vector3d theta = Eigen::Vector3d::Zero();
  double focal_rel = 0.0;
  Eigen::Vector3d delta = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_correction = Eigen::Vector3d::Zero();
  Eigen::Matrix3d c_jk_true;
  Eigen::Vector3d o_true;

  // The point the true camera sees at direction dir_k (O -> P in K) at `range_m`.
  Eigen::Vector3d PointInDirection(const Eigen::Vector3d& dir_k, double range_m) const;
  // The point the true camera sees at pixel (col, row) at `range_m`.
  Eigen::Vector3d PointAtPixel(const Eigen::Vector2d& pixel, double range_m) const;
  // The true pixel of a direction O -> P in K (no in-front check).
  Eigen::Vector2d PixelOfDirection(const Eigen::Vector3d& dir_k) const;
};

Scene MakeScene(const Eigen::Vector3d& theta, double focal_rel,
                const Eigen::Vector3d& delta, const Eigen::Vector3d& position_correction);
// The same scene seen by `camera` instead of OurCamera().
Scene MakeScene(const Eigen::Vector3d& theta, double focal_rel,
                const Eigen::Vector3d& delta, const Eigen::Vector3d& position_correction,
                const PinholeCamera& camera);

using RowMajorMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Evaluation {
  bool ok = false;
  Eigen::VectorXd residuals;
  std::vector<RowMajorMatrix> jacobians;  // one per block, residuals x block size
};

// Evaluates with every Jacobian block requested.
Evaluation EvaluateAll(const ceres::CostFunction& cost,
                       const std::vector<const double*>& parameters);

// The Jacobian measure of these tests: ||a - b||_F / max(||b||_F, floor), per block.
// `floor` (whitened residual per parameter unit) keeps a block that is zero up to
// rounding at this point (d col / d df at the image centre) from turning rounding noise
// into a relative error of 1; callers set it far below the block's typical size.
double NormRelativeError(const RowMajorMatrix& a, const RowMajorMatrix& b,
                         double floor = 0.0);

// Values within value_tol (absolute, whitened units); every Jacobian block within
// jacobian_tol by NormRelativeError against the twin's.
void ExpectMatchesTwin(const ceres::CostFunction& analytic,
                       const ceres::CostFunction& twin,
                       const std::vector<const double*>& parameters, double value_tol,
                       double jacobian_tol, double jacobian_floor = 0.0);

// ceres::GradientChecker (Ridders differences) passes with `relative_precision`. Its test
// is entry-wise relative, which cannot pass for entries that are zero up to rounding
// (e.g. d row / d t3 at the image centre: 1e-11 against 7e5 in the same block). When
// Probe fails only on Jacobian entries, its own numeric Jacobians must then agree with
// the analytic ones by NormRelativeError(floor) within relative_precision, per block.
void ExpectGradientCheckerPasses(const ceres::CostFunction& cost,
                                 const std::vector<const double*>& parameters,
                                 double relative_precision,
                                 const ceres::NumericDiffOptions& options = {},
                                 double floor = 0.0);

std::string Describe(const Eigen::Vector3d& v);

}  // namespace testing
}  // namespace boresight

#endif  // BORESIGHT_TESTS_RESIDUALS_RESIDUAL_TEST_UTIL_H_
