// Cramer-Rao bounds of the calibration's camera (theta and focal) and of geo-referenced
// objects (see cramer_rao_objects.h). Both mirror CramerRaoTheta (cramer_rao.cc): the
// spec is the one the solver uses (CalibrationSpec, LocateSpec), its blocks start at the
// truth, and the core's covariance entry point inverts J^T J there, which for Gaussian
// residuals is the Fisher information.
#include "ba/experiment/cramer_rao_objects.h"

#include <set>

#include "ba/estimation/covariance.h"
#include "ba/estimation/estimation_problem.h"
#include "ba/geometry/wgs84.h"
#include "ba/georef/line_of_sight.h"
#include "ba/georef/locate.h"

namespace boresight {

bool CramerRaoCameras(const CalibrationData& data, const CeresCalibrationOptions& model,
                      const CalibrationTruth& truth, std::vector<CameraBound>* bounds,
                      std::string* error) {
  EstimationProblem p;
  if (!BuildProblem(CalibrationSpecAtTruth(data, model, truth), &p, error)) return false;
  CovarianceRequest request;
  std::vector<CameraBound> out;
  for (size_t c = 0; c < p.spec().cameras.size(); ++c) {
    if (!p.camera_used(c)) continue;
    CameraBound b;
    b.camera = static_cast<int>(c);
    request.blocks.push_back(p.theta(c));
    if (p.IsFree(p.focal(c))) {
      request.blocks.push_back(p.focal(c));
      b.sd_focal_rel = 0.0;  // filled below
    }
    out.push_back(b);
  }
  CovarianceResult result;
  if (!ComputeCovariances(p.problem(), request, CovarianceOptions{}, &result, error))
    return false;
  size_t next = 0;
  for (CameraBound& b : out) {
    b.theta_covariance_rad2 = Eigen::Matrix3d(result.blocks.at(next++));
    if (b.sd_focal_rel) b.sd_focal_rel = std::sqrt(result.blocks.at(next++)(0, 0));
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
    for (int o : obs) images.insert(set.observations[o].image);
    b.n_images = static_cast<int>(images.size());
    std::vector<LineOfSight> lines;
    if (!MakeLinesOfSight(set, context.exposures, context.calibration, obs, &lines, error))
      return false;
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
    ProblemSpec spec = LocateSpec(context, obs, height, truth_m, options.locate);
    for (CameraSpec& c : spec.cameras) {
      c.theta_rad = truth.theta_rad.at(c.source);
      c.focal_rel = truth.focal_m.at(c.source) / context.calibration.at(c.source).focal_m - 1.0;
    }
    for (ImageSpec& i : spec.images) {
      i.attitude_rad = truth.attitude_rad.at(i.source);
      i.position_m = truth.position_m.at(i.source);
    }
    EstimationProblem problem;
    CovarianceResult cov;
    bool ok = BuildProblem(std::move(spec), &problem, error);
    if (ok) {
      CovarianceRequest request;
      request.blocks = {problem.point(0)};
      ok = ComputeCovariances(problem.problem(), request, CovarianceOptions{}, &cov, error);
    }
    if (!ok) {
      *error = "object '" + point.id + "': " + *error;
      return false;
    }
    b.covariance_m2 = Eigen::Matrix3d(cov.blocks[0]);
    const Eigen::Matrix3d r = EcefFromEnu(g.lat_rad, g.lon_rad);
    b.covariance_enu_m2 = r.transpose() * b.covariance_m2 * r;
    bounds->push_back(b);
  }
  return true;
}

}  // namespace boresight
