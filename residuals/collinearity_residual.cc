// Analytic Jacobians of the collinearity residual by the chain rule through the chain
// w (J) -> a (E*) -> b (E) -> c = Exp(theta) b -> d (K) -> whitened pixel, using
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
}

bool CollinearityResidual::Evaluate(double const* const* parameters, double* residuals,
                                    double** jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> theta(parameters[kTheta]);
  const double focal_rel = parameters[kFocal][0];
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

  const double inv_d3 = 1.0 / d_k.z();
  const double x = d_k.x() * inv_d3;  // -u / f
  const double y = d_k.y() * inv_d3;  //  v / f
  const double k = scale_ * (1.0 + focal_rel);
  residuals[0] = col_offset_ - k * x;
  residuals[1] = row_offset_ + k * y;
  if (jacobians == nullptr) return true;

  if (jacobians[kFocal] != nullptr) {
    jacobians[kFocal][0] = -scale_ * x;
    jacobians[kFocal][1] = scale_ * y;
  }
  const bool need_b = jacobians[kAttitude] != nullptr ||
                      jacobians[kPosition] != nullptr || jacobians[kPoint] != nullptr;
  if (jacobians[kTheta] == nullptr && !need_b) return true;

  // Rows of J_r_d, pulled back one link at a time as column vectors: a row r^T times
  // M is (M^T r)^T, and r^T Phi(v) = (r x v)^T.
  const double g = k * inv_d3;
  const Eigen::Vector3d r_d0(-g, 0.0, g * x);
  const Eigen::Vector3d r_d1(0.0, g, -g * y);
  const Eigen::Vector3d r_c0 = c_ke_model_.transpose() * r_d0;
  const Eigen::Vector3d r_c1 = c_ke_model_.transpose() * r_d1;
  if (jacobians[kTheta] != nullptr) {
    // J_r_theta = -J_r_c Phi(c) J_l(theta).
    StoreRows(-exp_theta.LeftJacobianTranspose(r_c0.cross(c)),
              -exp_theta.LeftJacobianTranspose(r_c1.cross(c)), jacobians[kTheta]);
  }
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
