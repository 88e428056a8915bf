// Cramer-Rao bound (see cramer_rao.h): the calibration problem is built exactly as the
// solver builds it, its blocks are set to the truth, and MarginalCovariances gives the
// inverse of J^T J there. For Gaussian residuals J^T J is the Fisher information.
#include "ba/stats/cramer_rao.h"

#include <ceres/ceres.h>
#include <ceres/crs_matrix.h>
#include <Eigen/Dense>

#include "ba/calib/calibration_problem.h"
#include "ba/calib/covariance.h"
#include "ba/geometry/rotation.h"
#include "residuals/prior_residuals.h"

namespace boresight {

void TrueImageCorrections(const std::vector<Exposure>& exposures, const SimTruth& truth,
                          std::vector<Eigen::Vector3d>* attitude_rad,
                          std::vector<Eigen::Vector3d>* position_m) {
  attitude_rad->resize(exposures.size());
  position_m->resize(exposures.size());
  for (size_t i = 0; i < exposures.size(); ++i) {
    const Exposure& e = exposures[i];
    (*attitude_rad)[i] = LogRotation(e.c_je.transpose() * truth.image_c_je[i]);
    (*position_m)[i] = truth.image_position_j[i] - e.position_m;
  }
}

CalibrationTruth TruthOfSimulation(const CalibrationData& data, const SimTruth& truth) {
  const ImageSet& set = *data.set;
  CalibrationTruth t;
  t.theta_rad.assign(set.cameras.size(), truth.theta_rad);
  t.focal_rel.resize(set.cameras.size());
  for (size_t c = 0; c < set.cameras.size(); ++c)
    t.focal_rel[c] = truth.focal_m / set.cameras[c].focal_m - 1.0;
  TrueImageCorrections(data.exposures, truth, &t.attitude_rad, &t.position_m);
  t.point_m = truth.point_position_j;
  return t;
}

bool BuildCalibrationProblemAtTruth(const CalibrationData& data,
                                    const CeresCalibrationOptions& model,
                                    const CalibrationTruth& truth, CalibrationProblem* built,
                                    std::string* error) {
  CeresCalibrationOptions options = model;
  options.robust = RobustLoss::kNone;
  if (!BuildCalibrationProblem(data, options, built, error)) return false;
  CalibrationParameters& p = built->params;
  auto set3 = [](Block3* b, const Eigen::Vector3d& v) { *b = {v.x(), v.y(), v.z()}; };
  for (size_t c = 0; c < p.theta.size(); ++c) {
    set3(&p.theta[c], truth.theta_rad.at(c));
    p.focal[c] = truth.focal_rel.at(c);
  }
  for (size_t i = 0; i < p.attitude.size(); ++i) {
    set3(&p.attitude[i], truth.attitude_rad.at(i));
    set3(&p.position[i], truth.position_m.at(i));
  }
  // Objects (no prior) are not in the problem; their blocks are never touched.
  for (size_t k = 0; k < p.point.size(); ++k)
    if (built->point_used[k]) set3(&p.point[k], truth.point_m.at(k));
  return true;
}

namespace {

BoundSource SourceOf(const ceres::CostFunction* f) {
  if (dynamic_cast<const AttitudePriorResidual*>(f)) return BoundSource::kStarTracker;
  if (dynamic_cast<const PositionPriorResidual*>(f)) return BoundSource::kGps;
  if (dynamic_cast<const PointPriorResidual*>(f)) return BoundSource::kMarkers;
  if (dynamic_cast<const FocalPriorResidual*>(f)) return BoundSource::kFocal;
  return BoundSource::kPixels;  // collinearity or direction measurements
}

}  // namespace

bool CramerRaoTheta(const CalibrationData& data, const CeresCalibrationOptions& model,
                    const CalibrationTruth& truth, std::vector<Eigen::Matrix3d>* covariance,
                    std::string* error) {
  CalibrationProblem built;
  if (!BuildCalibrationProblemAtTruth(data, model, truth, &built, error)) return false;
  CalibrationParameters& p = built.params;
  std::vector<const double*> wanted;
  for (size_t c = 0; c < p.theta.size(); ++c)
    if (built.camera_used[c]) wanted.push_back(p.theta[c].data());
  std::vector<Eigen::MatrixXd> blocks;
  if (!MarginalCovariances(built.problem.get(), wanted, CovarianceOptions{}, &blocks, error))
    return false;
  covariance->clear();
  for (const Eigen::MatrixXd& b : blocks) covariance->push_back(Eigen::Matrix3d(b));
  return true;
}

bool CramerRaoThetaShares(const CalibrationData& data, const CeresCalibrationOptions& model,
                          const CalibrationTruth& truth, BoundShares* shares,
                          std::string* error) {
  CalibrationProblem built;
  if (!BuildCalibrationProblemAtTruth(data, model, truth, &built, error)) return false;
  ceres::Problem& problem = *built.problem;
  double* const theta = built.params.theta[0].data();
  if (!built.camera_used.at(0) || problem.IsParameterBlockConstant(theta)) {
    *error = "bound: camera 0 has no free angle";
    return false;
  }
  ceres::Problem::EvaluateOptions eval;
  std::vector<double*> all;
  problem.GetParameterBlocks(&all);
  int n = 0, theta_first = -1;
  for (double* b : all) {
    if (problem.IsParameterBlockConstant(b)) continue;
    if (b == theta) theta_first = n;
    eval.parameter_blocks.push_back(b);
    n += problem.ParameterBlockTangentSize(b);
  }
  if (n > CovarianceOptions{}.max_dense_columns) {
    *error = "bound: " + std::to_string(n) + " parameters, too many for the dense split";
    return false;
  }
  std::vector<ceres::ResidualBlockId> ids;
  problem.GetResidualBlocks(&ids);
  std::vector<ceres::ResidualBlockId> group[5];
  for (ceres::ResidualBlockId id : ids)
    group[static_cast<int>(SourceOf(problem.GetCostFunctionForResidualBlock(id)))]
        .push_back(id);
  std::vector<Eigen::MatrixXd> f(5, Eigen::MatrixXd::Zero(n, n));
  for (int s = 0; s < 5; ++s) {
    if (group[s].empty()) continue;
    eval.residual_blocks = group[s];
    ceres::CRSMatrix j;
    if (!problem.Evaluate(eval, nullptr, nullptr, nullptr, &j)) {
      *error = "bound: the problem cannot be evaluated at the truth";
      return false;
    }
    for (int r = 0; r < j.num_rows; ++r)
      for (int a = j.rows[r]; a < j.rows[r + 1]; ++a)
        for (int b = j.rows[r]; b < j.rows[r + 1]; ++b)
          f[s](j.cols[a], j.cols[b]) += j.values[a] * j.values[b];
  }
  Eigen::MatrixXd total = Eigen::MatrixXd::Zero(n, n);
  for (const Eigen::MatrixXd& fs : f) total += fs;
  // Jacobi-scaled inverse, as the covariance is computed (radians beside metres).
  Eigen::VectorXd scale(n);
  for (int i = 0; i < n; ++i) {
    if (!(total(i, i) > 0.0)) {
      *error = "bound: rank-deficient information (a parameter has no information)";
      return false;
    }
    scale[i] = 1.0 / std::sqrt(total(i, i));
  }
  const Eigen::MatrixXd scaled = scale.asDiagonal() * total * scale.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(scaled);
  const double lo = eig.eigenvalues()[0], hi = eig.eigenvalues()[n - 1];
  if (!(lo > 0.0) || hi / lo > CovarianceOptions{}.max_condition) {
    *error = "bound: rank-deficient information";
    return false;
  }
  const Eigen::MatrixXd p = scale.asDiagonal() * eig.eigenvectors() *
                            eig.eigenvalues().cwiseInverse().asDiagonal() *
                            eig.eigenvectors().transpose() * scale.asDiagonal();
  const int t = problem.ParameterBlockTangentSize(theta);
  const Eigen::MatrixXd rows = p.middleRows(theta_first, t);  // P_theta,:
  auto ambient = [&](const Eigen::MatrixXd& m) {
    return Eigen::Matrix3d(TangentToAmbientCovariance(&problem, theta, m));
  };
  shares->total = ambient(p.block(theta_first, theta_first, t, t));
  for (int s = 0; s < 5; ++s) shares->share[s] = ambient(rows * f[s] * rows.transpose());
  return true;
}

}  // namespace boresight
