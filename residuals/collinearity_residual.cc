// Analytic Jacobians of the collinearity residual by the chain rule through the chain
// w (J) -> a (E*) -> b (E) -> c = Exp(theta) b -> d (K) -> x (normalised) -> xd
// (distorted) -> whitened pixel, J_r_d = k J_xd_x J_x_d with the pieces J_x_d
// (NormalisedCoordinates) and J_xd_x, J_xd_c (BrownConrady::Distort), and
// d(Exp(x) y)/dx = -Phi(Exp(x) y) J_l(x), J_l(-x) = J_l(x)^T, Exp(-x) = Exp(x)^T.
// Evaluate works on vectors, never on 3x3 rotation matrices: each Jacobian row is pulled
// back through the chain with cross products, and Exp and J_l of an angle share one
// sin/cos (boresight_bench BM_CollinearityAnalytic measures this against autodiff).
#include "residuals/collinearity_residual.h"

#include <glog/logging.h>

#include <cmath>

#include "ba/geometry/rotation.h"

namespace boresight {
namespace {

// The branch point of ba/geometry/rotation.cc, so ProjectPoint (through ExpRotation)
// and Evaluate agree to rounding: below it the three-term series are exact in double.
constexpr double kSeriesAngle = 1e-4;

// Exp(Phi(v)) = I + a K + b K^2 and J_l(v) = I + b K + c K^2 with K = Phi(v), applied to
// vectors (K x = v x x, K^2 x = v x (v x x)); a, b, c come from one sin/cos.
class SmallRotation {
 public:
  explicit SmallRotation(const Eigen::Vector3d& v) : v_(v) {
    const double t2 = v.squaredNorm();
    if (t2 < kSeriesAngle * kSeriesAngle) {
      a_ = 1.0 - t2 / 6.0 + t2 * t2 / 120.0;
      b_ = 0.5 - t2 / 24.0 + t2 * t2 / 720.0;
      c_ = 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0;
    } else {
      const double t = std::sqrt(t2);
      const double s = std::sin(t), co = std::cos(t);
      a_ = s / t;
      b_ = (1.0 - co) / t2;
      c_ = (t - s) / (t2 * t);
    }
  }
  // Exp(v) x and Exp(-v) x = Exp(v)^T x.
  Eigen::Vector3d Rotate(const Eigen::Vector3d& x) const { return Apply(x, a_, b_); }
  Eigen::Vector3d RotateInverse(const Eigen::Vector3d& x) const {
    return Apply(x, -a_, b_);
  }
  // J_l(v) x and J_l(v)^T x = J_l(-v) x.
  Eigen::Vector3d LeftJacobian(const Eigen::Vector3d& x) const {
    return Apply(x, b_, c_);
  }
  Eigen::Vector3d LeftJacobianTranspose(const Eigen::Vector3d& x) const {
    return Apply(x, -b_, c_);
  }

 private:
  // x + p (v x x) + q v x (v x x).
  Eigen::Vector3d Apply(const Eigen::Vector3d& x, double p, double q) const {
    const Eigen::Vector3d vx = v_.cross(x);
    return x + p * vx + q * v_.cross(vx);
  }

