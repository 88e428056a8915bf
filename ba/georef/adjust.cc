// Assembly of the joint problem. Initial values: theta 0 (the model mounting), objects
// from the lines of sight with theta 0 (or the height source when seen once): the
// boresight error of ~10' moves them by ~2 km, well inside Ceres' reach.
#include "ba/georef/adjust.h"

#include <ceres/ceres.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>

#include "ba/calib/covariance.h"
#include "ba/calib/problem_terms.h"
#include "ba/calib/schur_covariance.h"
#include "ba/calib/sightings.h"
#include "ba/geometry/wgs84.h"
#include "ba/stats/chi_square.h"
#include "residuals/collinearity_residual.h"
#include "residuals/height_residual.h"
#include "residuals/prior_residuals.h"

namespace boresight {

bool AdjustOptions::IsValid(std::string* why) const {
  if (max_iterations < 1 || dense_schur_max_columns < 0) {
    *why = "max_iterations must be >= 1, dense_schur_max_columns >= 0";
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

// Consecutive 3-parameter blocks inside one buffer.
struct Blocks3 {
  double* first;
  double* operator[](size_t k) const { return first + 3 * k; }
};
Eigen::Vector3d V(const double* b) { return Eigen::Vector3d(b[0], b[1], b[2]); }
void Set3(double* b, const Eigen::Vector3d& v) { Eigen::Map<Eigen::Vector3d>(b, 3) = v; }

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
  // Every block in one buffer: Ceres orders the blocks of an elimination group by
  // address, so one buffer makes the order (and every sum) the same in every run.
  std::vector<double> buffer(4 * nc + 6 * ni + 3 * np, 0.0);
  double* const b0 = buffer.data();
  Blocks3 theta{b0}, attitude{b0 + 4 * nc}, position{b0 + 4 * nc + 3 * ni},
      point{b0 + 4 * nc + 6 * ni};
  double* const focal = b0 + 3 * nc;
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
        Set3(point[k], p.EcefM());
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
    Set3(point[k], x);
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
        nullptr, theta[c], &focal[c], attitude[o.image],
        position[o.image], point[o.point]);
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
      problem.SetManifold(theta[c], new ceres::SubsetManifold(3, constant));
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
                               nullptr, attitude[i]);
      residuals += 3;
      free_parameters += 3;
    } else {
      problem.SetParameterBlockConstant(attitude[i]);
    }
    if (options.estimate_positions) {
      problem.AddResidualBlock(new PositionPriorResidual(set.images[i].sigma_pos_m),
                               nullptr, position[i]);
      residuals += 3;
      free_parameters += 3;
    } else {
      problem.SetParameterBlockConstant(position[i]);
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
            nullptr, point[k]);
        residuals += 3;
        free_parameters += 3;
      } else {
        problem.SetParameterBlockConstant(point[k]);
        continue;
      }
    } else {
      free_parameters += 3;
      if (height_of[k]) {
        problem.AddResidualBlock(
            new HeightResidual(height_of[k]->height_m, height_of[k]->sigma_m), nullptr,
            point[k]);
        residuals += 1;
      }
    }
    ordering->AddElementToGroup(point[k], 0);  // eliminated first (Schur)
  }
  std::vector<double*> blocks;
  problem.GetParameterBlocks(&blocks);
  for (double* b : blocks)
    if (!ordering->IsMember(b)) ordering->AddElementToGroup(b, 1);

  // The reduced camera system (everything but the points) is dense when the points are
  // seen in many images, so its size, not the block count, picks the solver: DENSE_SCHUR
  // factorises it as one matrix; SPARSE_SCHUR would store the same dense matrix as a map
  // of 3x3 cells with a look-up and a lock per update (docs/performance.md).
  int reduced_columns = 0;
  for (double* b : blocks)
    if (ordering->GroupId(b) == 1 && !problem.IsParameterBlockConstant(b))
      reduced_columns += problem.ParameterBlockTangentSize(b);
  result->reduced_columns = reduced_columns;
  ceres::Solver::Options so;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  result->parameter_blocks = problem.NumParameterBlocks();
  result->residual_blocks = problem.NumResidualBlocks();
  const bool sparse = reduced_columns > options.dense_schur_max_columns;
  so.linear_solver_type = sparse ? ceres::SPARSE_SCHUR : ceres::DENSE_SCHUR;
  result->linear_solver = sparse ? "SPARSE_SCHUR" : "DENSE_SCHUR";
  so.linear_solver_ordering.reset(ordering);
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = 1e-14;
  so.parameter_tolerance = 1e-14;
  so.gradient_tolerance = 1e-16;
  // One thread: Ceres sums residual blocks and Schur cells in a thread-dependent order,
  // so a multi-threaded solve differs in its last digits from run to run, and at 117,600
  // observations two threads were no faster (11.21 s vs 11.32 s wall,
  // docs/performance.md). The outputs are byte-identical instead.
  so.num_threads = 1;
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
  AdjustTimings& time = result->timings;
  for (size_t i = 1; i < summary.iterations.size(); ++i)
    time.iteration_seconds.push_back(summary.iterations[i].iteration_time_in_seconds);
  time.solve_seconds = summary.total_time_in_seconds;
  time.linear_solver_seconds = summary.linear_solver_time_in_seconds;
  time.jacobian_seconds = summary.jacobian_evaluation_time_in_seconds;
  time.residual_seconds = summary.residual_evaluation_time_in_seconds;
  result->schur_structure = summary.schur_structure_used;

  // Marginal covariances by the Schur complement: the points eliminated once, the
  // reduced system inverted once, then a 3x3 back-substitution per point, so every
  // point of a million-observation adjustment gets its covariance.
  const auto cov_start = std::chrono::steady_clock::now();
  SchurCovarianceInput wanted;
  std::vector<int> point_slot(np, -1);
  for (size_t c = 0; c < nc; ++c)
    if (camera_used[c]) {
      wanted.wanted.push_back(theta[c]);
      wanted.wanted.push_back(&focal[c]);
    }
  for (size_t k = 0; k < np; ++k)
    if (point_used[k] && !problem.IsParameterBlockConstant(point[k])) {
      point_slot[k] = static_cast<int>(wanted.eliminated.size());
      wanted.eliminated.push_back(point[k]);
      wanted.eliminated_names.push_back("point " + set.points[k].id);
    }
  wanted.drop_singular = true;  // a point seen along one line loses only its own
  SchurCovariances covariances;
  std::string why;
  bool have_cov = SchurMarginalCovariances(&problem, wanted, CovarianceOptions{},
                                           &covariances, &why);
  bool have_point_cov = have_cov;
  if (!have_cov) {
    // The angles' covariance must not be lost with the points': MarginalCovariances
    // serves a few columns of any size of problem (sparse LDL^T above 4000 columns).
    result->warnings.push_back("no point covariances: " + why);
    have_cov = MarginalCovariances(&problem, wanted.wanted, CovarianceOptions{},
                                   &covariances.wanted, &why);
    if (!have_cov) result->warnings.push_back("no covariance of the angles: " + why);
  }
  if (!covariances.dropped.empty()) {
    char figure[64];
    std::snprintf(figure, sizeof(figure), "%.3g", covariances.dropped.front().second);
    result->warnings.push_back(
        "no covariance for " + std::to_string(covariances.dropped.size()) +
        " points whose own information is rank-deficient (dropped from the others' "
        "covariance; first: " + wanted.eliminated_names[covariances.dropped.front().first] +
        ", condition number " + figure + ")");
  }
  const std::vector<Eigen::MatrixXd>& cov = covariances.wanted;
  const std::vector<Eigen::MatrixXd>& point_cov = covariances.eliminated;
  time.covariance_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - cov_start).count();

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
    } else if (point_used[k] && !problem.IsParameterBlockConstant(point[k])) {
      lp.located = true;
      lp.method = height_of[k] ? "single" : "multi";
      lp.solver = "adjust";
      lp.position_m = V(point[k]);
      if (height_of[k]) {
        lp.height_used_m = height_of[k]->height_m;
        lp.height_sigma_m = height_of[k]->sigma_m;
      }
      if (have_point_cov && point_cov[point_slot[k]].size() == 9)
        lp.covariance_m2 = Eigen::Matrix3d(point_cov[point_slot[k]]);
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
