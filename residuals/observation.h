// Constants shared by the measurement residuals: the camera's model geometry (C_EK*, f0,
// pixel pitch, principal point), one image's measured pose (star tracker C_JE*, GPS R*)
// and one measured pixel. Plain numbers, so residuals need no I/O or image-set types.
// Units: m, px, rad. Matrices map like the paper's: v_E = C_EK v_K, v_J = C_JE v_E.
#ifndef BORESIGHT_RESIDUALS_OBSERVATION_H_
#define BORESIGHT_RESIDUALS_OBSERVATION_H_

#include <Eigen/Core>

namespace boresight {

// A pinhole camera as the residuals see it (DATASET.md "Camera frame K and the image").
struct PinholeCamera {
  Eigen::Matrix3d c_ek_model = Eigen::Matrix3d::Identity();  // C_EK*: K -> E, the model
  double focal_m = 1.0;  // f0, model focal length, m (> 0)
  double pixel_m = 1.0;  // pixel pitch, m (> 0)
  double cx_px = 0.0;    // principal point, column (px)
  double cy_px = 0.0;    // principal point, row (px)
};

// An image's measured exterior orientation: the values the corrections delta, dR apply
// to. With telemetry streams also their motion at the exposure epoch (the interpolants'
// derivatives), so that a clock correction dt moves the pose along it
// (residuals/clocked_collinearity_residual.h); all zero for a per-exposure pose.
struct MeasuredPose {
  Eigen::Matrix3d c_je_measured = Eigen::Matrix3d::Identity();  // C_JE*: E -> J
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();         // R*: O in ECEF, m
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();       // dR*/dt in J, m/s
  Eigen::Vector3d acceleration_mps2 = Eigen::Vector3d::Zero();  // d2R*/dt2 in J
  // Body rate of C_JE* in E: C_JE*(t + h) = C_JE*(t) Exp(rate h + rate_dot h^2 / 2) to
  // second order in h, rad/s, and its time derivative, rad/s^2.
  Eigen::Vector3d rate_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate_dot_rad_s2 = Eigen::Vector3d::Zero();
};

// A measured image point; pixel (0, 0) is the centre of the top-left pixel.
struct PixelObservation {
  double col_px = 0.0;
  double row_px = 0.0;
  double sigma_px = 1.0;  // per coordinate, px (> 0)
};

}  // namespace boresight

#endif  // BORESIGHT_RESIDUALS_OBSERVATION_H_
