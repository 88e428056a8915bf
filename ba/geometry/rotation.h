// Small rotations and their exact exponential map, in the paper's notation.
// Phi(v) is the cross-product matrix (Phi(v) b = v x b). A rotation vector phi gives
// the matrix ExpRotation(phi) = exp(Phi(phi)); the boresight correction of the paper is
// C_EK = exp(-Phi(theta)) C_EK* (first order: (E3 - Phi(theta)) C_EK*).
// Quaternions are Hamilton, scalar first in files, and map like their matrix.
#ifndef BORESIGHT_BA_GEOMETRY_ROTATION_H_
#define BORESIGHT_BA_GEOMETRY_ROTATION_H_

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace boresight {

// The cross-product (skew-symmetric) matrix of v: Phi(v) b = v x b.
Eigen::Matrix3d Phi(const Eigen::Vector3d& v);

// exp(Phi(phi)) for a rotation vector phi (rad), exact for any |phi|, with a series
// branch below 1e-4 rad so tiny angles keep full relative precision.
Eigen::Matrix3d ExpRotation(const Eigen::Vector3d& phi);

// The rotation vector of a rotation matrix, |result| in [0, pi]; accurate near 0 and pi
// (computed through the unit quaternion, not through acos of the trace).
Eigen::Vector3d LogRotation(const Eigen::Matrix3d& rotation);

// Left Jacobian of SO(3): d/d(eps) ExpRotation(phi + eps) = Phi(J_l(phi) eps) ExpRotation(phi)
// to first order. Used to turn a perturbation of a rotation vector into a rotation.
Eigen::Matrix3d LeftJacobian(const Eigen::Vector3d& phi);

// Right Jacobian of SO(3), J_r(phi) = J_l(-phi): ExpRotation(phi + eps) =
// ExpRotation(phi) ExpRotation(J_r(phi) eps) to first order. It turns the time derivative
// of a rotation vector into a body rate: C = C0 Exp(phi(t)) has C^T dC/dt =
// Phi(J_r(phi) dphi/dt).
Eigen::Matrix3d RightJacobian(const Eigen::Vector3d& phi);

// J_r(phi)^{-1}, in closed form; finite for |phi| < 2 pi (LogRotation gives <= pi).
Eigen::Matrix3d RightJacobianInverse(const Eigen::Vector3d& phi);

// d/dt J_r(phi(t)) for phi(t) with derivative phi_dot (1/s): the term that makes the
// derivative of a body rate J_r(phi) phi_dot more than J_r(phi) phi_ddot.
Eigen::Matrix3d RightJacobianTimeDerivative(const Eigen::Vector3d& phi,
                                            const Eigen::Vector3d& phi_dot);

// Unit quaternion from scalar-first components (not normalised here).
Eigen::Quaterniond QuaternionWxyz(double w, double x, double y, double z);

// The boresight correction of a camera: C_EK = exp(-Phi(theta)) C_EK*, theta in rad.
Eigen::Matrix3d CorrectedCek(const Eigen::Vector3d& theta, const Eigen::Matrix3d& c_ek_model);

// The angle (rad) of the rotation a^T b: how far apart two rotation matrices are.
double RotationDistance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

}  // namespace boresight

#endif  // BORESIGHT_BA_GEOMETRY_ROTATION_H_
