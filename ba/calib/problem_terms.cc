// Conversion of calibration data into the residuals' plain inputs, and the cost
// functions and pixel residuals built from them.
#include "ba/calib/problem_terms.h"

#include <cmath>

#include "residuals/clocked_collinearity_residual.h"
#include "residuals/collinearity_residual.h"
#include "residuals/direction_residual.h"

namespace boresight {
namespace {

PinholeCamera ToPinhole(const Camera& camera) {
  PinholeCamera p;
  p.c_ek_model = camera.CekModel();
  p.focal_m = camera.focal_m;
  p.pixel_m = camera.pixel_m;
  p.cx_px = camera.cx_px;
  p.cy_px = camera.cy_px;
  return p;
}

MeasuredPose ToPose(const Sighting& s) {
  MeasuredPose pose;
  pose.c_je_measured = s.c_je;
  pose.position_m = s.position_m;
  return pose;
}

}  // namespace

std::unique_ptr<ceres::CostFunction> MakeCollinearityCost(const CalibrationData& data,
                                                          const Sighting& s) {
  return std::make_unique<CollinearityResidual>(
      ToPinhole(data.set->cameras[s.camera]), ToPose(s),
      PixelObservation{s.col_px, s.row_px, s.sigma_px});
}

std::unique_ptr<ceres::CostFunction> MakeDirectionCost(const CalibrationData& data,
                                                       const Sighting& s, double sigma_rad) {
  return std::make_unique<DirectionResidual>(ToPinhole(data.set->cameras[s.camera]),
                                             ToPose(s), s.col_px, s.row_px, sigma_rad);
}

bool CollinearityJacobianTheta(const CalibrationData& data, const Sighting& s,
                               const Eigen::Vector3d& theta_rad,
                               Eigen::Matrix<double, 2, 3>* jacobian) {
  const auto cost = MakeCollinearityCost(data, s);
  const double focal = 0.0;
  const double zero3[3] = {0.0, 0.0, 0.0};
  const InteriorVector interior = InteriorBlockOf(data.set->cameras[s.camera]);
  const double point[3] = {s.point_m.x(), s.point_m.y(), s.point_m.z()};
  const double* parameters[6] = {
      theta_rad.data(), &focal, interior.data(), zero3, zero3, point};
  double residuals[2];
  Eigen::Matrix<double, 2, 3, Eigen::RowMajor> j_theta;
  double* jacobians[6] = {j_theta.data(), nullptr, nullptr, nullptr, nullptr, nullptr};
  if (!cost->Evaluate(parameters, residuals, jacobians)) return false;
  *jacobian = j_theta;
  return true;
}

bool CollinearityJacobianCamera(const CalibrationData& data, const Sighting& s,
                                CameraJacobian* jacobian) {
  const auto cost = MakeCollinearityCost(data, s);
  const double theta[3] = {0.0, 0.0, 0.0};
  const double focal = 0.0;
  const double zero3[3] = {0.0, 0.0, 0.0};
  const InteriorVector interior = InteriorBlockOf(data.set->cameras[s.camera]);
  const double point[3] = {s.point_m.x(), s.point_m.y(), s.point_m.z()};
  const double* parameters[6] = {theta, &focal, interior.data(), zero3, zero3, point};
  double residuals[2];
  Eigen::Matrix<double, 2, 3, Eigen::RowMajor> j_theta;
  Eigen::Matrix<double, 2, 1> j_focal;
  Eigen::Matrix<double, 2, kInteriorSize, Eigen::RowMajor> j_interior;
  double* jacobians[6] = {j_theta.data(), j_focal.data(), j_interior.data(),
                          nullptr,        nullptr,        nullptr};
  if (!cost->Evaluate(parameters, residuals, jacobians)) return false;
  *jacobian << j_theta, j_focal, j_interior;
  return true;
}

bool CollinearityJacobianClock(const CalibrationData& data, const Sighting& s,
                               ClockJacobian* jacobian) {
  const Camera& camera = data.set->cameras[s.camera];
  const ClockedCollinearityResidual cost(ToPinhole(camera), PoseOf(data.exposures[s.image]),
                                         PixelObservation{s.col_px, s.row_px, s.sigma_px});
  const double theta[3] = {0.0, 0.0, 0.0};
  const double focal = 0.0, dt = 0.0;
  const double zero3[3] = {0.0, 0.0, 0.0};
  const InteriorVector interior = InteriorBlockOf(camera);
  const double point[3] = {s.point_m.x(), s.point_m.y(), s.point_m.z()};
  const double* parameters[7] = {theta, &focal, interior.data(), zero3, zero3, point, &dt};
  double residuals[2];
  Eigen::Matrix<double, 2, 3, Eigen::RowMajor> j_theta, j_position;
  Eigen::Vector2d j_dt;
  double* jacobians[7] = {j_theta.data(), nullptr, nullptr, nullptr, j_position.data(),
                          nullptr,        j_dt.data()};
  if (!cost.Evaluate(parameters, residuals, jacobians)) return false;
  jacobian->theta = j_theta;
  jacobian->dt = j_dt;
  jacobian->position = j_position;
  return true;
}

bool PixelResidual(const CalibrationData& data, const Sighting& s,
                   const Eigen::Vector3d& theta_rad, double focal_rel,
                   const Eigen::Vector3d& delta_rad, const Eigen::Vector3d& dr_m,
                   const Eigen::Vector3d& point_m, ObservationResidual* residual) {
  Eigen::Vector2d pixel;
  const Camera& camera = data.set->cameras[s.camera];
  if (!ProjectPoint(ToPinhole(camera), ToPose(s), theta_rad, focal_rel,
                    InteriorBlockOf(camera), delta_rad, dr_m, point_m, &pixel))
    return false;
  residual->observation = s.observation;
  residual->res_col_px = pixel.x() - s.col_px;
  residual->res_row_px = pixel.y() - s.row_px;
  residual->norm_res = std::hypot(residual->res_col_px, residual->res_row_px) / s.sigma_px;
  residual->outlier = false;
  return true;
}

PinholeCamera PinholeOf(const Camera& camera) { return ToPinhole(camera); }

InteriorVector InteriorBlockOf(const Camera& camera) {
  InteriorVector v = InteriorValues(InteriorOf(camera));
  v[0] = v[1] = 0.0;  // dcx, dcy: no correction to the camera's own principal point
  return v;
}

InteriorVector InteriorBlockOf(const Camera& camera, const InteriorOrientation& interior) {
  InteriorVector v = InteriorValues(interior);
  v[0] -= camera.cx_px;
  v[1] -= camera.cy_px;
  return v;
}

InteriorOrientation InteriorFromBlock(const Camera& camera, const InteriorVector& block) {
  InteriorOrientation o;
  o.cx_px = camera.cx_px + block[0];
  o.cy_px = camera.cy_px + block[1];
  o.distortion = DistortionOf(block.data());
  return o;
}

MeasuredPose PoseOf(const Sighting& sighting) { return ToPose(sighting); }

MeasuredPose PoseOf(const Exposure& exposure) {
  MeasuredPose pose;
  pose.c_je_measured = exposure.c_je;
  pose.position_m = exposure.position_m;
  pose.velocity_mps = exposure.velocity_mps;
  pose.acceleration_mps2 = exposure.acceleration_mps2;
  pose.rate_rad_s = exposure.rate_rad_s;
  pose.rate_dot_rad_s2 = exposure.rate_dot_rad_s2;
  return pose;
}

}  // namespace boresight