  Eigen::Vector3d v_;
  double a_, b_, c_;
};

void StoreRows(const Eigen::Vector3d& row0, const Eigen::Vector3d& row1,
               double* jacobian) {
  jacobian[0] = row0.x();
  jacobian[1] = row0.y();
  jacobian[2] = row0.z();
  jacobian[3] = row1.x();
  jacobian[4] = row1.y();
  jacobian[5] = row1.z();
}

}  // namespace

bool IsInFront(const Eigen::Vector3d& d_k) {
  // Written so that NaN coordinates also count as "not in front".
  return d_k.z() < -kInFrontCosine * d_k.norm();
}

Eigen::Vector3d PointInCamera(const PinholeCamera& camera, const MeasuredPose& pose,
                              const Eigen::Vector3d& theta_rad,
                              const Eigen::Vector3d& delta_rad,
                              const Eigen::Vector3d& position_correction_m,
                              const Eigen::Vector3d& point_m) {
  const Eigen::Vector3d w_j = point_m - pose.position_m - position_correction_m;
  return camera.c_ek_model.transpose() *
         (ExpRotation(theta_rad) *
          (ExpRotation(delta_rad).transpose() * (pose.c_je_measured.transpose() * w_j)));
}

bool ProjectPoint(const PinholeCamera& camera, const MeasuredPose& pose,
                  const Eigen::Vector3d& theta_rad, double focal_rel,
                  const Eigen::Vector3d& delta_rad,
                  const Eigen::Vector3d& position_correction_m,
                  const Eigen::Vector3d& point_m, Eigen::Vector2d* pixel) {
  const Eigen::Vector3d d_k =
      PointInCamera(camera, pose, theta_rad, delta_rad, position_correction_m, point_m);
  if (!IsInFront(d_k)) return false;
  const double f_px = camera.focal_m * (1.0 + focal_rel) / camera.pixel_m;
  pixel->x() = camera.cx_px - f_px * d_k.x() / d_k.z();
  pixel->y() = camera.cy_px + f_px * d_k.y() / d_k.z();
  return true;
}

bool ProjectPoint(const PinholeCamera& camera, const MeasuredPose& pose,
                  const Eigen::Vector3d& theta_rad, double focal_rel,
                  const InteriorVector& interior, const Eigen::Vector3d& delta_rad,
                  const Eigen::Vector3d& position_correction_m,
                  const Eigen::Vector3d& point_m, Eigen::Vector2d* pixel) {
  const Eigen::Vector3d d_k =
      PointInCamera(camera, pose, theta_rad, delta_rad, position_correction_m, point_m);
  if (!IsInFront(d_k)) return false;
  // The pinhole pixel exactly as the overload above rounds it, then col += dcx + f dx,
  // with (dx, dy) = D(x) - x: for a pinhole camera that sum is +0 and the pixel keeps
  // every bit (predicted residuals of existing image sets must not move).
  const double f_px = camera.focal_m * (1.0 + focal_rel) / camera.pixel_m;
  const Eigen::Vector2d x(-d_k.x() / d_k.z(), d_k.y() / d_k.z());
  const Eigen::Vector2d dx = DistortionOf(interior.data()).Displacement(x);
  pixel->x() = (camera.cx_px - f_px * d_k.x() / d_k.z()) + (interior[0] + f_px * dx.x());
  pixel->y() = (camera.cy_px + f_px * d_k.y() / d_k.z()) + (interior[1] + f_px * dx.y());
  return true;
}

bool DirectionOfPixel(const PinholeCamera& camera, double focal_rel,
                      const InteriorVector& interior, const Eigen::Vector2d& pixel,
                      Eigen::Vector3d* direction_k, std::string* error) {
  const double pixel_per_f = camera.pixel_m / (camera.focal_m * (1.0 + focal_rel));
  const Eigen::Vector2d xd((pixel.x() - camera.cx_px - interior[0]) * pixel_per_f,
                           (pixel.y() - camera.cy_px - interior[1]) * pixel_per_f);
  Eigen::Vector2d x;
  std::string why;
  if (!Undistort(DistortionOf(interior.data()), xd, &x, &why)) {
    *error = "pixel (" + std::to_string(pixel.x()) + ", " + std::to_string(pixel.y()) +
             "): " + why;
    return false;
  }
  // x = -d1/d3, y = d2/d3 with d3 = -1.
  *direction_k = Eigen::Vector3d(x.x(), -x.y(), -1.0).normalized();
  return true;
}

Eigen::Vector2d NormalisedCoordinates(const Eigen::Vector3d& d_k, double s,
                                      Eigen::Matrix<double, 2, 3>* s_J_x_d) {
  const double inv_d3 = 1.0 / d_k.z();
  const double d1_d3 = d_k.x() * inv_d3;  // = -x
  const double y = d_k.y() * inv_d3;
  const double g = s * inv_d3;
  *s_J_x_d << -g, 0.0, g * d1_d3,  //
      0.0, g, -g * y;
  return {-d1_d3, y};
}

CollinearityResidual::CollinearityResidual(const PinholeCamera& camera,
                                           const MeasuredPose& pose,
                                           const PixelObservation& observation)
    : c_ke_model_(camera.c_ek_model.transpose()),
      c_ej_measured_(pose.c_je_measured.transpose()),
      position_m_(pose.position_m) {
  CHECK_GT(camera.focal_m, 0.0);
  CHECK_GT(camera.pixel_m, 0.0);
  CHECK_GT(observation.sigma_px, 0.0);
  scale_ = camera.focal_m / (camera.pixel_m * observation.sigma_px);
  col_offset_ = (camera.cx_px - observation.col_px) / observation.sigma_px;
  row_offset_ = (camera.cy_px - observation.row_px) / observation.sigma_px;
  inv_sigma_ = 1.0 / observation.sigma_px;
}

bool CollinearityResidual::Evaluate(double const* const* parameters, double* residuals,
                                    double** jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> theta(parameters[kTheta]);
  const double focal_rel = parameters[kFocal][0];
  const double* interior = parameters[kInterior];
  const Eigen::Map<const Eigen::Vector3d> delta(parameters[kAttitude]);
  const Eigen::Map<const Eigen::Vector3d> position_correction(parameters[kPosition]);
  const Eigen::Map<const Eigen::Vector3d> point(parameters[kPoint]);

  const SmallRotation exp_theta(theta);
  const SmallRotation exp_delta(delta);
  const Eigen::Vector3d w_j = point - position_m_ - position_correction;
  const Eigen::Vector3d a = c_ej_measured_ * w_j;        // in E as measured
  const Eigen::Vector3d b = exp_delta.RotateInverse(a);  // in the true E
  const Eigen::Vector3d c = exp_theta.Rotate(b);         // in E of the model mounting
  const Eigen::Vector3d d_k = c_ke_model_ * c;
  // Reject before writing anything: a point on or behind the camera plane has no pixel.
  if (!IsInFront(d_k)) return false;

  // r = offset + k xd + dc / sigma with k = f / (pixel sigma). The pinhole case stays
  // bit for bit: xd == x exactly, k (-d1/d3) == -(k d1/d3), and the dc term is +0.
  const double k = scale_ * (1.0 + focal_rel);
  Eigen::Matrix<double, 2, 3> k_J_x_d;
  const Eigen::Vector2d x = NormalisedCoordinates(d_k, k, &k_J_x_d);
  const BrownConrady distortion = DistortionOf(interior);
  const bool need_d = jacobians != nullptr &&
                      (jacobians[kTheta] != nullptr || jacobians[kAttitude] != nullptr ||
                       jacobians[kPosition] != nullptr || jacobians[kPoint] != nullptr);
  const bool need_c = jacobians != nullptr && jacobians[kInterior] != nullptr;
  Eigen::Matrix2d J_xd_x;
  Matrix25 J_xd_c;
  const Eigen::Vector2d xd =
      distortion.Distort(x, need_d ? &J_xd_x : nullptr, need_c ? &J_xd_c : nullptr);
  residuals[0] = col_offset_ + k * xd.x() + interior[0] * inv_sigma_;
  residuals[1] = row_offset_ + k * xd.y() + interior[1] * inv_sigma_;
  if (jacobians == nullptr) return true;

  if (jacobians[kFocal] != nullptr) {
    jacobians[kFocal][0] = scale_ * xd.x();
    jacobians[kFocal][1] = scale_ * xd.y();
  }
  if (need_c) {
    // J_r_interior = [I / sigma | k J_xd_c], row-major 2x7.
    double* j = jacobians[kInterior];
    j[0] = inv_sigma_;
    j[1] = 0.0;
    j[kInteriorSize] = 0.0;
    j[kInteriorSize + 1] = inv_sigma_;
    for (int i = 0; i < BrownConrady::kSize; ++i) {
      j[kInteriorDistortion + i] = k * J_xd_c(0, i);
      j[kInteriorSize + kInteriorDistortion + i] = k * J_xd_c(1, i);
    }
  }
  if (!need_d) return true;

  // Rows of J_r_d = J_xd_x (k J_x_d), pulled back one link at a time as column vectors:
  // a row r^T times M is (M^T r)^T, and r^T Phi(v) = (r x v)^T. With J_xd_x == I the
  // rows are k J_x_d's to the bit (1 a + 0 b == a).
  const Eigen::Vector3d r_x0 = k_J_x_d.row(0).transpose();
  const Eigen::Vector3d r_x1 = k_J_x_d.row(1).transpose();
  const Eigen::Vector3d r_d0 = J_xd_x(0, 0) * r_x0 + J_xd_x(0, 1) * r_x1;
  const Eigen::Vector3d r_d1 = J_xd_x(1, 0) * r_x0 + J_xd_x(1, 1) * r_x1;
  const Eigen::Vector3d r_c0 = c_ke_model_.transpose() * r_d0;
  const Eigen::Vector3d r_c1 = c_ke_model_.transpose() * r_d1;
  if (jacobians[kTheta] != nullptr) {
    // J_r_theta = -J_r_c Phi(c) J_l(theta).
    StoreRows(-exp_theta.LeftJacobianTranspose(r_c0.cross(c)),
              -exp_theta.LeftJacobianTranspose(r_c1.cross(c)), jacobians[kTheta]);
  }
  const bool need_b = jacobians[kAttitude] != nullptr ||
                      jacobians[kPosition] != nullptr || jacobians[kPoint] != nullptr;
  if (!need_b) return true;

  const Eigen::Vector3d r_b0 = exp_theta.RotateInverse(r_c0);  // J_r_b = J_r_c Exp(theta)
  const Eigen::Vector3d r_b1 = exp_theta.RotateInverse(r_c1);
  if (jacobians[kAttitude] != nullptr) {
    // d b / d delta = Phi(b) J_l(-delta) = Phi(b) J_l(delta)^T.
    StoreRows(exp_delta.LeftJacobian(r_b0.cross(b)),
              exp_delta.LeftJacobian(r_b1.cross(b)), jacobians[kAttitude]);
  }
  if (jacobians[kPosition] != nullptr || jacobians[kPoint] != nullptr) {
    // J_r_w = J_r_b Exp(-delta) C_JE*^T.
    const Eigen::Vector3d r_w0 = c_ej_measured_.transpose() * exp_delta.Rotate(r_b0);
    const Eigen::Vector3d r_w1 = c_ej_measured_.transpose() * exp_delta.Rotate(r_b1);
    if (jacobians[kPosition] != nullptr) StoreRows(-r_w0, -r_w1, jacobians[kPosition]);
    if (jacobians[kPoint] != nullptr) StoreRows(r_w0, r_w1, jacobians[kPoint]);
  }
  return true;
}

}  // namespace boresight
