// Rotation vectors: exp/log round trip on the edge-case set, Phi(a) b = a x b, the left
// and right Jacobians (and the right one's inverse and time derivative) against
// numerical differences, the boresight convention.
#include "ba/geometry/rotation.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <vector>

namespace boresight {
namespace {

constexpr double kArcmin = M_PI / (180.0 * 60.0);

std::vector<double> EdgeAngles() {
  return {0.0, 1e-9, 1e-6, 10 * kArcmin, M_PI / 180.0, 1e-4, 0.5, M_PI - 1e-6};
}

std::vector<Eigen::Vector3d> Axes() {
  return {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
          Eigen::Vector3d(1, -2, 0.5).normalized(), Eigen::Vector3d(-0.3, 0.1, 0.9).normalized()};
}

TEST(RotationTest, PhiIsTheCrossProduct) {
  const Eigen::Vector3d a(0.3, -1.2, 2.5), b(-0.7, 0.4, 1.1);
  EXPECT_LT((Phi(a) * b - a.cross(b)).norm(), 1e-15);
  EXPECT_LT((Phi(a) + Phi(a).transpose()).norm(), 1e-300);
}

TEST(RotationTest, ExpIsOrthonormalAndMatchesAngleAxis) {
  for (double angle : EdgeAngles()) {
    for (const Eigen::Vector3d& axis : Axes()) {
      const Eigen::Matrix3d r = ExpRotation(angle * axis);
      EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 4e-15);
      EXPECT_NEAR(r.determinant(), 1.0, 4e-15);
      const Eigen::Matrix3d reference = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
      EXPECT_LT((r - reference).norm(), 1e-15) << "angle " << angle;
    }
  }
}

TEST(RotationTest, LogInvertsExpOnEdgeCases) {
  for (double angle : EdgeAngles()) {
    for (const Eigen::Vector3d& axis : Axes()) {
      const Eigen::Vector3d phi = angle * axis;
      const Eigen::Vector3d back = LogRotation(ExpRotation(phi));
      // Relative precision for small angles (the series branches keep it); near pi the
      // matrix fixes the angle only to ~1e-16 absolute, so allow 1e-12 there.
      const double tol = angle < 3.0 ? std::max(4e-16 * angle, 1e-30) : 1e-12;
      EXPECT_LT((back - phi).norm(), tol) << "angle " << angle;
    }
  }
}

TEST(RotationTest, LeftJacobianMatchesNumericalDifferences) {
  for (double angle : {0.0, 1e-6, 10 * kArcmin, 1.0, 2.5}) {
    const Eigen::Vector3d phi = angle * Eigen::Vector3d(1, -2, 0.5).normalized();
    const Eigen::Matrix3d jl = LeftJacobian(phi);
    const Eigen::Matrix3d r0 = ExpRotation(phi);
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-7;
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      d[k] = h;
      // Exp(phi + d) Exp(phi)^T = Exp(J_l d) to first order: central difference of log.
      const Eigen::Vector3d plus = LogRotation(ExpRotation(phi + d) * r0.transpose());
      const Eigen::Vector3d minus = LogRotation(ExpRotation(phi - d) * r0.transpose());
      const Eigen::Vector3d numeric = (plus - minus) / (2 * h);
      EXPECT_LT((numeric - jl.col(k)).norm(), 1e-8) << "angle " << angle << " col " << k;
    }
  }
}

// 0, 1e-6 rad, 1 deg, the two series/closed-form switches of the time derivative
// (0.1 rad) from both sides, and near pi.
std::vector<double> JacobianAngles() {
  return {0.0, 1e-6, M_PI / 180.0, 0.0999, 0.1001, 1.0, 2.5, M_PI - 1e-6};
}

TEST(RotationTest, RightJacobianMatchesNumericalDifferences) {
  for (double angle : JacobianAngles()) {
    const Eigen::Vector3d phi = angle * Eigen::Vector3d(1, -2, 0.5).normalized();
    const Eigen::Matrix3d jr = RightJacobian(phi);
    const Eigen::Matrix3d r0_t = ExpRotation(phi).transpose();
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-7;
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      d[k] = h;
      // Exp(phi)^T Exp(phi + d) = Exp(J_r d) to first order. Central difference: O(h^2)
      // truncation (1e-14) plus rounding of the logs, ~1e-16 / h = 1e-9.
      const Eigen::Vector3d plus = LogRotation(r0_t * ExpRotation(phi + d));
      const Eigen::Vector3d minus = LogRotation(r0_t * ExpRotation(phi - d));
      const Eigen::Vector3d numeric = (plus - minus) / (2 * h);
      EXPECT_LT((numeric - jr.col(k)).norm(), 1e-8) << "angle " << angle << " col " << k;
    }
    // J_r(phi) = J_l(phi)^T (Phi(phi) is skew): an independent identity.
    EXPECT_LT((jr - LeftJacobian(phi).transpose()).norm(), 1e-15) << "angle " << angle;
  }
}

