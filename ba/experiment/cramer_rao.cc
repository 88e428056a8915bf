// Cramer-Rao bound (see cramer_rao.h): the calibration spec is the solver's, its blocks
// start at the truth, and the core's covariance entry point gives the inverse of J^T J
// there. For Gaussian residuals J^T J is the Fisher information.
#include "ba/experiment/cramer_rao.h"

#include <ceres/ceres.h>
#include <ceres/crs_matrix.h>
#include <Eigen/Dense>

#include "ba/calib/calibration_spec.h"
#include "ba/calib/problem_terms.h"
#include "ba/estimation/covariance.h"
#include "ba/estimation/estimation_problem.h"
#include "ba/geometry/rotation.h"
#include "residuals/clocked_collinearity_residual.h"
#include "residuals/joint_attitude_prior_residual.h"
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
  // An estimated clock's truth, and the exposures where the true epochs put them.
  t.clock_s.assign(set.cameras.size(), 0.0);
  std::vector<Exposure> at_true_epochs = data.exposures;
  for (size_t c = 0; c < set.cameras.size(); ++c)
    if (set.cameras[c].sigma_time_offset_s > 0.0)
      t.clock_s[c] = truth.time_offset_s - set.cameras[c].time_offset_s;
  for (size_t i = 0; i < at_true_epochs.size(); ++i) {
    const double dt = t.clock_s[set.images[i].camera];
    if (dt == 0.0) continue;
    const MeasuredPose moved = ShiftedPose(PoseOf(data.exposures[i]), dt);
    at_true_epochs[i].c_je = moved.c_je_measured;
    at_true_epochs[i].position_m = moved.position_m;
  }
  TrueImageCorrections(at_true_epochs, truth, &t.attitude_rad, &t.position_m);
  t.point_m = truth.point_position_j;
  t.theta_terms_rad.assign(set.cameras.size(), truth.theta_terms_rad);
  for (const Camera& camera : set.cameras)
    t.interior.push_back(InteriorBlockOf(camera, truth.interior));
  return t;
}

ProblemSpec CalibrationSpecAtTruth(const CalibrationData& data,
                                   const CeresCalibrationOptions& model,
                                   const CalibrationTruth& truth) {
  CeresCalibrationOptions options = model;
  options.robust = RobustLoss::kNone;
  options.excluded_sightings.clear();
  ProblemSpec spec = CalibrationSpec(data, options);
  for (size_t c = 0; c < spec.cameras.size(); ++c) {
    spec.cameras[c].theta_rad = truth.theta_rad.at(c);
    if (!spec.theta_terms.empty() && c < truth.theta_terms_rad.size())
      spec.cameras[c].theta_terms_rad = truth.theta_terms_rad[c];
    spec.cameras[c].focal_rel = truth.focal_rel.at(c);
    if (c < truth.interior.size()) spec.cameras[c].interior = truth.interior[c];
    if (c < truth.clock_s.size() && spec.cameras[c].clock_sigma_s)
      spec.cameras[c].clock_s = truth.clock_s[c];
  }
  for (size_t i = 0; i < spec.images.size(); ++i) {
    spec.images[i].attitude_rad = truth.attitude_rad.at(i);
    spec.images[i].position_m = truth.position_m.at(i);
  }
  for (size_t k = 0; k < spec.points.size() && k < truth.point_m.size(); ++k)
    spec.points[k].position_m = truth.point_m[k];
  return spec;
}

namespace {

BoundSource SourceOf(const ceres::CostFunction* f) {
  if (dynamic_cast<const AttitudePriorResidual*>(f) ||
      dynamic_cast<const JointAttitudePriorResidual*>(f))
    return BoundSource::kStarTracker;
  if (dynamic_cast<const PositionPriorResidual*>(f)) return BoundSource::kGps;
  if (dynamic_cast<const PointPriorResidual*>(f)) return BoundSource::kMarkers;
  if (dynamic_cast<const FocalPriorResidual*>(f)) return BoundSource::kFocal;
  if (dynamic_cast<const ClockPriorResidual*>(f)) return BoundSource::kClock;
  return BoundSource::kPixels;  // collinearity or direction measurements
}

}  // namespace

