// Assembly of the calibration problem (see calibration_problem.h), moved out of
// ceres_calibration.cc unchanged so that the solver and the Cramer-Rao bound use it.
#include "ba/calib/calibration_problem.h"

#include <ceres/ceres.h>

#include "ba/calib/direction_equations.h"
#include "ba/calib/problem_terms.h"
#include "ba/geometry/wgs84.h"
#include "residuals/prior_residuals.h"

namespace boresight {
namespace {

ceres::LossFunction* MakeLoss(const CeresCalibrationOptions& options, double sigma_px) {
  // Residuals are whitened (px / sigma_px): the scale in pixels becomes scale / sigma.
  const double scale = options.robust_scale_px / sigma_px;
  switch (options.robust) {
    case RobustLoss::kNone: return nullptr;
    case RobustLoss::kHuber: return new ceres::HuberLoss(scale);
    case RobustLoss::kCauchy: return new ceres::CauchyLoss(scale);
  }
  return nullptr;
}

}  // namespace

void CalibrationParameters::Resize(size_t cameras, size_t images, size_t points) {
  storage.assign(2 * cameras + 2 * images + points, Block3{0, 0, 0});
  std::span<Block3> all(storage);
  theta = all.subspan(0, cameras);
  focal = FocalBlocks(all.subspan(cameras, cameras));
  attitude = all.subspan(2 * cameras, images);
  position = all.subspan(2 * cameras + images, images);
  point = all.subspan(2 * cameras + 2 * images, points);
}

bool BuildCalibrationProblem(const CalibrationData& data, const CeresCalibrationOptions& options,
                             CalibrationProblem* out, std::string* error) {
  if (!options.IsValid(error)) return false;
  const ImageSet& set = *data.set;
  CalibrationParameters& p = out->params;
  p.Resize(set.cameras.size(), set.images.size(), set.points.size());
  for (size_t i = 0; i < set.points.size(); ++i) {
    const Eigen::Vector3d& x = data.points_m[i];
    p.point[i] = {x.x(), x.y(), x.z()};
  }
  out->problem = std::make_unique<ceres::Problem>();
  ceres::Problem& problem = *out->problem;
  out->camera_used.assign(set.cameras.size(), false);
  out->image_used.assign(set.images.size(), false);
  out->point_used.assign(set.points.size(), false);
  int residual_count = 0;
  for (size_t k = 0; k < data.sightings.size(); ++k) {
    const Sighting& s = data.sightings[k];
    if (k < options.excluded_sightings.size() && options.excluded_sightings[k]) continue;
    ceres::CostFunction* cost =
        options.model == CalibrationModel::kCollinearity
            ? MakeCollinearityCost(data, s).release()
            : MakeDirectionCost(data, s, DirectionSigma(set, s)).release();
    problem.AddResidualBlock(cost, MakeLoss(options, s.sigma_px), p.theta[s.camera].data(),
                             &p.focal[s.camera], p.attitude[s.image].data(),
                             p.position[s.image].data(), p.point[s.point].data());
    residual_count += cost->num_residuals();
    out->camera_used[s.camera] = out->image_used[s.image] = out->point_used[s.point] = true;
  }

  int free_parameters = 0;
  for (size_t c = 0; c < set.cameras.size(); ++c) {
    if (!out->camera_used[c]) continue;
    const Eigen::Vector3i held = HeldAngles(options.held, static_cast<int>(c));
    free_parameters += 3 - held.sum();
    if (held.sum() > 0) {
      std::vector<int> constant;
      for (int i = 0; i < 3; ++i)
        if (held[i]) constant.push_back(i);
      problem.SetManifold(p.theta[c].data(), new ceres::SubsetManifold(3, constant));
    }
    const double sigma_rel = set.cameras[c].sigma_focal_rel;
    if (options.estimate_focal && sigma_rel > 0.0) {
      problem.AddResidualBlock(new FocalPriorResidual(sigma_rel), nullptr, &p.focal[c]);
      residual_count += 1;
      free_parameters += 1;
    } else {
      problem.SetParameterBlockConstant(&p.focal[c]);
    }
  }
  for (size_t i = 0; i < set.images.size(); ++i) {
    if (!out->image_used[i]) continue;
    const Image& image = set.images[i];
    if (options.estimate_attitudes) {
      problem.AddResidualBlock(new AttitudePriorResidual(image.SigmaStRad()), nullptr,
                               p.attitude[i].data());
      residual_count += 3;
      free_parameters += 3;
    } else {
      problem.SetParameterBlockConstant(p.attitude[i].data());
    }
    if (options.estimate_positions) {
      problem.AddResidualBlock(new PositionPriorResidual(image.sigma_pos_m), nullptr,
                               p.position[i].data());
      residual_count += 3;
      free_parameters += 3;
    } else {
      problem.SetParameterBlockConstant(p.position[i].data());
    }
  }
  for (size_t k = 0; k < set.points.size(); ++k) {
    if (!out->point_used[k]) continue;
    const Point& point = set.points[k];
    if (options.estimate_points && point.sigma_e_m && point.sigma_n_m && point.sigma_u_m) {
      const Geodetic g = point.GeodeticRad();
      problem.AddResidualBlock(
          new PointPriorResidual(data.points_m[k], EcefFromEnu(g.lat_rad, g.lon_rad),
                                 Eigen::Vector3d(*point.sigma_e_m, *point.sigma_n_m,
                                                 *point.sigma_u_m)),
          nullptr, p.point[k].data());
      residual_count += 3;
      free_parameters += 3;
    } else {
      problem.SetParameterBlockConstant(p.point[k].data());
    }
  }
  out->residual_count = residual_count;
  out->free_parameters = free_parameters;
  return true;
}

}  // namespace boresight