TEST(RotationTest, RightJacobianInverseInvertsIt) {
  for (double angle : JacobianAngles()) {
    for (const Eigen::Vector3d& axis : Axes()) {
      const Eigen::Vector3d phi = angle * axis;
      const Eigen::Matrix3d product = RightJacobianInverse(phi) * RightJacobian(phi);
      // Both are well conditioned up to pi (J_r's smallest singular value is
      // 2 sin(theta/2) / theta >= 2 / pi), so the product is the identity to rounding.
      EXPECT_LT((product - Eigen::Matrix3d::Identity()).norm(), 1e-14)
          << "angle " << angle;
      // The axis is a fixed vector of both: J_r^{-1} phi = phi.
      EXPECT_LT((RightJacobianInverse(phi) * phi - phi).norm(), 1e-15 * (1.0 + angle));
    }
  }
}

TEST(RotationTest, RightJacobianTimeDerivativeMatchesNumericalDifferences) {
  const Eigen::Vector3d phi_dot(0.3, 0.2, -0.7);  // 1/s, not parallel to phi
  for (double angle : JacobianAngles()) {
    const Eigen::Vector3d phi = angle * Eigen::Vector3d(1, -2, 0.5).normalized();
    const double h = 1e-5;  // s
    const Eigen::Matrix3d numeric =
        (RightJacobian(phi + h * phi_dot) - RightJacobian(phi - h * phi_dot)) / (2 * h);
    // Truncation h^2 / 6 |d3 J_r / dt3| ~ 1e-11 (the coefficients' derivatives are O(1));
    // rounding 1e-16 / h = 1e-11.
    EXPECT_LT((numeric - RightJacobianTimeDerivative(phi, phi_dot)).norm(), 1e-9)
        << "angle " << angle;
  }
  // At phi = 0 only -b K_dot survives: -Phi(phi_dot) / 2.
  const Eigen::Matrix3d at_zero =
      RightJacobianTimeDerivative(Eigen::Vector3d::Zero(), phi_dot);
  EXPECT_LT((at_zero + 0.5 * Phi(phi_dot)).norm(), 1e-16);
}

TEST(RotationTest, CorrectedCekIsFirstOrderPaperFormula) {
  // C_EK = exp(-Phi(theta)) C_EK* ~ (E3 - Phi(theta)) C_EK*: difference is O(theta^2).
  const Eigen::Matrix3d model = ExpRotation(Eigen::Vector3d(0.1, 0.2, -0.3));
  const Eigen::Vector3d theta = 10 * kArcmin * Eigen::Vector3d(1, 0.5, -1).normalized();
  const Eigen::Matrix3d exact = CorrectedCek(theta, model);
  const Eigen::Matrix3d first = (Eigen::Matrix3d::Identity() - Phi(theta)) * model;
  EXPECT_LT((exact - first).norm(), theta.squaredNorm());
  EXPECT_GT((exact - first).norm(), 0.1 * theta.squaredNorm());
  EXPECT_NEAR(RotationDistance(exact, model), theta.norm(), 1e-15);
}

// docs/flight-data.md: Shuster's (JPL) attitude matrix of q = (q1, q2, q3, q4), q4 the
// scalar, A = (q4^2 - |q|^2) I + 2 q q^T - 2 q4 [q x], is the transpose of the Hamilton
// matrix (Eigen) of the same four numbers: a JPL "inertial to body" quaternion is
// Hamilton's "body to inertial" one, written scalar last.
TEST(RotationTest, JplAttitudeMatrixIsTheTransposeOfHamiltons) {
  const Eigen::Vector4d q = Eigen::Vector4d(0.3, -0.5, 0.1, 0.8).normalized();
  const Eigen::Vector3d v = q.head<3>();
  const double q4 = q[3];
  const Eigen::Matrix3d jpl = (q4 * q4 - v.squaredNorm()) * Eigen::Matrix3d::Identity() +
                              2.0 * v * v.transpose() - 2.0 * q4 * Phi(v);
  const Eigen::Matrix3d hamilton =
      Eigen::Quaterniond(q[3], q[0], q[1], q[2]).toRotationMatrix();
  EXPECT_NEAR((jpl - hamilton.transpose()).norm(), 0.0, 1e-15);
  EXPECT_GT((jpl - hamilton).norm(), 0.1);  // not symmetric: the direction matters
}

}  // namespace
}  // namespace boresight
