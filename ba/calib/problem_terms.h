// The bridge from calibration data to the residuals of residuals/: builds each cost
// function with the constants of its sighting (camera model, measured attitude and
// position, pixel and sigma), so solvers, the observability check and the covariance
// all evaluate the same model.
#ifndef BORESIGHT_BA_CALIB_PROBLEM_TERMS_H_
#define BORESIGHT_BA_CALIB_PROBLEM_TERMS_H_

#include <memory>

#include <ceres/cost_function.h>
#include <Eigen/Core>

#include "ba/calib/calibration_result.h"
#include "ba/calib/sightings.h"
#include "ba/model/camera_model.h"
#include "residuals/collinearity_residual.h"
#include "residuals/observation.h"

namespace boresight {

// Parameter blocks of both measurement residuals, in this order:
// theta (3, rad), focal correction df (1, f = f0 (1 + df)), [collinearity only: the
// interior orientation (7, residuals/collinearity_residual.h), zero for these cameras],
// attitude correction delta (3, rad, true C_JE = C_JE* exp(Phi(delta))), position
// correction dR (3, m), point (3, ECEF m).
std::unique_ptr<ceres::CostFunction> MakeCollinearityCost(const CalibrationData& data,
                                                          const Sighting& sighting);
std::unique_ptr<ceres::CostFunction> MakeDirectionCost(const CalibrationData& data,
                                                       const Sighting& sighting,
                                                       double sigma_rad);

// d(whitened pixel residual)/d [theta (3) | df (1) | interior (7)] at the model (theta
// 0, df 0, the camera's camera.csv interior), nuisance at their measured values. False
// when the marker is not in front of the camera.
using CameraJacobian = Eigen::Matrix<double, 2, 4 + kInteriorSize>;
bool CollinearityJacobianCamera(const CalibrationData& data, const Sighting& sighting,
                                CameraJacobian* jacobian);

// d(whitened pixel residual)/d theta at theta, nuisance at their measured values.
// False when the marker is not in front of the camera.
bool CollinearityJacobianTheta(const CalibrationData& data, const Sighting& sighting,
                               const Eigen::Vector3d& theta_rad,
                               Eigen::Matrix<double, 2, 3>* jacobian);

// The clock's view of a sighting (residuals/clocked_collinearity_residual.h) at the
// model (theta 0, df 0, dt 0, nuisance at their measured values, the exposure's motion):
// d(whitened pixel residual)/d theta, d dt (s) and d dR (position correction, m). False
// when the marker is not in front of the camera.
struct ClockJacobian {
  Eigen::Matrix<double, 2, 3> theta;
  Eigen::Vector2d dt;
  Eigen::Matrix<double, 2, 3> position;
};
bool CollinearityJacobianClock(const CalibrationData& data, const Sighting& sighting,
                               ClockJacobian* jacobian);

// Pixel residual (predicted - measured) of a sighting at the given parameter values.
// False when the marker is not in front of the camera.
bool PixelResidual(const CalibrationData& data, const Sighting& sighting,
                   const Eigen::Vector3d& theta_rad, double focal_rel,
                   const Eigen::Vector3d& delta_rad, const Eigen::Vector3d& dr_m,
                   const Eigen::Vector3d& point_m, ObservationResidual* residual);

// The residuals' view of a camera and of a sighting's measured pose.
PinholeCamera PinholeOf(const Camera& camera);
// The camera's interior orientation as the estimation's block [dcx = 0, dcy = 0, k1, k2,
// k3, p1, p2] (its camera.csv values; all zero for a pinhole camera).
InteriorVector InteriorBlockOf(const Camera& camera);
// The block of another interior orientation of that camera (a calibrated or true one):
// [cx - camera's cx, cy - camera's cy, k1, k2, k3, p1, p2].
InteriorVector InteriorBlockOf(const Camera& camera, const InteriorOrientation& interior);
// The inverse: the principal point cx + dcx, cy + dcy and the coefficients of a block.
InteriorOrientation InteriorFromBlock(const Camera& camera, const InteriorVector& block);
MeasuredPose PoseOf(const Sighting& sighting);
MeasuredPose PoseOf(const Exposure& exposure);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_PROBLEM_TERMS_H_
