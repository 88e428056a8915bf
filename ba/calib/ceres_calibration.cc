// Solves the Ceres problem of a calibration (see ceres_calibration.h), assembled by
// calibration_problem.h: blocks that are not estimated stay in the problem as constants,
// so every residual has the same five blocks; held angles use a SubsetManifold.
// Covariance of theta and focal comes from MarginalCovariances (covariance.h): rank
// deficiency is reported, not hidden.
#include "ba/calib/ceres_calibration.h"

#include <array>
#include <chrono>
#include <cstdio>
#include <cmath>

#include <ceres/ceres.h>
#include <Eigen/Dense>

#include "ba/calib/calibration_problem.h"
#include "ba/calib/covariance.h"
#include "ba/calib/problem_terms.h"
#include "ba/stats/chi_square.h"

namespace boresight {

bool CeresCalibrationOptions::IsValid(std::string* why) const {
  if (!(robust_scale_px > 0.0)) {
    *why = "robust_scale_px must be > 0";
    return false;
  }
  if (!(reject_sigma == 0.0 || reject_sigma >= 2.0)) {
    *why = "reject_sigma must be 0 (off) or >= 2, found " + std::to_string(reject_sigma);
    return false;
  }
  if (max_reject_rounds < 1) {
    *why = "max_reject_rounds must be >= 1";
    return false;
  }
  if (max_iterations < 1) {
    *why = "max_iterations must be >= 1";
    return false;
  }
  if (num_threads < 1) {
    *why = "num_threads must be >= 1";
    return false;
  }
  for (const Eigen::Vector3i& h : held) {
    if (h.sum() == 3) {
      *why = "all three angles of a camera are held: nothing to estimate";
      return false;
    }
  }
  return true;
}

namespace {

using Parameters = CalibrationParameters;

class TraceCallback : public ceres::IterationCallback {
 public:
  TraceCallback(const Parameters* p, CalibrationResult* r) : params_(p), result_(r) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    for (size_t c = 0; c < params_->theta.size(); ++c) {
      const Block3& t = params_->theta[c];
      result_->trace.push_back({s.iteration, static_cast<int>(c),
                                Eigen::Vector3d(t[0], t[1], t[2])});
    }
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const Parameters* params_;
  CalibrationResult* result_;
};

}  // namespace

namespace {

// One solve with options.excluded_sightings left out.
bool SolveOnce(const CalibrationData& data, const CeresCalibrationOptions& options,
               CalibrationResult* result, std::string* error) {
  const auto start = std::chrono::steady_clock::now();
  const ImageSet& set = *data.set;
  *result = CalibrationResult{};
  result->solver = "ceres";

  CalibrationProblem built;
  if (!BuildCalibrationProblem(data, options, &built, error)) return false;
  Parameters& p = built.params;
  ceres::Problem& problem = *built.problem;
  const std::vector<bool>& camera_used = built.camera_used;
  const std::vector<bool>& point_used = built.point_used;
  const int residual_count = built.residual_count;
  const int free_parameters = built.free_parameters;

  ceres::Solver::Options solver_options;
  solver_options.minimizer_type = ceres::TRUST_REGION;
  solver_options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  const int blocks = problem.NumParameterBlocks();
  solver_options.linear_solver_type =
      blocks > options.sparse_threshold_blocks ? ceres::SPARSE_SCHUR : ceres::DENSE_SCHUR;
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.function_tolerance = options.function_tolerance;
  solver_options.parameter_tolerance = options.parameter_tolerance;
  solver_options.gradient_tolerance = options.gradient_tolerance;
  solver_options.num_threads = options.num_threads;
  solver_options.logging_type = ceres::SILENT;
  TraceCallback trace(&p, result);
  if (options.trace) {
    solver_options.callbacks.push_back(&trace);
    solver_options.update_state_every_iteration = true;
  }
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);

  result->iterations = static_cast<int>(summary.iterations.size()) - 1;
  result->final_cost = summary.final_cost;
  result->converged = summary.termination_type == ceres::CONVERGENCE;
  result->termination = ceres::TerminationTypeToString(summary.termination_type) +
                        std::string(": ") + summary.message;
  if (summary.termination_type == ceres::FAILURE) {
    *error = "ceres failed: " + summary.message;
    return false;
  }
  result->degrees_of_freedom = residual_count - free_parameters;
  if (result->degrees_of_freedom > 0) {
    const double chi2 = 2.0 * summary.final_cost;
    result->sigma0 = std::sqrt(chi2 / result->degrees_of_freedom);
    // Two-sided p-value of the variance test: small means the sigmas do not fit.
    const double cdf = ChiSquareCdf(chi2, result->degrees_of_freedom);
    result->chi2_p_value = 2.0 * std::min(cdf, 1.0 - cdf);
  }

