// The per-point driver of geo-referencing: choose the method, find the initial value in
// closed form, refine with LocatePoint, and attach accuracy and check-point errors.
#include "ba/georef/georef.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "ba/geometry/wgs84.h"

namespace boresight {

const char* GeorefMethodName(GeorefMethod m) {
  switch (m) {
    case GeorefMethod::kAuto:
      return "auto";
    case GeorefMethod::kMulti:
      return "multi";
    case GeorefMethod::kSingle:
      return "single";
  }
  return "?";
}
const char* SingleSolverName(SingleSolver s) {
  switch (s) {
    case SingleSolver::kCeres:
      return "ceres";
    case SingleSolver::kClosedForm:
      return "closed_form";
    case SingleSolver::kFuzzy:
      return "fuzzy";
  }
  return "?";
}
const char* HeightSourceName(HeightSourceKind k) {
  switch (k) {
    case HeightSourceKind::kEllipsoid:
      return "ellipsoid";
    case HeightSourceKind::kPoints:
      return "points";
    case HeightSourceKind::kTerrain:
      return "terrain";
  }
  return "?";
}

bool GeorefOptions::IsValid(std::string* why) const {
  if (!(min_convergence_rad >= 0.0)) {
    *why = "min_convergence must be >= 0";
    return false;
  }
  if (!(height.sigma_m > 0.0)) {
    *why = "the height sigma must be > 0";
    return false;
  }
  if (height.kind == HeightSourceKind::kTerrain &&
      (height.terrain == nullptr || !height.terrain->IsValid(why))) {
    if (height.terrain == nullptr) *why = "terrain height source without a grid";
    return false;
  }
  return locate.IsValid(why) && fuzzy.IsValid(why);
}

void AddCheckNees(const std::vector<LocatedPoint>& points, CheckPointStats* stats) {
  double sum = 0.0;
  int n = 0;
  for (const LocatedPoint& p : points)
    if (p.check_nees) {
      sum += *p.check_nees;
      ++n;
    }
  stats->nees_n = n;
  stats->mean_nees = n > 0 ? sum / n : 0.0;
}

CheckPointStats CheckStatsOf(const std::vector<Eigen::Vector3d>& errors) {
  CheckPointStats s;
  s.n = static_cast<int>(errors.size());
  if (s.n == 0) return s;
  std::vector<double> horizontal, vertical;
  for (const Eigen::Vector3d& e : errors) {
    s.rmse_enu_m += e.cwiseProduct(e);
    horizontal.push_back(e.head<2>().norm());
    vertical.push_back(std::fabs(e.z()));
  }
  s.rmse_enu_m = (s.rmse_enu_m / s.n).cwiseSqrt();
  s.rmse_horizontal_m = s.rmse_enu_m.head<2>().norm();
  auto p90 = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const double x = 0.9 * (v.size() - 1);
    const size_t i = static_cast<size_t>(std::floor(x));
    const double f = x - i;
    return i + 1 < v.size() ? (1 - f) * v[i] + f * v[i + 1] : v[i];
  };
  s.ce90_m = p90(horizontal);
  s.le90_m = p90(vertical);
  return s;
}

bool MakeGeorefContext(const ImageSet& set,
                       const std::vector<CameraCalibrationInput>& cal,
                       GeorefContext* context, std::string* error) {
  if (cal.size() != set.cameras.size()) {
    *error = "expected a calibration for each of the " +
             std::to_string(set.cameras.size()) + " camera(s), found " +
             std::to_string(cal.size());
    return false;
  }
  for (const CameraCalibrationInput& c : cal)
    if (!(c.focal_m > 0.0)) {
      *error = "expected a calibrated focal length > 0";
      return false;
    }
  context->set = &set;
  context->calibration = cal;
  context->warnings.clear();
  return ComputeExposures(set, &context->exposures, error) &&
         ResolveThetaModels(set, context->exposures, &context->calibration,
                            &context->warnings, error);
}

