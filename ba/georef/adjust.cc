// Assembly of the joint problem. Initial values: theta 0 (the model mounting), objects
// from the lines of sight with theta 0 (or the height source when seen once): the
// boresight error of ~10' moves them by ~2 km, well inside Ceres' reach.
#include "ba/georef/adjust.h"

#include <ceres/ceres.h>

#include <array>
#include <chrono>
#include <cmath>
#include <set>

#include "ba/calib/covariance.h"
#include "ba/calib/problem_terms.h"
#include "ba/calib/sightings.h"
#include "ba/geometry/wgs84.h"
#include "ba/stats/chi_square.h"
#include "residuals/collinearity_residual.h"
#include "residuals/height_residual.h"
#include "residuals/prior_residuals.h"

namespace boresight {

bool AdjustOptions::IsValid(std::string* why) const {
  if (max_iterations < 1 || num_threads < 1 || sparse_threshold_blocks < 1) {
    *why = "max_iterations, num_threads and sparse_threshold_blocks must be >= 1";
    return false;
  }
  if (!(height.sigma_m > 0.0)) {
    *why = "the height sigma must be > 0";
    return false;
  }
  for (const Eigen::Vector3i& h : held)
    if (h.sum() == 3) {
      *why = "all three angles of a camera are held: nothing to estimate";
      return false;
    }
  return true;
}

std::vector<CameraCalibrationInput> CalibrationInputs(const ImageSet& set,
                                                      const CalibrationResult& result) {
  std::vector<CameraCalibrationInput> out(set.cameras.size());
  for (size_t c = 0; c < set.cameras.size(); ++c) out[c].focal_m = set.cameras[c].focal_m;
  for (const CameraCalibration& cal : result.cameras) {
    CameraCalibrationInput& in = out[cal.camera];
    in.theta_rad = cal.theta_rad;
    in.held = cal.held;
    in.covariance_rad2 = cal.covariance_rad2;
    in.focal_m = cal.focal_m;
    in.sd_focal_m = cal.sd_focal_m;
  }
  return out;
}

namespace {

using Block3 = std::array<double, 3>;
Eigen::Vector3d V(const Block3& b) { return Eigen::Vector3d(b[0], b[1], b[2]); }

}  // namespace

bool RunAdjustment(const ImageSet& set, const AdjustOptions& options,
                   AdjustResult* result, std::string* error) {
  if (!options.IsValid(error)) return false;
  const auto start = std::chrono::steady_clock::now();
  *result = AdjustResult{};
  CalibrationResult& cal = result->calibration;
  cal.solver = "adjust";
  std::vector<Exposure> exposures;
  if (!ComputeExposures(set, &exposures, error)) return false;

  const size_t nc = set.cameras.size(), ni = set.images.size(), np = set.points.size();
  std::vector<Block3> theta(nc, Block3{0, 0, 0}), attitude(ni, Block3{0, 0, 0}),
      position(ni, Block3{0, 0, 0}), point(np, Block3{0, 0, 0});
  std::vector<double> focal(nc, 0.0);
  std::vector<std::vector<int>> obs_of_point(np);
  for (size_t i = 0; i < set.observations.size(); ++i)
    obs_of_point[set.observations[i].point].push_back(static_cast<int>(i));

  // Initial object positions with the model mounting (theta = 0), as georef would.
  GeorefContext context;
  std::vector<CameraCalibrationInput> model_cal(nc);
  for (size_t c = 0; c < nc; ++c) model_cal[c].focal_m = set.cameras[c].focal_m;
  if (!MakeGeorefContext(set, model_cal, &context, error)) return false;
  std::vector<std::optional<HeightConstraint>> height_of(np);
  std::vector<int> n_images(np, 0);
  for (size_t k = 0; k < np; ++k) {
    const Point& p = set.points[k];
    std::set<int> images;
    for (int o : obs_of_point[k]) images.insert(set.observations[o].image);
    n_images[k] = static_cast<int>(images.size());
    if (p.role != PointRole::kObject) {
      if (p.has_position) {
        const Eigen::Vector3d x = p.EcefM();
        point[k] = {x.x(), x.y(), x.z()};
      }
      continue;
    }
    if (obs_of_point[k].empty()) continue;
    std::vector<LineOfSight> lines;
    for (int o : obs_of_point[k])
      lines.push_back(MakeLineOfSight(set, exposures, model_cal, o));
    Eigen::Vector3d x;
    std::string why;
    if (n_images[k] < 2 || !IntersectLines(lines, &x, &why)) {
      // One image (or parallel lines): the height source fixes the object.
      GeorefOptions go;
      go.method = GeorefMethod::kSingle;
      go.single_solver = SingleSolver::kClosedForm;
      go.height = options.height;
      go.locate.compute_covariance = false;
      GeorefResult one;
      ImageSet single = set;  // only this point as an object: run the single locator
      for (size_t j = 0; j < np; ++j)
        if (j != k && single.points[j].role != PointRole::kControl)
          single.points[j].role = PointRole::kControl;
      GeorefContext sc = context;
      sc.set = &single;
      if (!RunGeoref(sc, go, &one, error)) return false;
      x = one.points.front().position_m;
      height_of[k] = HeightConstraint{*one.points.front().height_used_m,
                                      *one.points.front().height_sigma_m};
    }
    point[k] = {x.x(), x.y(), x.z()};
  }

  ceres::Problem problem;
  std::vector<bool> camera_used(nc), image_used(ni), point_used(np);
  int residuals = 0;
  for (size_t i = 0; i < set.observations.size(); ++i) {
    const Observation& o = set.observations[i];
    const Point& p = set.points[o.point];
    if (p.role == PointRole::kCheck) continue;  // never in the adjustment
    if (p.role == PointRole::kControl && !p.has_position) continue;
    const int c = set.images[o.image].camera;
    problem.AddResidualBlock(
        new CollinearityResidual(PinholeOf(set.cameras[c]), PoseOf(exposures[o.image]),
                                 {o.col_px, o.row_px, o.sigma_px}),
        nullptr, theta[c].data(), &focal[c], attitude[o.image].data(),
        position[o.image].data(), point[o.point].data());
    residuals += 2;
    camera_used[c] = image_used[o.image] = point_used[o.point] = true;
  }
  if (residuals == 0) {
    *error = "no observation of a control or object point to adjust";
    return false;
  }
  int free_parameters = 0;
  for (size_t c = 0; c < nc; ++c) {
    if (!camera_used[c]) continue;
    const Eigen::Vector3i held = HeldAngles(options.held, static_cast<int>(c));
    free_parameters += 3 - held.sum();
    if (held.sum() > 0) {
      std::vector<int> constant;
      for (int i = 0; i < 3; ++i)
        if (held[i]) constant.push_back(i);
      problem.SetManifold(theta[c].data(), new ceres::SubsetManifold(3, constant));
    }
    const double sigma_rel = set.cameras[c].sigma_focal_rel;
    if (options.estimate_focal && sigma_rel > 0.0) {
      problem.AddResidualBlock(new FocalPriorResidual(sigma_rel), nullptr, &focal[c]);
      residuals += 1;
      free_parameters += 1;
    } else {
      problem.SetParameterBlockConstant(&focal[c]);
    }
  }
  for (size_t i = 0; i < ni; ++i) {
    if (!image_used[i]) continue;
    if (options.estimate_attitudes) {
      problem.AddResidualBlock(new AttitudePriorResidual(set.images[i].SigmaStRad()),
                               nullptr, attitude[i].data());
      residuals += 3;
      free_parameters += 3;
    } else {
      problem.SetParameterBlockConstant(attitude[i].data());
    }
    if (options.estimate_positions) {
      problem.AddResidualBlock(new PositionPriorResidual(set.images[i].sigma_pos_m),
                               nullptr, position[i].data());
      residuals += 3;
      free_parameters += 3;
    } else {
      problem.SetParameterBlockConstant(position[i].data());
    }
  }
  ceres::ParameterBlockOrdering* ordering = new ceres::ParameterBlockOrdering;
  for (size_t k = 0; k < np; ++k) {
    if (!point_used[k]) continue;
    const Point& p = set.points[k];
    if (p.role == PointRole::kControl) {
      if (options.estimate_points && p.sigma_e_m && p.sigma_n_m && p.sigma_u_m) {
        const Geodetic g = p.GeodeticRad();
        problem.AddResidualBlock(
            new PointPriorResidual(
                p.EcefM(), g.lat_rad, g.lon_rad,
                Eigen::Vector3d(*p.sigma_e_m, *p.sigma_n_m, *p.sigma_u_m)),
            nullptr, point[k].data());
        residuals += 3;
        free_parameters += 3;
      } else {
        problem.SetParameterBlockConstant(point[k].data());
        continue;
      }
    } else {
      free_parameters += 3;
      if (height_of[k]) {
        problem.AddResidualBlock(
            new HeightResidual(height_of[k]->height_m, height_of[k]->sigma_m), nullptr,
            point[k].data());
        residuals += 1;
      }
    }
    ordering->AddElementToGroup(point[k].data(), 0);  // eliminated first (Schur)
  }
  std::vector<double*> blocks;
  problem.GetParameterBlocks(&blocks);
  for (double* b : blocks)
    if (!ordering->IsMember(b)) ordering->AddElementToGroup(b, 1);

  ceres::Solver::Options so;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  result->parameter_blocks = problem.NumParameterBlocks();
  result->residual_blocks = problem.NumResidualBlocks();
  const bool sparse = result->parameter_blocks > options.sparse_threshold_blocks;
  so.linear_solver_type = sparse ? ceres::SPARSE_SCHUR : ceres::DENSE_SCHUR;
  result->linear_solver = sparse ? "SPARSE_SCHUR" : "DENSE_SCHUR";
  so.linear_solver_ordering.reset(ordering);
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = 1e-14;
  so.parameter_tolerance = 1e-14;
  so.gradient_tolerance = 1e-16;
  so.num_threads = options.num_threads;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  if (summary.termination_type == ceres::FAILURE) {
    *error = "ceres failed: " + summary.message;
    return false;
  }
  cal.iterations = static_cast<int>(summary.iterations.size()) - 1;
  cal.final_cost = summary.final_cost;
  cal.converged = summary.termination_type == ceres::CONVERGENCE;
  cal.termination = ceres::TerminationTypeToString(summary.termination_type) +
                    std::string(": ") + summary.message;
  cal.degrees_of_freedom = residuals - free_parameters;
  if (cal.degrees_of_freedom > 0) {
    const double chi2 = 2.0 * summary.final_cost;
    cal.sigma0 = std::sqrt(chi2 / cal.degrees_of_freedom);
    const double cdf = ChiSquareCdf(chi2, cal.degrees_of_freedom);
    cal.chi2_p_value = 2.0 * std::min(cdf, 1.0 - cdf);
  }

  // Marginal covariances: per camera theta and focal, then every adjusted point, in two
  // calls: at scale the sparse path serves a few columns (the angles) but refuses
  // thousands (the points), and the angles' covariance must not be lost with them.
  std::vector<const double*> wanted;
  std::vector<int> point_slot(np, -1);
  for (size_t c = 0; c < nc; ++c)
    if (camera_used[c]) {
      wanted.push_back(theta[c].data());
      wanted.push_back(&focal[c]);
    }
  std::vector<const double*> wanted_points;
  for (size_t k = 0; k < np; ++k)
    if (point_used[k] && !problem.IsParameterBlockConstant(point[k].data())) {
      point_slot[k] = static_cast<int>(wanted_points.size());
      wanted_points.push_back(point[k].data());
    }
  std::vector<Eigen::MatrixXd> cov, point_cov;
  std::string why;
  const bool have_cov =
      MarginalCovariances(&problem, wanted, CovarianceOptions{}, &cov, &why);
  if (!have_cov) result->warnings.push_back("no covariance: " + why);
  const bool have_point_cov =
      have_cov && !wanted_points.empty() &&
      MarginalCovariances(&problem, wanted_points, CovarianceOptions{}, &point_cov, &why);
  if (have_cov && !wanted_points.empty() && !have_point_cov)
    result->warnings.push_back("no point covariances: " + why);

  size_t slot = 0;
  for (size_t c = 0; c < nc; ++c) {
    if (!camera_used[c]) continue;
    CameraCalibration cc;
    cc.camera = static_cast<int>(c);
    cc.theta_rad = V(theta[c]);
    cc.held = HeldAngles(options.held, static_cast<int>(c));
    cc.focal_m = set.cameras[c].focal_m * (1.0 + focal[c]);
    if (have_cov) {
      cc.covariance_rad2 = Eigen::Matrix3d(cov[slot]);
      if (!problem.IsParameterBlockConstant(&focal[c]))
        cc.sd_focal_m = set.cameras[c].focal_m * std::sqrt(cov[slot + 1](0, 0));
    }
    slot += 2;
    cal.cameras.push_back(cc);
  }
  for (size_t i = 0; i < set.observations.size(); ++i) {
    const Observation& o = set.observations[i];
    if (!point_used[o.point] || set.points[o.point].role == PointRole::kCheck) continue;
    const int c = set.images[o.image].camera;
    Eigen::Vector2d pixel;
    if (!ProjectPoint(PinholeOf(set.cameras[c]), PoseOf(exposures[o.image]), V(theta[c]),
                      focal[c], V(attitude[o.image]), V(position[o.image]),
                      V(point[o.point]), &pixel))
      continue;
    ObservationResidual r;
    r.observation = static_cast<int>(i);
    r.res_col_px = pixel.x() - o.col_px;
    r.res_row_px = pixel.y() - o.row_px;
    r.norm_res = std::hypot(r.res_col_px, r.res_row_px) / o.sigma_px;
    cal.residuals.push_back(r);
  }

  // Check points, located with the adjusted calibration: georef over the checks only.
  GeorefResult checks;
  {
    GeorefContext cc;
    ImageSet only_checks = set;
    for (Point& p : only_checks.points)
      if (p.role == PointRole::kObject) p.role = PointRole::kControl;
    GeorefOptions go;
    go.height = options.height;
    if (!MakeGeorefContext(only_checks, CalibrationInputs(set, cal), &cc, error) ||
        !RunGeoref(cc, go, &checks, error))
      return false;
    for (const std::string& w : checks.warnings) result->warnings.push_back(w);
  }
  result->checks = checks.checks;
  for (size_t k = 0; k < np; ++k) {
    const Point& p = set.points[k];
    LocatedPoint lp;
    lp.point = static_cast<int>(k);
    lp.n_images = n_images[k];
    lp.n_observations = static_cast<int>(obs_of_point[k].size());
    if (p.role == PointRole::kCheck) {
      for (const LocatedPoint& c : checks.points)
        if (c.point == lp.point) lp = c;
    } else if (point_used[k] && !problem.IsParameterBlockConstant(point[k].data())) {
      lp.located = true;
      lp.method = height_of[k] ? "single" : "multi";
      lp.solver = "adjust";
      lp.position_m = V(point[k]);
      if (height_of[k]) {
        lp.height_used_m = height_of[k]->height_m;
        lp.height_sigma_m = height_of[k]->sigma_m;
      }
      if (have_point_cov) lp.covariance_m2 = Eigen::Matrix3d(point_cov[point_slot[k]]);
      std::vector<LineOfSight> lines;
      for (int o : obs_of_point[k])
        lines.push_back(MakeLineOfSight(set, exposures, CalibrationInputs(set, cal), o));
      lp.convergence_rad = LargestConvergenceAngle(lines);
      lp.iterations = cal.iterations;
      FinishLocatedPoint(set, &lp);
    } else {
      lp.note = point_used[k] ? "held at the catalogue" : "not observed";
    }
    result->points.push_back(lp);
  }
  cal.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (options.compare_two_step) {
    CalibrationData data;
    CalibrateOptions co;
    co.hold_unobservable = true;
    co.ceres.num_threads = options.num_threads;
    std::string e2;
    GeorefContext tc;
    GeorefOptions go;
    go.height = options.height;
    if (BuildCalibrationData(set, &data, &e2) &&
        RunCalibration(data, co, &result->two_step_calibration, &e2) &&
        MakeGeorefContext(
            set, CalibrationInputs(set, result->two_step_calibration.results.front()),
            &tc, &e2) &&
        RunGeoref(tc, go, &result->two_step_georef, &e2)) {
      result->two_step_done = true;
    } else {
      result->two_step_error = e2;
    }
  }
  return true;
}

}  // namespace boresight
