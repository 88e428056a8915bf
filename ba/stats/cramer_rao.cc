// Cramer-Rao bound (see cramer_rao.h): the calibration problem is built exactly as the
// solver builds it, its blocks are set to the truth, and MarginalCovariances gives the
// inverse of J^T J there. For Gaussian residuals J^T J is the Fisher information.
#include "ba/stats/cramer_rao.h"

#include "ba/calib/calibration_problem.h"
#include "ba/calib/covariance.h"
#include "ba/geometry/rotation.h"

namespace boresight {

CalibrationTruth TruthOfSimulation(const CalibrationData& data, const SimTruth& truth) {
  const ImageSet& set = *data.set;
  CalibrationTruth t;
  t.theta_rad.assign(set.cameras.size(), truth.theta_rad);
  t.focal_rel.resize(set.cameras.size());
  for (size_t c = 0; c < set.cameras.size(); ++c)
    t.focal_rel[c] = truth.focal_m / set.cameras[c].focal_m - 1.0;
  t.attitude_rad.resize(set.images.size());
  t.position_m.resize(set.images.size());
  for (size_t i = 0; i < set.images.size(); ++i) {
    // From the measured values as the problem sees them, so the corrected pose is the
    // true one whatever rounding the files carried.
    const Exposure& e = data.exposures[i];
    t.attitude_rad[i] = LogRotation(e.c_je.transpose() * truth.image_c_je[i]);
    t.position_m[i] = truth.image_position_j[i] - e.position_m;
  }
  t.point_m = truth.point_position_j;
  return t;
}

bool CramerRaoTheta(const CalibrationData& data, const CeresCalibrationOptions& model,
                    const CalibrationTruth& truth, std::vector<Eigen::Matrix3d>* covariance,
                    std::string* error) {
  CeresCalibrationOptions options = model;
  options.robust = RobustLoss::kNone;
  CalibrationProblem built;
  if (!BuildCalibrationProblem(data, options, &built, error)) return false;
  CalibrationParameters& p = built.params;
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
    if (built.point_used[k]) set3(&p.point[k], truth.point_m.at(k));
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

}  // namespace boresight