void FinishLocatedPoint(const ImageSet& set, LocatedPoint* p) {
  if (!p->located) return;
  p->geodetic = GeodeticFromEcef(p->position_m);
  if (p->covariance_m2)
    p->accuracy = AccuracyFromEcefCovariance(*p->covariance_m2, p->geodetic.lat_rad,
                                             p->geodetic.lon_rad);
  const Point& point = set.points[p->point];
  if (point.role == PointRole::kCheck && point.has_position) {
    const Geodetic g = point.GeodeticRad();
    const Eigen::Matrix3d enu_from_ecef = EcefFromEnu(g.lat_rad, g.lon_rad).transpose();
    p->check_error_enu_m = enu_from_ecef * (p->position_m - point.EcefM());
    if (p->covariance_m2 && point.sigma_e_m && point.sigma_n_m && point.sigma_u_m) {
      const Eigen::Vector3d sigma(*point.sigma_e_m, *point.sigma_n_m, *point.sigma_u_m);
      const Eigen::Matrix3d c =
          enu_from_ecef * *p->covariance_m2 * enu_from_ecef.transpose() +
          Eigen::Matrix3d(sigma.cwiseAbs2().asDiagonal());
      const Eigen::LDLT<Eigen::Matrix3d> ldlt(c);
      if (ldlt.info() == Eigen::Success && ldlt.isPositive())
        p->check_nees = p->check_error_enu_m->dot(ldlt.solve(*p->check_error_enu_m));
    }
  }
}

namespace {

std::string Deg(double rad) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f", rad * kRadToDeg);
  return buf;
}

}  // namespace

bool SurfacePoint(const ImageSet& set, const HeightSource& hs, int k,
                  const LineOfSight& line, Eigen::Vector3d* surface_m, double* height_m,
                  double* sigma_m, std::string* error) {
  const Point& point = set.points[k];
  *sigma_m = hs.sigma_m;
  *height_m = 0.0;
  if (hs.kind == HeightSourceKind::kPoints) {
    if (!point.has_position) {
      *error = "points.csv: point '" + point.id +
               "': height source 'points' needs its h_m, found it empty";
      return false;
    }
    *height_m = point.h_m;
    if (point.sigma_u_m) *sigma_m = *point.sigma_u_m;
  }
  if (hs.kind != HeightSourceKind::kTerrain) {
    if (IntersectSurface(line, *height_m, surface_m, error)) return true;
  } else if (IntersectTerrain(line, *hs.terrain, surface_m, height_m, error)) {
    return true;
  }
  *error = "point '" + point.id + "': " + *error;
  return false;
}

bool IntersectTerrain(const LineOfSight& line, const TerrainGrid& terrain,
                      Eigen::Vector3d* surface_m, double* height_m, std::string* error) {
  *height_m = 0.0;
  if (!IntersectSurface(line, *height_m, surface_m, error)) return false;
  for (int i = 0; i < 30; ++i) {
    const Geodetic g = GeodeticFromEcef(*surface_m);
    double h = 0.0;
    if (!terrain.HeightAt(g.lat_rad, g.lon_rad, &h, error)) return false;
    const double change = std::fabs(h - *height_m);
    *height_m = h;
    if (!IntersectSurface(line, h, surface_m, error)) return false;
    if (change < 1e-4) return true;
  }
  *error = "the terrain intersection did not settle in 30 steps";
  return false;
}

