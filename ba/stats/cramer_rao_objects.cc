// Cramer-Rao bounds of the calibration's camera (theta and focal) and of geo-referenced
// objects (see cramer_rao_objects.h). Both mirror CramerRaoTheta (cramer_rao.cc): the
// problem is built by the code the solver uses (BuildCalibrationProblem,
// BuildLocateProblem), its blocks are set to the truth, and MarginalCovariances inverts
// J^T J there, which for Gaussian residuals is the Fisher information.
#include "ba/stats/cramer_rao_objects.h"

#include <set>

#include "ba/calib/calibration_problem.h"
#include "ba/calib/covariance.h"
#include "ba/geometry/wgs84.h"
#include "ba/georef/line_of_sight.h"
#include "ba/georef/locate.h"

namespace boresight {

namespace {

void Set3(std::array<double, 3>* b, const Eigen::Vector3d& v) {
  *b = {v.x(), v.y(), v.z()};
}

}  // namespace

bool CramerRaoCameras(const CalibrationData& data, const CeresCalibrationOptions& model,
                      const CalibrationTruth& truth, std::vector<CameraBound>* bounds,
                      std::string* error) {
  CalibrationProblem built;
  if (!BuildCalibrationProblemAtTruth(data, model, truth, &built, error)) return false;
  CalibrationParameters& p = built.params;
  std::vector<const double*> wanted;
  std::vector<CameraBound> out;
  for (size_t c = 0; c < p.theta.size(); ++c) {
    if (!built.camera_used[c]) continue;
    CameraBound b;
    b.camera = static_cast<int>(c);
    wanted.push_back(p.theta[c].data());
    if (built.problem->HasParameterBlock(&p.focal[c]) &&
        !built.problem->IsParameterBlockConstant(&p.focal[c])) {
      wanted.push_back(&p.focal[c]);
      b.sd_focal_rel = 0.0;  // filled below
    }
    out.push_back(b);
  }
  std::vector<Eigen::MatrixXd> blocks;
  if (!MarginalCovariances(built.problem.get(), wanted, CovarianceOptions{}, &blocks,
                           error))
    return false;
  size_t next = 0;
  for (CameraBound& b : out) {
    b.theta_covariance_rad2 = Eigen::Matrix3d(blocks.at(next++));
    if (b.sd_focal_rel) b.sd_focal_rel = std::sqrt(blocks.at(next++)(0, 0));
  }
  *bounds = std::move(out);
  return true;
}

GeorefTruth GeorefTruthOfSimulation(const GeorefContext& context, const SimTruth& truth) {
  const ImageSet& set = *context.set;
  GeorefTruth t;
  t.theta_rad.assign(set.cameras.size(), truth.theta_rad);
  t.focal_m.assign(set.cameras.size(), truth.focal_m);
  TrueImageCorrections(context.exposures, truth, &t.attitude_rad, &t.position_m);
  t.point_m = truth.point_position_j;
  return t;
}

bool CramerRaoObjects(const GeorefContext& context, const GeorefOptions& options,
                      const GeorefTruth& truth, std::vector<ObjectBound>* bounds,
                      std::string* error) {
  if (!options.IsValid(error)) return false;
  const ImageSet& set = *context.set;
  bounds->clear();
  std::vector<std::vector<int>> obs_of_point(set.points.size());
  for (size_t i = 0; i < set.observations.size(); ++i)
    obs_of_point[set.observations[i].point].push_back(static_cast<int>(i));
  for (size_t k = 0; k < set.points.size(); ++k) {
    if (set.points[k].role != PointRole::kObject) continue;
    const Point& point = set.points[k];
    ObjectBound b;
    b.point = static_cast<int>(k);
    const std::vector<int>& obs = obs_of_point[k];
    std::set<int> images;
    std::vector<LineOfSight> lines;
    for (int o : obs) {
      images.insert(set.observations[o].image);
      lines.push_back(MakeLineOfSight(set, context.exposures, context.calibration, o));
    }
    b.n_images = static_cast<int>(images.size());
    b.convergence_rad = LargestConvergenceAngle(lines);
    // The method as RunGeoref chooses it (georef.cc).
    const bool near_parallel =
        b.n_images >= 2 && b.convergence_rad < options.min_convergence_rad;
    bool multi =
        options.method == GeorefMethod::kMulti ||
        (options.method == GeorefMethod::kAuto && b.n_images >= 2 && !near_parallel);
    if (obs.empty()) {
      b.note = "not observed";
    } else if (multi && b.n_images < 2) {
      b.note = "seen in one image: not located by the multi-image method";
    } else {
      b.method = multi ? "multi" : "single";
    }
    if (b.method.empty()) {
      bounds->push_back(b);
      continue;
    }
    const Eigen::Vector3d truth_m = truth.point_m.at(k);
    const Geodetic g = GeodeticFromEcef(truth_m);
    std::optional<HeightConstraint> height;
    if (!multi) {
      double sigma = options.height.sigma_m;
      if (options.height.kind == HeightSourceKind::kPoints && point.sigma_u_m)
        sigma = *point.sigma_u_m;
      // Centred on the true height: only the prior's sd enters the information.
      height = HeightConstraint{g.h_m, sigma};
    }
    LocateProblem problem;
    if (!BuildLocateProblem(context, obs, height, truth_m, options.locate, &problem,
                            error)) {
      *error = "object '" + point.id + "': " + *error;
      return false;
    }
    for (auto& [c, t] : problem.theta) Set3(&t, truth.theta_rad.at(c));
    for (auto& [c, df] : problem.focal)
      df = truth.focal_m.at(c) / context.calibration.at(c).focal_m - 1.0;
    for (auto& [i, d] : problem.attitude) Set3(&d, truth.attitude_rad.at(i));
    for (auto& [i, d] : problem.position) Set3(&d, truth.position_m.at(i));
    std::vector<Eigen::MatrixXd> cov;
    if (!MarginalCovariances(problem.problem.get(), {problem.point.data()},
                             CovarianceOptions{}, &cov, error)) {
      *error = "object '" + point.id + "': " + *error;
      return false;
    }
    b.covariance_m2 = Eigen::Matrix3d(cov[0]);
    const Eigen::Matrix3d r = EcefFromEnu(g.lat_rad, g.lon_rad);
    b.covariance_enu_m2 = r.transpose() * b.covariance_m2 * r;
    bounds->push_back(b);
  }
  return true;
}

}  // namespace boresight
