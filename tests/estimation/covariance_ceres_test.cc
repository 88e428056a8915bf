// ComputeCovariances, every method (dense, sparse, Schur, auto), against
// ceres::Covariance (an independent implementation: sparse QR or SVD of the unscaled
// Jacobian, no Jacobi scaling, no Schur complement) on solved problems of the core: a
// Table 2 calibration, the same with a held angle (ambient covariance through the
// SubsetManifold), and one point's location with the calibration's theta prior; and
// kAuto's fallback when the Schur method cannot run.
#include "ba/estimation/covariance.h"

#include <gtest/gtest.h>

#include <ceres/ceres.h>

#include <algorithm>
#include <iostream>
#include <memory>

#include "ba/calib/calibration_spec.h"
#include "ba/estimation/estimation_problem.h"
#include "ba/estimation/solve.h"
#include "ba/georef/georef.h"
#include "ba/georef/locate.h"
#include "ba/model/units.h"
#include "ba/sim/paper_scenarios.h"
#include "ba/sim/simulator.h"
#include "residuals/collinearity_residual.h"
#include "tests/calib/calib_test_util.h"

namespace boresight {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The tolerance: two factorisations of one matrix whose condition number is kappa agree
// to about kappa * 1e-16 in its weakest directions. Ours work on the Jacobi-scaled
// information, whose kappa these problems measure at ~3e2 (Table 2) and ~1e4 (locate),
// printed and bounded by kMaxScaledCondition; ceres' SPARSE_QR factorises J itself
// (Householder QR does not mind column scales) and agrees with ours to 1e-14..1e-11.
// DENSE_SVD works on the unscaled J, whose J^T J spans radians (1e12 per pixel) and
// metres (1e-1): kappa 6e13..3e15, and its agreement is eps * sqrt(kappa) ~ 2e-10.
// 1e-8 relative covers both with 50x to spare, and still catches any error of the
// algebra (a wrong block, a missing prior, a transposed manifold Jacobian: >= 1e-3).
constexpr double kRelative = 1e-8;
constexpr double kMaxScaledCondition = 1e6;

double RelativeDifference(const Eigen::MatrixXd& got, const Eigen::MatrixXd& expected) {
  return (got - expected).norm() / expected.norm();
}

// Eigenvalue ratio of the Jacobi-scaled (and of the unscaled) information J^T J.
void Conditions(ceres::Problem* problem, double* scaled, double* unscaled) {
  Eigen::MatrixXd h;
  std::vector<std::pair<const double*, int>> first;
  std::string error;
  ASSERT_TRUE(DenseInformation(problem, {}, &h, &first, &error)) << error;
  const Eigen::VectorXd d = h.diagonal().cwiseSqrt().cwiseInverse();
  const Eigen::VectorXd ls =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(d.asDiagonal() * h * d.asDiagonal())
          .eigenvalues();
  const Eigen::VectorXd lu =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(h).eigenvalues();
  *scaled = ls.maxCoeff() / ls.minCoeff();
  *unscaled = lu.maxCoeff() / lu.minCoeff();
}

// ceres::Covariance's ambient covariance of each block (zeros for a constant block).
bool CeresCovariances(ceres::Problem* problem, const std::vector<const double*>& blocks,
                      ceres::CovarianceAlgorithmType algorithm,
                      std::vector<Eigen::MatrixXd>* out) {
  ceres::Covariance::Options options;
  options.algorithm_type = algorithm;
  // No null space is expected (every nuisance block has a prior): DENSE_SVD must invert
  // every eigenvalue, and fail rather than truncate. Its test is on the *unscaled*
  // J^T J, whose eigenvalues span radians (1e12 per pixel) to metres (1e-1): the limit
  // sits below the ~1e-17 reciprocal condition these problems have (printed).
  options.null_space_rank = 0;
  options.min_reciprocal_condition_number = 1e-22;
  std::vector<std::pair<const double*, const double*>> pairs;
  for (const double* b : blocks) pairs.emplace_back(b, b);
  ceres::Covariance covariance(options);
  if (!covariance.Compute(pairs, problem)) return false;
  out->clear();
  for (const double* b : blocks) {
    const int n = problem->ParameterBlockSize(b);
    RowMajor c(n, n);
    if (!covariance.GetCovarianceBlock(b, b, c.data())) return false;
    out->push_back(c);
  }
  return true;
}

// The Table 2 calibration (12 images, 2 markers with priors, focal with its prior),
// built and solved by the core.
void SolvedTable2(const CeresCalibrationOptions& options, EstimationProblem* p) {
  const auto c = testing::Simulated(testing::Table2(), 31, 0);
  std::string error;
  ASSERT_TRUE(BuildProblem(CalibrationSpec(c->data, options), p, &error)) << error;
  SolveReport report;
  ASSERT_TRUE(SolveProblem(p, SolverSettings{}, {}, &report, &error)) << error;
  ASSERT_TRUE(report.converged) << report.termination;
}

// Every method's covariances of `blocks` and of every free point (eliminated by kSchur,
// more blocks for the others) against ceres::Covariance (SPARSE_QR and DENSE_SVD).
// Returns the largest relative difference over blocks, per method, for the report.
void ExpectEveryMethodMatchesCeres(EstimationProblem* p,
                                   const std::vector<const double*>& blocks,
                                   const std::string& what) {
  double scaled = 0.0, unscaled = 0.0;
  Conditions(p->problem(), &scaled, &unscaled);
  std::cout << what << ": condition of J^T J " << unscaled << " unscaled, " << scaled
            << " Jacobi-scaled\n";
  // The tolerance's premise (see kRelative).
  EXPECT_LT(scaled, kMaxScaledCondition) << what;

  std::vector<double*> points = p->EliminatedBlocks();
  ASSERT_FALSE(points.empty());
  std::vector<const double*> all = blocks;
  all.insert(all.end(), points.begin(), points.end());
  std::vector<Eigen::MatrixXd> qr, svd;
  ASSERT_TRUE(CeresCovariances(p->problem(), all, ceres::SPARSE_QR, &qr)) << what;
  ASSERT_TRUE(CeresCovariances(p->problem(), all, ceres::DENSE_SVD, &svd)) << what;
  double ceres_worst = 0.0;
  for (size_t i = 0; i < all.size(); ++i)
    if (qr[i].norm() > 0.0)
      ceres_worst = std::max(ceres_worst, RelativeDifference(svd[i], qr[i]));
  std::cout << what << ": ceres DENSE_SVD vs SPARSE_QR " << ceres_worst << "\n";

  for (CovarianceMethod method : {CovarianceMethod::kDense, CovarianceMethod::kSparse,
                                  CovarianceMethod::kSchur, CovarianceMethod::kAuto}) {
    CovarianceRequest request;
    request.blocks = blocks;
    request.eliminated.assign(points.begin(), points.end());
    request.method = method;
    CovarianceResult result;
    std::string error;
    ASSERT_TRUE(
        ComputeCovariances(p->problem(), request, CovarianceOptions{}, &result, &error))
        << what << " " << CovarianceMethodName(method) << ": " << error;
    // kAuto with blocks to eliminate is the Schur method.
    EXPECT_EQ(result.method,
              method == CovarianceMethod::kAuto ? CovarianceMethod::kSchur : method);
    EXPECT_TRUE(result.eliminated_failure.empty()) << result.eliminated_failure;
    ASSERT_EQ(result.blocks.size(), blocks.size());
    ASSERT_EQ(result.eliminated.size(), points.size());
    std::vector<Eigen::MatrixXd> got = result.blocks;
    got.insert(got.end(), result.eliminated.begin(), result.eliminated.end());
    double worst = 0.0, worst_svd = 0.0;
    for (size_t i = 0; i < all.size(); ++i) {
      ASSERT_EQ(got[i].rows(), qr[i].rows());
      ASSERT_EQ(got[i].cols(), qr[i].cols());
      if (qr[i].norm() == 0.0) {  // a constant block: zeros from both
        EXPECT_EQ(got[i].norm(), 0.0) << what << " block " << i;
        continue;
      }
      const double d = RelativeDifference(got[i], qr[i]);
      worst = std::max(worst, d);
      worst_svd = std::max(worst_svd, RelativeDifference(got[i], svd[i]));
      EXPECT_LT(d, kRelative) << what << " " << CovarianceMethodName(method) << " block "
                              << i << "\n"
                              << got[i] << "\nceres:\n"
                              << qr[i];
    }
    EXPECT_LT(worst_svd, kRelative) << what << " " << CovarianceMethodName(method);
    std::cout << what << ": " << CovarianceMethodName(method)
              << " vs ceres SPARSE_QR max relative difference " << worst
              << ", vs DENSE_SVD " << worst_svd << "\n";
  }
}

TEST(CovarianceCeresTest, EveryMethodMatchesCeresOnTable2Calibration) {
  EstimationProblem p;
  SolvedTable2(CeresCalibrationOptions{}, &p);
  ASSERT_FALSE(::testing::Test::HasFatalFailure());
  ASSERT_TRUE(p.IsFree(p.focal(0)));
  ExpectEveryMethodMatchesCeres(
      &p, {p.theta(0), p.focal(0), p.attitude(3), p.position(5)}, "Table 2");
}

// t3 held: a SubsetManifold on theta. ceres::Covariance::GetCovarianceBlock gives the
// ambient covariance (its Plus Jacobian lifts the tangent one), with zero row and
// column 3; ComputeCovariances says it does the same.
TEST(CovarianceCeresTest, HeldAngleGivesTheAmbientCovarianceOfCeres) {
  CeresCalibrationOptions options;
  options.held = {Eigen::Vector3i(0, 0, 1)};
  EstimationProblem p;
  SolvedTable2(options, &p);
  ASSERT_FALSE(::testing::Test::HasFatalFailure());
  ASSERT_EQ(p.problem()->ParameterBlockTangentSize(p.theta(0)), 2);
  ExpectEveryMethodMatchesCeres(&p, {p.theta(0), p.focal(0), p.attitude(3)},
                                "Table 2, t3 held");
  for (CovarianceMethod method : {CovarianceMethod::kDense, CovarianceMethod::kSchur}) {
    CovarianceRequest request;
    request.blocks = {p.theta(0)};
    for (double* b : p.EliminatedBlocks()) request.eliminated.push_back(b);
    request.method = method;
    CovarianceResult result;
    std::string error;
    ASSERT_TRUE(
        ComputeCovariances(p.problem(), request, CovarianceOptions{}, &result, &error))
        << error;
    const Eigen::MatrixXd& theta = result.blocks[0];
    EXPECT_EQ(theta.row(2).norm(), 0.0) << theta;
    EXPECT_EQ(theta.col(2).norm(), 0.0) << theta;
    EXPECT_GT(theta(0, 0), 0.0);
    EXPECT_GT(theta(1, 1), 0.0);
  }
}

// One object of a Table 3 set located from its two images with the calibration's
// covariance as a Gaussian prior on theta (LocateSpec), the focal and every image's
// corrections with their priors; the point is the one block to eliminate.
void ExpectLocateMatchesCeres(const Eigen::Vector3i& held, const std::string& what) {
  // (tests/georef/georef_test_util.h's SimulateGeoref, which cannot link next to the
  // calibration tests' helpers.)
  ImageSet set;
  SimulationReport truth;
  std::string error;
  ASSERT_TRUE(Simulate(PaperTable3(), 32, 0, &set, &error, &truth)) << error;
  std::vector<CameraCalibrationInput> calibration(1);
  calibration[0].theta_rad = truth.truth.theta_rad;
  calibration[0].focal_m = truth.truth.focal_m;
  CameraCalibrationInput& cal = calibration[0];
  // A calibration's covariance: 3", 3", 20" with correlations (rad^2).
  const Eigen::Vector3d sd(3.0 * kArcsecToRad, 3.0 * kArcsecToRad, 20.0 * kArcsecToRad);
  Eigen::Matrix3d correlation;
  correlation << 1.0, 0.3, -0.2, 0.3, 1.0, 0.4, -0.2, 0.4, 1.0;
  cal.covariance_rad2 = sd.asDiagonal() * correlation * sd.asDiagonal();
  cal.held = held;
  cal.sd_focal_m = 1e-3 * cal.focal_m;
  GeorefContext context;
  ASSERT_TRUE(MakeGeorefContext(set, calibration, &context, &error)) << error;
  const int k = set.PointIndex("O7");
  ASSERT_GE(k, 0);
  std::vector<int> observations;
  for (size_t o = 0; o < set.observations.size(); ++o)
    if (set.observations[o].point == k) observations.push_back(static_cast<int>(o));
  ASSERT_EQ(observations.size(), 2u);
  const Eigen::Vector3d start =
      truth.truth.point_position_j[k] + Eigen::Vector3d(30.0, -20.0, 40.0);
  const LocateOptions options;
  EstimationProblem p;
  ASSERT_TRUE(BuildProblem(
      LocateSpec(context, observations, std::nullopt, start, options), &p, &error))
      << error;
  ASSERT_TRUE(p.spec().cameras[0].theta_prior.has_value());
  ASSERT_TRUE(p.spec().cameras[0].focal_sigma_rel.has_value());
  SolveReport report;
  ASSERT_TRUE(SolveProblem(&p, options.solver, {}, &report, &error)) << error;
  ASSERT_TRUE(report.converged) << report.termination;
  EXPECT_EQ(report.linear_solver, "DENSE_QR");
  ExpectEveryMethodMatchesCeres(
      &p, {p.theta(0), p.focal(0), p.attitude(0), p.position(1)}, what);
}

TEST(CovarianceCeresTest, LocateWithThetaPriorMatchesCeres) {
  ExpectLocateMatchesCeres(Eigen::Vector3i::Zero(), "locate O7");
}

TEST(CovarianceCeresTest, LocateWithThetaPriorAndHeldAngleMatchesCeres) {
  ExpectLocateMatchesCeres(Eigen::Vector3i(0, 0, 1), "locate O7, t3 held");
}

// The Table 2 problem with one more free point, seen in one image only and without a
// height prior: its own information has rank 2, so the Schur method cannot run.
void SolvedTable2WithAPointSeenOnce(EstimationProblem* p, int* extra) {
  const auto c = testing::Simulated(testing::Table2(), 31, 0);
  ProblemSpec spec = CalibrationSpec(c->data, CeresCalibrationOptions{});
  PointSpec point;
  point.name = "X1";
  point.kind = PointSpec::Kind::kFree;
  point.position_m = c->data.points_m[0] + Eigen::Vector3d(150.0, -100.0, 80.0);
  MeasurementSpec m;
  m.camera = 0;
  m.image = 4;
  m.point = static_cast<int>(spec.points.size());
  m.observation = 1000;
  Eigen::Vector2d pixel;
  ASSERT_TRUE(ProjectPoint(spec.cameras[0].pinhole, spec.images[4].pose,
                           Eigen::Vector3d::Zero(), 0.0, Eigen::Vector3d::Zero(),
                           Eigen::Vector3d::Zero(), point.position_m, &pixel));
  m.pixel = PixelObservation{pixel.x() + 0.3, pixel.y() - 0.2, 0.3};
  spec.points.push_back(point);
  spec.measurements.push_back(m);
  *extra = m.point;
  std::string error;
  ASSERT_TRUE(BuildProblem(std::move(spec), p, &error)) << error;
  SolveReport report;
  ASSERT_TRUE(SolveProblem(p, SolverSettings{}, {}, &report, &error)) << error;
  ASSERT_TRUE(report.converged) << report.termination;
}

TEST(CovarianceCeresTest, AutoFallsBackWhenThePointSeenOnceStopsTheSchurMethod) {
  EstimationProblem p;
  int extra = -1;
  SolvedTable2WithAPointSeenOnce(&p, &extra);
  ASSERT_FALSE(::testing::Test::HasFatalFailure());
  CovarianceRequest request;
  request.blocks = {p.theta(0), p.focal(0)};
  for (size_t k = 0; k < p.spec().points.size(); ++k) {
    request.eliminated.push_back(p.point(static_cast<int>(k)));
    request.eliminated_names.push_back("point " + p.spec().points[k].name);
  }
  request.drop_singular = false;
  CovarianceResult result;
  std::string error;
  request.method = CovarianceMethod::kSchur;
  EXPECT_FALSE(
      ComputeCovariances(p.problem(), request, CovarianceOptions{}, &result, &error));
  EXPECT_NE(error.find("rank-deficient information of point X1"), std::string::npos)
      << error;

  // kAuto falls back to the dense method for the angles and says why the points have
  // none; here the whole information is singular too (the point's ray direction), so the
  // fallback refuses as well, as does ceres::Covariance: no number is made up.
  request.method = CovarianceMethod::kAuto;
  error.clear();
  EXPECT_FALSE(
      ComputeCovariances(p.problem(), request, CovarianceOptions{}, &result, &error));
  EXPECT_NE(result.eliminated_failure.find("rank-deficient information of point X1"),
            std::string::npos)
      << result.eliminated_failure;
  EXPECT_NE(error.find("rank-deficient"), std::string::npos) << error;
  std::vector<Eigen::MatrixXd> ceres_cov;
  EXPECT_FALSE(
      CeresCovariances(p.problem(), request.blocks, ceres::SPARSE_QR, &ceres_cov));

  // Dropped on request, the point takes its row pair with it: the angles' covariance is
  // that of the problem without the point, i.e. ceres' on the plain Table 2 problem.
  request.drop_singular = true;
  ASSERT_TRUE(
      ComputeCovariances(p.problem(), request, CovarianceOptions{}, &result, &error))
      << error;
  EXPECT_EQ(result.method, CovarianceMethod::kSchur);
  ASSERT_EQ(result.dropped.size(), 1u);
  EXPECT_EQ(result.dropped[0].first, extra);
  EXPECT_EQ(result.eliminated[extra].size(), 0);
  EstimationProblem plain;
  SolvedTable2(CeresCalibrationOptions{}, &plain);
  ASSERT_FALSE(::testing::Test::HasFatalFailure());
  ASSERT_TRUE(CeresCovariances(plain.problem(), {plain.theta(0), plain.focal(0)},
                               ceres::SPARSE_QR, &ceres_cov));
  // The two solutions are the same point of the same objective (the extra point fits its
  // one pixel exactly and pulls on nothing), up to the solver's convergence (measured
  // 3e-12): the tolerance of the comparisons above holds.
  for (int i = 0; i < 2; ++i) {
    const double d = RelativeDifference(result.blocks[i], ceres_cov[i]);
    EXPECT_LT(d, kRelative) << result.blocks[i] << "\n" << ceres_cov[i];
    std::cout << "point X1 dropped: block " << i << " vs ceres on the problem without it "
              << d << "\n";
  }
}

TEST(CovarianceCeresTest, AutoFallsBackToTheSparseMethodWhenTheReducedSystemIsTooLarge) {
  EstimationProblem p;
  SolvedTable2(CeresCalibrationOptions{}, &p);
  ASSERT_FALSE(::testing::Test::HasFatalFailure());
  CovarianceRequest request;
  request.blocks = {p.theta(0), p.focal(0), p.attitude(3)};
  for (double* b : p.EliminatedBlocks()) request.eliminated.push_back(b);
  CovarianceOptions options;
  options.max_dense_columns = p.ReducedColumns() - 1;  // the Schur method refuses
  CovarianceResult result;
  std::string error;
  ASSERT_TRUE(ComputeCovariances(p.problem(), request, options, &result, &error))
      << error;
  EXPECT_EQ(result.method, CovarianceMethod::kAuto);  // the fallback's mark
  EXPECT_NE(result.eliminated_failure.find("dense limit"), std::string::npos)
      << result.eliminated_failure;
  EXPECT_TRUE(result.eliminated.empty());
  std::vector<Eigen::MatrixXd> expected;
  ASSERT_TRUE(CeresCovariances(p.problem(), request.blocks, ceres::SPARSE_QR, &expected));
  ASSERT_EQ(result.blocks.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i)
    EXPECT_LT(RelativeDifference(result.blocks[i], expected[i]), kRelative)
        << result.blocks[i] << "\n"
        << expected[i];
}

// r = y - 0.5 on a one-parameter block.
struct Offset {
  template <typename T>
  bool operator()(const T* y, T* r) const {
    r[0] = y[0] - 0.5;
    return true;
  }
};

// With no free block every requested block is known exactly: zeros, as covariance.h
// promises and ceres::Covariance gives (an empty parameter-block list would make Ceres
// evaluate every block, constant ones included, and call them rank-deficient), and a
// problem without any block is no crash (a 0x0 information used to read eigenvalues()[0]
// of an empty vector). The empty problem runs in a child process.
TEST(CovarianceCeresTest, AProblemWithoutFreeBlocksGivesZerosLikeCeres) {
  ceres::Problem problem;
  double x[1] = {1.0};
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Offset, 1, 1>(new Offset),
                           nullptr, x);
  problem.SetParameterBlockConstant(x);
  std::vector<Eigen::MatrixXd> expected;
  ASSERT_TRUE(CeresCovariances(&problem, {x}, ceres::SPARSE_QR, &expected));
  EXPECT_EQ(expected[0](0, 0), 0.0);
  for (CovarianceMethod method : {CovarianceMethod::kDense, CovarianceMethod::kSparse,
                                  CovarianceMethod::kSchur, CovarianceMethod::kAuto}) {
    CovarianceRequest request;
    request.blocks = {x};
    request.method = method;
    CovarianceResult result;
    std::string error;
    EXPECT_TRUE(
        ComputeCovariances(&problem, request, CovarianceOptions{}, &result, &error))
        << CovarianceMethodName(method) << ": " << error;
    if (result.blocks.size() == 1) {
      EXPECT_EQ(result.blocks[0](0, 0), 0.0);
    }
  }
  EXPECT_EXIT(
      {
        ceres::Problem empty;
        CovarianceRequest request;
        request.method = CovarianceMethod::kDense;
        CovarianceResult result;
        std::string error;
        ComputeCovariances(&empty, request, CovarianceOptions{}, &result, &error);
        std::exit(0);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace boresight