  // Covariance of theta and focal of every camera, all other free blocks marginalised.
  std::vector<const double*> wanted;
  for (size_t c = 0; c < set.cameras.size(); ++c) {
    if (!camera_used[c]) continue;
    wanted.push_back(p.theta[c].data());
    wanted.push_back(&p.focal[c]);
  }
  std::vector<Eigen::MatrixXd> covariances;
  bool have_covariance = false;
  if (options.compute_covariance) {
    std::string why;
    have_covariance =
        MarginalCovariances(&problem, wanted, CovarianceOptions{}, &covariances, &why);
    if (!have_covariance) result->warnings.push_back(why);
  }

  for (size_t c = 0; c < set.cameras.size(); ++c) {
    if (!camera_used[c]) continue;
    CameraCalibration cal;
    cal.camera = static_cast<int>(c);
    cal.theta_rad = Eigen::Vector3d(p.theta[c][0], p.theta[c][1], p.theta[c][2]);
    cal.held = HeldAngles(options.held, static_cast<int>(c));
    cal.focal_m = set.cameras[c].focal_m * (1.0 + p.focal[c]);
    if (have_covariance) {
      const size_t slot = 2 * (result->cameras.size());
      cal.covariance_rad2 = Eigen::Matrix3d(covariances[slot]);
      if (!problem.IsParameterBlockConstant(&p.focal[c]))
        cal.sd_focal_m = set.cameras[c].focal_m * std::sqrt(covariances[slot + 1](0, 0));
    }
    result->cameras.push_back(cal);
  }
  for (const Sighting& s : data.sightings) {
    auto v = [](const Block3& b) { return Eigen::Vector3d(b[0], b[1], b[2]); };
    ObservationResidual r;
    if (PixelResidual(data, s, v(p.theta[s.camera]), p.focal[s.camera], v(p.attitude[s.image]),
                      v(p.position[s.image]), v(p.point[s.point]), &r))
      result->residuals.push_back(r);
  }
  if (options.estimate_points) {
    result->points_m.assign(set.points.size(), std::nullopt);
    result->point_covariances_m2.assign(set.points.size(), std::nullopt);
    std::vector<const double*> point_blocks;
    std::vector<int> point_index;
    for (size_t k = 0; k < set.points.size(); ++k) {
      if (!point_used[k] || problem.IsParameterBlockConstant(p.point[k].data())) continue;
      result->points_m[k] = Eigen::Vector3d(p.point[k][0], p.point[k][1], p.point[k][2]);
      point_blocks.push_back(p.point[k].data());
      point_index.push_back(static_cast<int>(k));
    }
    std::vector<Eigen::MatrixXd> point_cov;
    std::string why;
    if (have_covariance && !point_blocks.empty() &&
        MarginalCovariances(&problem, point_blocks, CovarianceOptions{}, &point_cov, &why)) {
      for (size_t i = 0; i < point_index.size(); ++i)
        result->point_covariances_m2[point_index[i]] = Eigen::Matrix3d(point_cov[i]);
    }
  }
  result->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
                        .count();
  return true;
}

}  // namespace

bool SolveCeres(const CalibrationData& data, const CeresCalibrationOptions& options,
                CalibrationResult* result, std::string* error) {
  if (!options.IsValid(error)) return false;
  if (options.reject_sigma <= 0.0) return SolveOnce(data, options, result, error);
  CeresCalibrationOptions round = options;
  round.excluded_sightings.resize(data.sightings.size(), false);
  std::vector<bool> is_sighting(data.set->observations.size(), false);
  std::vector<int> sighting_of(data.set->observations.size(), -1);
  for (size_t k = 0; k < data.sightings.size(); ++k)
    sighting_of[data.sightings[k].observation] = static_cast<int>(k);
  int rounds = 0;
  double seconds = 0.0;
  while (true) {
    if (!SolveOnce(data, round, result, error)) return false;
    seconds += result->seconds;
    ++rounds;
    int added = 0;
    for (const ObservationResidual& r : result->residuals) {
      const int k = sighting_of[r.observation];
      if (!round.excluded_sightings[k] && r.norm_res > options.reject_sigma) {
        round.excluded_sightings[k] = true;
        ++added;
      }
    }
    if (added == 0 || rounds >= options.max_reject_rounds) break;
  }
  int rejected = 0;
  for (ObservationResidual& r : result->residuals) {
    r.outlier = round.excluded_sightings[sighting_of[r.observation]];
    rejected += r.outlier ? 1 : 0;
  }
  result->rejected_observations = rejected;
  result->seconds = seconds;
  if (rejected > 0) {
    char buf[160];
    std::snprintf(buf, sizeof(buf),
                  "rejected %d of %zu observations with |residual| / sigma_px > %g (%d "
                  "solves); residuals.csv marks them outlier = 1",
                  rejected, data.sightings.size(), options.reject_sigma, rounds);
    result->warnings.push_back(buf);
  }
  return true;
}

}  // namespace boresight
