// One small Ceres problem per point. Blocks that are not estimated stay as constants
// so every collinearity residual has its five blocks; the focal block is the relative
// correction of the *calibrated* focal length (PinholeCamera built with it).
#include "ba/georef/locate.h"

#include <ceres/ceres.h>

#include <array>
#include <cmath>
#include <map>
#include <memory>

#include "ba/calib/covariance.h"
#include "ba/calib/problem_terms.h"
#include "residuals/collinearity_residual.h"
#include "residuals/gaussian_prior_residual.h"
#include "residuals/height_residual.h"
#include "residuals/prior_residuals.h"

namespace boresight {

bool LocateOptions::IsValid(std::string* why) const {
  if (max_iterations < 1) {
    *why = "max_iterations must be >= 1";
    return false;
  }
  if (!(initial_trust_region_radius > 0.0)) {
    *why = "initial_trust_region_radius must be > 0";
    return false;
  }
  return true;
}

namespace {

using Block3 = std::array<double, 3>;

// The camera with the calibration's focal length in place of the model one.
PinholeCamera CalibratedPinhole(const Camera& camera, const CameraCalibrationInput& cal) {
  PinholeCamera p = PinholeOf(camera);
  p.focal_m = cal.focal_m;
  return p;
}

}  // namespace

bool BuildLocateProblem(const GeorefContext& context,
                        const std::vector<int>& observations,
                        const std::optional<HeightConstraint>& height,
                        const Eigen::Vector3d& initial_m, const LocateOptions& options,
                        LocateProblem* out, std::string* error) {
  if (!options.IsValid(error)) return false;
  const ImageSet& set = *context.set;
  std::map<int, Block3>& theta = out->theta;
  std::map<int, double>& focal = out->focal;
  std::map<int, Block3>& attitude = out->attitude;
  std::map<int, Block3>& position = out->position;
  theta.clear();
  focal.clear();
  attitude.clear();
  position.clear();
  out->point = {initial_m.x(), initial_m.y(), initial_m.z()};
  out->theta_propagated = out->focal_propagated = false;
  out->problem = std::make_unique<ceres::Problem>();
  ceres::Problem& problem = *out->problem;
  for (int k : observations) {
    const Observation& o = set.observations[k];
    const Image& image = set.images[o.image];
    const int c = image.camera;
    const CameraCalibrationInput& cal = context.calibration[c];
    auto [t, new_camera] = theta.try_emplace(
        c, Block3{cal.theta_rad[0], cal.theta_rad[1], cal.theta_rad[2]});
    double* df = &focal.try_emplace(c, 0.0).first->second;
    double* delta = attitude.try_emplace(o.image, Block3{0, 0, 0}).first->second.data();
    double* dr = position.try_emplace(o.image, Block3{0, 0, 0}).first->second.data();
    MeasuredPose pose;
    pose.c_je_measured = context.exposures[o.image].c_je;
    pose.position_m = context.exposures[o.image].position_m;
    const PinholeCamera pinhole = CalibratedPinhole(set.cameras[c], cal);
    Eigen::Vector2d pixel;
    if (!ProjectPoint(pinhole, pose, cal.theta_rad, 0.0, Eigen::Vector3d::Zero(),
                      Eigen::Vector3d::Zero(), initial_m, &pixel)) {
      *error = "the initial position of point '" + o.point_id +
               "' is not in front of the camera of image '" + o.image_id + "'";
      return false;
    }
    problem.AddResidualBlock(
        new CollinearityResidual(pinhole, pose, {o.col_px, o.row_px, o.sigma_px}),
        nullptr, t->second.data(), df, delta, dr, out->point.data());
  }
  for (auto& [c, t] : theta) {
    const CameraCalibrationInput& cal = context.calibration[c];
    Eigen::Matrix3d w;
    if (options.propagate_theta && cal.covariance_rad2 && cal.held.sum() < 3 &&
        SqrtInformationOf(*cal.covariance_rad2, cal.held, &w)) {
      problem.AddResidualBlock(new GaussianPriorResidual(cal.theta_rad, w), nullptr,
                               t.data());
      if (cal.held.sum() > 0) {
        std::vector<int> constant;
        for (int i = 0; i < 3; ++i)
          if (cal.held[i]) constant.push_back(i);
        problem.SetManifold(t.data(), new ceres::SubsetManifold(3, constant));
      }
      out->theta_propagated = true;
    } else {
      problem.SetParameterBlockConstant(t.data());
    }
    if (options.propagate_focal && cal.sd_focal_m && *cal.sd_focal_m > 0.0) {
      problem.AddResidualBlock(new FocalPriorResidual(*cal.sd_focal_m / cal.focal_m),
                               nullptr, &focal[c]);
      out->focal_propagated = true;
    } else {
      problem.SetParameterBlockConstant(&focal[c]);
    }
  }
  for (auto& [i, d] : attitude) {
    if (options.estimate_attitudes && set.images[i].SigmaStRad().minCoeff() > 0.0)
      problem.AddResidualBlock(new AttitudePriorResidual(set.images[i].SigmaStRad()),
                               nullptr, d.data());
    else
      problem.SetParameterBlockConstant(d.data());
  }
  for (auto& [i, d] : position) {
    if (options.estimate_positions)
      problem.AddResidualBlock(new PositionPriorResidual(set.images[i].sigma_pos_m),
                               nullptr, d.data());
    else
      problem.SetParameterBlockConstant(d.data());
  }
  if (height)
    problem.AddResidualBlock(new HeightResidual(height->height_m, height->sigma_m),
                             nullptr, out->point.data());
  return true;
}

bool LocatePoint(const GeorefContext& context, const std::vector<int>& observations,
                 const std::optional<HeightConstraint>& height,
                 const Eigen::Vector3d& initial_m, const LocateOptions& options,
                 PointSolution* solution, std::string* error) {
  *solution = PointSolution{};
  LocateProblem built;
  if (!BuildLocateProblem(context, observations, height, initial_m, options, &built,
                          error))
    return false;
  const ImageSet& set = *context.set;
  ceres::Problem& problem = *built.problem;
  std::map<int, Block3>& theta = built.theta;
  std::map<int, double>& focal = built.focal;
  std::map<int, Block3>& attitude = built.attitude;
  std::map<int, Block3>& position = built.position;
  Block3& point = built.point;
  solution->theta_propagated = built.theta_propagated;
  solution->focal_propagated = built.focal_propagated;

  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.max_iterations;
  so.initial_trust_region_radius = options.initial_trust_region_radius;
  so.function_tolerance = 1e-12;
  so.parameter_tolerance = 1e-12;
  so.gradient_tolerance = 1e-14;
  so.logging_type = ceres::SILENT;
  if (options.solve) {
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    if (summary.termination_type == ceres::FAILURE) {
      *error = "ceres failed: " + summary.message;
      return false;
    }
    solution->iterations = static_cast<int>(summary.iterations.size()) - 1;
    solution->converged = summary.termination_type == ceres::CONVERGENCE;
    solution->final_cost = summary.final_cost;
  } else {
    solution->converged = true;
    problem.Evaluate(ceres::Problem::EvaluateOptions(), &solution->final_cost, nullptr,
                     nullptr, nullptr);
  }
  solution->position_m = Eigen::Vector3d(point[0], point[1], point[2]);

  auto v = [](const Block3& b) { return Eigen::Vector3d(b[0], b[1], b[2]); };
  for (int k : observations) {
    const Observation& o = set.observations[k];
    const int c = set.images[o.image].camera;
    MeasuredPose pose;
    pose.c_je_measured = context.exposures[o.image].c_je;
    pose.position_m = context.exposures[o.image].position_m;
    Eigen::Vector2d pixel;
    if (!ProjectPoint(CalibratedPinhole(set.cameras[c], context.calibration[c]), pose,
                      v(theta[c]), focal[c], v(attitude[o.image]), v(position[o.image]),
                      solution->position_m, &pixel))
      continue;
    ObservationResidual r;
    r.observation = k;
    r.res_col_px = pixel.x() - o.col_px;
    r.res_row_px = pixel.y() - o.row_px;
    r.norm_res = std::hypot(r.res_col_px, r.res_row_px) / o.sigma_px;
    solution->residuals.push_back(r);
  }
  if (options.compute_covariance) {
    std::vector<Eigen::MatrixXd> cov;
    std::string why;
    if (MarginalCovariances(&problem, {point.data()}, CovarianceOptions{}, &cov, &why))
      solution->covariance_m2 = Eigen::Matrix3d(cov[0]);
    else
      solution->covariance_warning = why;
  }
  return true;
}

}  // namespace boresight
