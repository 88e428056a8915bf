// The builder (see estimation_problem.h). Blocks that are not estimated stay in the
// problem as constants, so every measurement residual has all its blocks (six for the
// collinearity, five for the direction residual); held angles are a SubsetManifold. The
// loss scale is whitened like the residuals (px / sigma_px).
#include "ba/estimation/estimation_problem.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>

#include "residuals/clocked_collinearity_residual.h"
#include "residuals/collinearity_residual.h"
#include "residuals/direction_residual.h"
#include "residuals/gaussian_prior_residual.h"
#include "residuals/height_residual.h"
#include "residuals/joint_attitude_prior_residual.h"
#include "residuals/prior_residuals.h"
#include "residuals/theta_model_residual.h"

namespace boresight {
namespace {

ceres::LossFunction* MakeLoss(const ProblemSpec& spec, double sigma_px) {
  const double scale = spec.robust_scale_px / sigma_px;
  switch (spec.robust) {
    case RobustLoss::kNone: return nullptr;
    case RobustLoss::kHuber: return new ceres::HuberLoss(scale);
    case RobustLoss::kCauchy: return new ceres::CauchyLoss(scale);
  }
  return nullptr;
}

void Set3(double* b, const Eigen::Vector3d& v) { b[0] = v.x(), b[1] = v.y(), b[2] = v.z(); }

// The held components of every 3-vector of a theta block `width` wide.
std::vector<int> HeldIndices(const Eigen::Vector3i& held, int width) {
  std::vector<int> constant;
  for (int j = 0; j < width; j += 3)
    for (int i = 0; i < 3; ++i)
      if (held[i]) constant.push_back(j + i);
  return constant;
}

// theta0 + sum_j basis_j term_j.
Eigen::Vector3d ModelTheta(const Eigen::Vector3d& theta0,
                           const std::vector<Eigen::Vector3d>& terms,
                           const std::vector<double>& basis) {
  Eigen::Vector3d theta = theta0;
  for (size_t j = 0; j < basis.size() && j < terms.size(); ++j)
    theta += basis[j] * terms[j];
  return theta;
}

// A measurement residual as the problem holds it: through the exposure's theta model
// when the problem has terms, else as it is (the problem as before the terms).
ceres::CostFunction* WithThetaModel(ceres::CostFunction* cost, const ImageSpec& image) {
  if (image.theta_basis.empty()) return cost;
  return new ThetaModelResidual(std::unique_ptr<ceres::CostFunction>(cost),
                                image.theta_basis);
}

}  // namespace

Eigen::Vector3d EstimationProblem::ThetaAt(int c, int i) const {
  std::vector<Eigen::Vector3d> terms;
  for (size_t j = 0; j < nt_; ++j) terms.push_back(ThetaTerm(c, static_cast<int>(j)));
  return ModelTheta(Theta(c), terms, spec_.images[i].theta_basis);
}

bool EstimationProblem::IsFree(const double* block) const {
  double* b = const_cast<double*>(block);
  return problem_->HasParameterBlock(b) && !problem_->IsParameterBlockConstant(b);
}

std::vector<double*> EstimationProblem::EliminatedBlocks() {
  std::vector<double*> out;
  for (size_t k = 0; k < spec_.points.size(); ++k)
    if (point_used_[k] && IsFree(point(static_cast<int>(k))))
      out.push_back(point(static_cast<int>(k)));
  return out;
}

int EstimationProblem::ReducedColumns() const {
  std::vector<double*> blocks;
  problem_->GetParameterBlocks(&blocks);
  const double* first_point = buffer_.data() + CameraEnd() + 6 * ni_;
  int columns = 0;
  for (double* b : blocks)
    if (b < first_point && !problem_->IsParameterBlockConstant(b))
      columns += problem_->ParameterBlockTangentSize(b);
  return columns;
}

MeasuredPose EstimationProblem::PoseOf(const MeasurementSpec& m) const {
  const MeasuredPose& pose = spec_.images[m.image].pose;
  return spec_.cameras[m.camera].clock_sigma_s ? ShiftedPose(pose, Clock(m.camera)) : pose;
}

bool EstimationProblem::MeasurementResidual(size_t index, ObservationResidual* r) const {
  const MeasurementSpec& m = spec_.measurements[index];
  Eigen::Vector2d pixel;
  if (!ProjectPoint(spec_.cameras[m.camera].pinhole, PoseOf(m),
                    ThetaAt(m.camera, m.image), Focal(m.camera), Interior(m.camera),
                    Attitude(m.image), Position(m.image), Point(m.point), &pixel))
    return false;
  r->observation = m.observation;
  r->res_col_px = pixel.x() - m.pixel.col_px;
  r->res_row_px = pixel.y() - m.pixel.row_px;
  r->norm_res = std::hypot(r->res_col_px, r->res_row_px) / m.pixel.sigma_px;
  r->outlier = m.excluded;
  return true;
}

int EstimationProblem::ReportedParameterBlocks() const {
  int blocks = problem_->NumParameterBlocks();
  for (size_t c = 0; c < nc_; ++c) {
    double* b = const_cast<EstimationProblem*>(this)->interior(static_cast<int>(c));
    if (problem_->HasParameterBlock(b) && problem_->IsParameterBlockConstant(b) &&
        Interior(static_cast<int>(c)).isZero(0.0))
      --blocks;
  }
  return blocks;
}

std::vector<ObservationResidual> EstimationProblem::PixelResiduals() const {
  std::vector<ObservationResidual> out;
  out.reserve(spec_.measurements.size());
  ObservationResidual r;
  for (size_t m = 0; m < spec_.measurements.size(); ++m)
    if (MeasurementResidual(m, &r)) out.push_back(r);
  return out;
}

bool BuildProblem(ProblemSpec spec, EstimationProblem* out, std::string* error) {
  if (!spec.IsValid(error)) return false;
  EstimationProblem& p = *out;
  p.spec_ = std::move(spec);
  const ProblemSpec& s = p.spec_;
  p.nc_ = s.cameras.size();
  p.ni_ = s.images.size();
  p.nt_ = s.theta_terms.size();
  p.buffer_.assign(p.CameraEnd() + 6 * p.ni_ + 3 * s.points.size(), 0.0);
  for (size_t c = 0; c < p.nc_; ++c) {
    Set3(p.theta(c), s.cameras[c].theta_rad);
    for (size_t j = 0; j < s.cameras[c].theta_terms_rad.size(); ++j)
      Set3(p.theta(c) + 3 * (j + 1), s.cameras[c].theta_terms_rad[j]);
    *p.focal(c) = s.cameras[c].focal_rel;
    Eigen::Map<InteriorVector>(p.interior(c)) = s.cameras[c].interior;
    *p.clock(c) = s.cameras[c].clock_s;
  }
  for (size_t i = 0; i < p.ni_; ++i) {
    Set3(p.attitude(i), s.images[i].attitude_rad);
    Set3(p.position(i), s.images[i].position_m);
  }
  for (size_t k = 0; k < s.points.size(); ++k) Set3(p.point(k), s.points[k].position_m);
  p.problem_ = std::make_unique<ceres::Problem>();
  ceres::Problem& problem = *p.problem_;
  p.camera_used_.assign(p.nc_, false);
  p.image_used_.assign(p.ni_, false);
  p.point_used_.assign(s.points.size(), false);
  int residuals = 0, free = 0;

  for (const MeasurementSpec& m : s.measurements) {
    if (m.excluded) continue;
    const CameraSpec& camera = s.cameras[m.camera];
    const ImageSpec& image = s.images[m.image];
    ceres::CostFunction* cost = nullptr;
    if (s.model == MeasurementModel::kCollinearity) {
      Eigen::Vector2d pixel;
      const Eigen::Vector3d theta_start =
          ModelTheta(camera.theta_rad, camera.theta_terms_rad, image.theta_basis);
      if (!ProjectPoint(camera.pinhole, p.PoseOf(m), theta_start, camera.focal_rel,
                        camera.interior, image.attitude_rad, image.position_m,
                        s.points[m.point].position_m, &pixel)) {
        *error = "the initial position of point '" + s.points[m.point].name +
                 "' is not in front of the camera of image '" + image.name + "'";
        return false;
      }
      if (camera.clock_sigma_s) {
        cost = WithThetaModel(
            new ClockedCollinearityResidual(camera.pinhole, image.pose, m.pixel), image);
        problem.AddResidualBlock(cost, MakeLoss(s, m.pixel.sigma_px), p.theta(m.camera),
                                 p.focal(m.camera), p.interior(m.camera),
                                 p.attitude(m.image), p.position(m.image), p.point(m.point),
                                 p.clock(m.camera));
      } else {
        cost = WithThetaModel(
            new CollinearityResidual(camera.pinhole, image.pose, m.pixel), image);
        problem.AddResidualBlock(cost, MakeLoss(s, m.pixel.sigma_px), p.theta(m.camera),
                                 p.focal(m.camera), p.interior(m.camera),
                                 p.attitude(m.image), p.position(m.image),
                                 p.point(m.point));
      }
    } else {
      cost =
          WithThetaModel(new DirectionResidual(camera.pinhole, image.pose, m.pixel.col_px,
                                               m.pixel.row_px, m.direction_sigma_rad),
                         image);
      problem.AddResidualBlock(cost, MakeLoss(s, m.pixel.sigma_px), p.theta(m.camera),
                               p.focal(m.camera), p.attitude(m.image),
                               p.position(m.image), p.point(m.point));
    }
    residuals += cost->num_residuals();
    p.camera_used_[m.camera] = p.image_used_[m.image] = p.point_used_[m.point] = true;
  }

  for (size_t c = 0; c < p.nc_; ++c) {
    if (!p.camera_used_[c]) continue;
    const CameraSpec& camera = s.cameras[c];
    if (camera.theta_constant) {
      problem.SetParameterBlockConstant(p.theta(c));
    } else {
      free += (3 - camera.held.sum()) * (1 + static_cast<int>(p.nt_));
      if (camera.theta_prior) {
        const ThetaPrior& prior = *camera.theta_prior;
        ceres::CostFunction* cost =
            p.nt_ == 0
                ? static_cast<ceres::CostFunction*>(
                      new GaussianPriorResidual(Eigen::Vector3d(prior.mean_rad),
                                                Eigen::Matrix3d(prior.sqrt_information)))
                : new GaussianBlockPriorResidual(prior.mean_rad, prior.sqrt_information);
        problem.AddResidualBlock(cost, nullptr, p.theta(c));
        residuals += (3 - camera.held.sum()) * (1 + static_cast<int>(p.nt_));
      }
      if (camera.held.sum() > 0)
        problem.SetManifold(
            p.theta(c), new ceres::SubsetManifold(
                            p.ThetaWidth(), HeldIndices(camera.held, p.ThetaWidth())));
    }
    if (camera.focal_sigma_rel) {
      problem.AddResidualBlock(new FocalPriorResidual(*camera.focal_sigma_rel), nullptr,
                               p.focal(c));
      residuals += 1;
      free += 1;
    } else {
      problem.SetParameterBlockConstant(p.focal(c));
    }
    if (camera.clock_sigma_s) {
      problem.AddResidualBlock(new ClockPriorResidual(*camera.clock_sigma_s), nullptr,
                               p.clock(c));
      residuals += 1;
      free += 1;
    }
    if (!problem.HasParameterBlock(p.interior(c))) continue;  // the direction model
    if (camera.EstimatesInterior()) {
      problem.AddResidualBlock(
          new InteriorPriorResidual(camera.interior_mean, camera.interior_sigma), nullptr,
          p.interior(c));
      std::vector<int> held;
      for (int j = 0; j < kInteriorSize; ++j)
        if (!(camera.interior_sigma[j] > 0.0)) held.push_back(j);
      const int estimated = kInteriorSize - static_cast<int>(held.size());
      residuals += estimated;
      free += estimated;
      if (!held.empty())
        problem.SetManifold(p.interior(c), new ceres::SubsetManifold(kInteriorSize, held));
    } else {
      problem.SetParameterBlockConstant(p.interior(c));
    }
  }
  // Joint attitude priors: the used images' rows and columns (the marginal of the
  // others), one residual over their blocks.
  std::vector<bool> in_group(p.ni_, false);
  for (const AttitudeGroupPrior& group : s.attitude_groups) {
    std::vector<int> used;               // spec image indices
    std::vector<Eigen::Index> position;  // their places in the group
    for (size_t k = 0; k < group.images.size(); ++k)
      if (p.image_used_[group.images[k]]) {
        used.push_back(group.images[k]);
        position.push_back(static_cast<Eigen::Index>(k));
      }
    if (used.empty()) continue;
    const Eigen::Index n = 3 * static_cast<Eigen::Index>(used.size());
    Eigen::MatrixXd covariance(n, n);
    for (size_t a = 0; a < used.size(); ++a)
      for (size_t b = 0; b < used.size(); ++b)
        covariance.block<3, 3>(3 * a, 3 * b) =
            group.covariance.block<3, 3>(3 * position[a], 3 * position[b]);
    Eigen::MatrixXd w;
    int floored = 0;
    if (!JointSqrtInformation(covariance, group.floor_variance, &w, &floored)) {
      *error = "the joint star-tracker covariance of image '" + s.images[used[0]].name +
               "' and " + std::to_string(used.size() - 1) +
               " other(s) is not a covariance (not symmetric, or a negative eigenvalue)";
      return false;
    }
    std::vector<double*> blocks;
    for (int i : used) {
      blocks.push_back(p.attitude(i));
      in_group[i] = true;
    }
    problem.AddResidualBlock(new JointAttitudePriorResidual(w), nullptr, blocks);
    residuals += static_cast<int>(n);
    free += static_cast<int>(n);
  }
  for (size_t i = 0; i < p.ni_; ++i) {
    if (!p.image_used_[i]) continue;
    const ImageSpec& image = s.images[i];
    if (in_group[i]) {
      // Free, with the group's prior.
    } else if (image.attitude_sigma_rad) {
      problem.AddResidualBlock(new AttitudePriorResidual(*image.attitude_sigma_rad), nullptr,
                               p.attitude(i));
      residuals += 3;
      free += 3;
    } else {
      problem.SetParameterBlockConstant(p.attitude(i));
    }
    if (image.position_sigma_m) {
      problem.AddResidualBlock(new PositionPriorResidual(*image.position_sigma_m), nullptr,
                               p.position(i));
      residuals += 3;
      free += 3;
    } else {
      problem.SetParameterBlockConstant(p.position(i));
    }
  }
  for (size_t k = 0; k < s.points.size(); ++k) {
    if (!p.point_used_[k]) continue;
    const PointSpec& point = s.points[k];
    switch (point.kind) {
      case PointSpec::Kind::kConstant:
        problem.SetParameterBlockConstant(p.point(k));
        continue;
      case PointSpec::Kind::kPrior:
        problem.AddResidualBlock(
            new PointPriorResidual(point.prior_mean_m, point.prior_lat_rad,
                                   point.prior_lon_rad, point.prior_sigma_enu_m),
            nullptr, p.point(k));
        residuals += 3;
        break;
      case PointSpec::Kind::kFree:
        break;
    }
    free += 3;
    if (point.height) {
      problem.AddResidualBlock(new HeightResidual(point.height->height_m, point.height->sigma_m),
                               nullptr, p.point(k));
      residuals += 1;
    }
  }
  p.residual_count_ = residuals;
  p.free_parameters_ = free;
  if (std::none_of(s.measurements.begin(), s.measurements.end(),
                   [](const MeasurementSpec& m) { return !m.excluded; })) {
    *error = "no measurement left in the problem (" + std::to_string(s.measurements.size()) +
             " given, all excluded or none)";
    return false;
  }
  return true;
}

}  // namespace boresight