namespace {

// The bound of one block per camera with control sightings (`block` picks it from the
// problem at the truth), in camera order, converted to the fixed-size matrix M.
template <typename M>
bool CameraBlockBounds(const CalibrationData& data, const CeresCalibrationOptions& model,
                       const CalibrationTruth& truth,
                       double* (EstimationProblem::*block)(int), std::vector<M>* covariance,
                       std::string* error) {
  EstimationProblem p;
  if (!BuildProblem(CalibrationSpecAtTruth(data, model, truth), &p, error)) return false;
  CovarianceRequest request;
  for (size_t c = 0; c < p.spec().cameras.size(); ++c)
    if (p.camera_used(c)) request.blocks.push_back((p.*block)(static_cast<int>(c)));
  CovarianceResult result;
  if (!ComputeCovariances(p.problem(), request, CovarianceOptions{}, &result, error))
    return false;
  covariance->clear();
  // A fixed-size M of a theta block takes theta0's corner (a theta model's block is
  // wider); a dynamic one the whole block.
  for (const Eigen::MatrixXd& b : result.blocks) {
    if constexpr (M::RowsAtCompileTime == Eigen::Dynamic)
      covariance->push_back(b);
    else
      covariance->push_back(
          M(b.topLeftCorner(M::RowsAtCompileTime, M::ColsAtCompileTime)));
  }
  return true;
}

}  // namespace

bool CramerRaoTheta(const CalibrationData& data, const CeresCalibrationOptions& model,
                    const CalibrationTruth& truth, std::vector<Eigen::Matrix3d>* covariance,
                    std::string* error) {
  return CameraBlockBounds(data, model, truth, &EstimationProblem::theta, covariance, error);
}

bool CramerRaoThetaModel(const CalibrationData& data,
                         const CeresCalibrationOptions& model,
                         const CalibrationTruth& truth,
                         std::vector<Eigen::MatrixXd>* covariance, std::string* error) {
  return CameraBlockBounds(data, model, truth, &EstimationProblem::theta, covariance,
                           error);
}

bool CramerRaoInterior(const CalibrationData& data, const CeresCalibrationOptions& model,
                       const CalibrationTruth& truth,
                       std::vector<Eigen::Matrix<double, 7, 7>>* covariance,
                       std::string* error) {
  return CameraBlockBounds(data, model, truth, &EstimationProblem::interior, covariance,
                           error);
}

bool CramerRaoThetaShares(const CalibrationData& data, const CeresCalibrationOptions& model,
                          const CalibrationTruth& truth, BoundShares* shares,
                          std::string* error) {
  EstimationProblem p;
  if (!BuildProblem(CalibrationSpecAtTruth(data, model, truth), &p, error)) return false;
  ceres::Problem& problem = *p.problem();
  double* const theta = p.theta(0);
  if (!p.camera_used(0) || !p.IsFree(theta)) {
    *error = "bound: camera 0 has no free angle";
    return false;
  }
  std::vector<ceres::ResidualBlockId> ids;
  problem.GetResidualBlocks(&ids);
  std::vector<ceres::ResidualBlockId> group[kBoundSources];
  for (ceres::ResidualBlockId id : ids)
    group[static_cast<int>(SourceOf(problem.GetCostFunctionForResidualBlock(id)))]
        .push_back(id);
  std::vector<std::pair<const double*, int>> first_column;
  Eigen::MatrixXd total;
  if (!DenseInformation(&problem, ids, &total, &first_column, error)) return false;
  const int n = static_cast<int>(total.rows());
  if (n > CovarianceOptions{}.max_dense_columns) {
    *error = "bound: " + std::to_string(n) + " parameters, too many for the dense split";
    return false;
  }
  std::vector<Eigen::MatrixXd> f(kBoundSources, Eigen::MatrixXd::Zero(n, n));
  for (int s = 0; s < kBoundSources; ++s) {
    if (group[s].empty()) continue;
    if (!DenseInformation(&problem, group[s], &f[s], &first_column, error)) return false;
  }
  // Jacobi-scaled inverse, as the covariance is computed (radians beside metres).
  Eigen::MatrixXd inverse;
  if (!InvertInformation(total, CovarianceOptions{}, &inverse, error)) {
    *error = "bound: " + *error;
    return false;
  }
  int theta_first = -1;
  for (const auto& [block, first] : first_column)
    if (block == theta) theta_first = first;
  const int t = problem.ParameterBlockTangentSize(theta);
  const Eigen::MatrixXd rows = inverse.middleRows(theta_first, t);  // P_theta,:
  auto ambient = [&](const Eigen::MatrixXd& m) {
    return Eigen::Matrix3d(TangentToAmbientCovariance(&problem, theta, m));
  };
  shares->total = ambient(inverse.block(theta_first, theta_first, t, t));
  for (int s = 0; s < kBoundSources; ++s) shares->share[s] = ambient(rows * f[s] * rows.transpose());
  return true;
}

}  // namespace boresight
