// The adjustment's bound (see cramer_rao_adjustment.h): AdjustmentSpec with its starting
// values moved to the truth, built and marginalised by the core like the solve.
#include "ba/experiment/cramer_rao_adjustment.h"

#include <cmath>

#include "ba/estimation/covariance.h"
#include "ba/estimation/estimation_problem.h"
#include "ba/geometry/wgs84.h"

namespace boresight {

bool CramerRaoAdjustment(const ImageSet& set, const AdjustOptions& options,
                         const GeorefTruth& truth, AdjustmentBound* bound,
                         std::string* error) {
  if (!options.IsValid(error)) return false;
  std::vector<Exposure> exposures;
  AdjustmentStart start;
  if (!ComputeExposures(set, &exposures, error) ||
      !AdjustmentStartOf(set, exposures, options.height, &start, error))
    return false;
  AdjustOptions gaussian = options;
  gaussian.robust = RobustLoss::kNone;
  ProblemSpec spec = AdjustmentSpec(set, exposures, gaussian, start);
  for (CameraSpec& c : spec.cameras) {
    c.theta_rad = truth.theta_rad.at(c.source);
    c.focal_rel = truth.focal_m.at(c.source) / set.cameras[c.source].focal_m - 1.0;
  }
  for (ImageSpec& i : spec.images) {
    i.attitude_rad = truth.attitude_rad.at(i.source);
    i.position_m = truth.position_m.at(i.source);
  }
  for (PointSpec& p : spec.points) {
    if (p.kind == PointSpec::Kind::kConstant) continue;  // a known marker stays known
    p.position_m = truth.point_m.at(p.source);
    // Centred on the true height: only the prior's sd enters the information.
    if (p.height) p.height->height_m = GeodeticFromEcef(p.position_m).h_m;
  }
  EstimationProblem problem;
  if (!BuildProblem(std::move(spec), &problem, error)) return false;
  CovarianceRequest request;
  std::vector<CameraBound> cameras;
  for (size_t c = 0; c < set.cameras.size(); ++c) {
    if (!problem.camera_used(c)) continue;
    CameraBound b;
    b.camera = static_cast<int>(c);
    request.blocks.push_back(problem.theta(c));
    request.blocks.push_back(problem.focal(c));
    cameras.push_back(b);
  }
  std::vector<int> point_of;  // eliminated index -> set point
  for (size_t k = 0; k < set.points.size(); ++k)
    if (problem.point_used(k) && problem.IsFree(problem.point(k))) {
      request.eliminated.push_back(problem.point(k));
      request.eliminated_names.push_back("point " + set.points[k].id);
      point_of.push_back(static_cast<int>(k));
    }
  request.method = CovarianceMethod::kSchur;
  CovarianceResult covariance;
  if (!ComputeCovariances(problem.problem(), request, CovarianceOptions{}, &covariance,
                          error)) {
    *error = "bound of the adjustment: " + *error;
    return false;
  }
  for (size_t i = 0; i < cameras.size(); ++i) {
    cameras[i].theta_covariance_rad2 = Eigen::Matrix3d(covariance.blocks[2 * i]);
    if (problem.IsFree(problem.focal(cameras[i].camera)))
      cameras[i].sd_focal_rel = std::sqrt(covariance.blocks[2 * i + 1](0, 0));
  }
  bound->cameras = std::move(cameras);
  bound->point_covariance_m2.assign(set.points.size(), std::nullopt);
  for (size_t i = 0; i < point_of.size(); ++i)
    bound->point_covariance_m2[point_of[i]] = Eigen::Matrix3d(covariance.eliminated[i]);
  return true;
}

}  // namespace boresight