bool RunGeoref(const GeorefContext& context, const GeorefOptions& options,
               GeorefResult* result, std::string* error) {
  if (!options.IsValid(error)) return false;
  const ImageSet& set = *context.set;
  *result = GeorefResult{};
  result->warnings = context.warnings;
  std::vector<std::vector<int>> obs_of_point(set.points.size());
  for (size_t i = 0; i < set.observations.size(); ++i)
    obs_of_point[set.observations[i].point].push_back(static_cast<int>(i));
  std::vector<Eigen::Vector3d> check_errors;

  for (size_t k = 0; k < set.points.size(); ++k) {
    const Point& point = set.points[k];
    if (point.role == PointRole::kControl) continue;
    if (options.only_checks && point.role != PointRole::kCheck) continue;
    LocatedPoint lp;
    lp.point = static_cast<int>(k);
    const std::vector<int>& obs = obs_of_point[k];
    std::set<int> images;
    for (int o : obs) images.insert(set.observations[o].image);
    lp.n_images = static_cast<int>(images.size());
    lp.n_observations = static_cast<int>(obs.size());
    std::vector<LineOfSight> lines;
    std::string no_line;
    if (!MakeLinesOfSight(set, context.exposures, context.calibration, obs, &lines,
                          &no_line)) {
      lp.note = "no line of sight: " + no_line;
      result->warnings.push_back("point '" + point.id + "': not located: " + lp.note);
      result->points.push_back(lp);
      continue;
    }
    lp.convergence_rad = LargestConvergenceAngle(lines);
    lp.near_parallel =
        lp.n_images >= 2 && lp.convergence_rad < options.min_convergence_rad;
    if (lp.near_parallel)
      result->warnings.push_back("point '" + point.id + "': lines of sight converge at " +
                                 Deg(lp.convergence_rad) + " deg (below " +
                                 Deg(options.min_convergence_rad) +
                                 " deg): near-parallel");

    if (obs.empty()) {
      lp.note = "not observed";
      result->points.push_back(lp);
      continue;
    }
    bool multi = false;
    switch (options.method) {
      case GeorefMethod::kMulti:
        multi = true;
        break;
      case GeorefMethod::kSingle:
        multi = false;
        break;
      case GeorefMethod::kAuto:
        multi = lp.n_images >= 2 && !lp.near_parallel;
        break;
    }
    if (multi && lp.n_images < 2) {
      lp.note = "seen in one image: not located by --method=multi";
      result->warnings.push_back("point '" + point.id + "': " + lp.note);
      result->points.push_back(lp);
      continue;
    }
    if (options.method == GeorefMethod::kAuto && !multi)
      lp.note = lp.n_images < 2 ? "seen in one image: located with the height source"
                                : "near-parallel lines of sight: located with the height "
                                  "source";

    std::optional<HeightConstraint> height;
    LocateOptions locate = options.locate;
    lp.method = multi ? "multi" : "single";
    lp.solver = multi ? "ceres" : SingleSolverName(options.single_solver);
    if (multi) {
      std::string why;
      if (!IntersectLines(lines, &lp.initial_m, &why)) {
        lp.method.clear();
        lp.note = why;
        result->warnings.push_back("point '" + point.id + "': " + why);
        result->points.push_back(lp);
        continue;
      }
    } else {
      double h = 0.0, sigma = 0.0;
      if (!SurfacePoint(set, options.height, static_cast<int>(k), lines.front(),
                        &lp.initial_m, &h, &sigma, error))
        return false;
      height = HeightConstraint{h, sigma};
      lp.height_used_m = h;
      lp.height_sigma_m = sigma;
      if (options.single_solver == SingleSolver::kFuzzy) {
        // The paper's rough approximation: the catalogue position when given, else the
        // sub-satellite point of the image (tens of km off for off-nadir pointing).
        const Exposure& x = context.exposures[set.observations[obs.front()].image];
        Geodetic nadir = GeodeticFromEcef(x.position_m);
        nadir.h_m = h;
        const Eigen::Vector3d rough =
            point.has_position ? point.EcefM() : EcefFromGeodetic(nadir);
        FuzzySingleResult fr;
        if (!FuzzySingleImage(lines.front(), h, rough, options.fuzzy, &fr, error)) {
          *error = "point '" + point.id + "': " + *error;
          return false;
        }
        lp.closed_form_difference_m = (fr.point_m - lp.initial_m).norm();
        lp.initial_m = fr.point_m;
        lp.iterations = fr.passes;
      }
      if (options.single_solver != SingleSolver::kCeres) locate.solve = false;
    }
    PointSolution solution;
    if (!LocatePoint(context, obs, height, lp.initial_m, locate, &solution, error)) {
      *error = "point '" + point.id + "': " + *error;
      return false;
    }
    lp.located = true;
    lp.position_m = solution.position_m;
    lp.covariance_m2 = solution.covariance_m2;
    if (locate.solve) lp.iterations = solution.iterations;
    if (!solution.covariance_warning.empty())
      result->warnings.push_back("point '" + point.id +
                                 "': no covariance: " + solution.covariance_warning);
    if (!solution.converged)
      result->warnings.push_back("point '" + point.id + "': the solver did not converge");
    result->theta_propagated |= solution.theta_propagated;
    result->focal_propagated |= solution.focal_propagated;
    result->residuals.insert(result->residuals.end(), solution.residuals.begin(),
                             solution.residuals.end());
    FinishLocatedPoint(set, &lp);
    if (lp.check_error_enu_m) check_errors.push_back(*lp.check_error_enu_m);
    result->points.push_back(lp);
  }
  result->checks = CheckStatsOf(check_errors);
  AddCheckNees(result->points, &result->checks);
  std::sort(result->residuals.begin(), result->residuals.end(),
            [](const ObservationResidual& a, const ObservationResidual& b) {
              return a.observation < b.observation;
            });
  return true;
}

}  // namespace boresight
