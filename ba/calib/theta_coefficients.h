// A time-varying theta's coefficient vector [theta0; term_1; ...; term_m] (3 (1 + m)):
// the order of the core's theta block and of CameraCalibration::
// theta_model_covariance_rad2, so one stacking serves the outputs, the plots and the
// series' errors.
#ifndef BORESIGHT_BA_CALIB_THETA_COEFFICIENTS_H_
#define BORESIGHT_BA_CALIB_THETA_COEFFICIENTS_H_

#include <Eigen/Core>
#include <vector>

#include "ba/calib/calibration_result.h"

namespace boresight {

inline Eigen::VectorXd StackTheta(const Eigen::Vector3d& theta0,
                                  const std::vector<Eigen::Vector3d>& terms) {
  Eigen::VectorXd c(3 * (1 + terms.size()));
  c.head<3>() = theta0;
  for (size_t j = 0; j < terms.size(); ++j) c.segment<3>(3 * (j + 1)) = terms[j];
  return c;
}

// B = [I, basis_1 I, ...] (3 x 3 (1 + m)): theta at an exposure is B c, its covariance
// B Sigma B^T.
inline Eigen::MatrixXd ThetaBasisMatrix(const std::vector<double>& basis) {
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(3, 3 * (1 + basis.size()));
  b.leftCols<3>().setIdentity();
  for (size_t j = 0; j < basis.size(); ++j)
    b.middleCols<3>(3 * (j + 1)) = basis[j] * Eigen::Matrix3d::Identity();
  return b;
}

inline Eigen::VectorXd ThetaCoefficients(const CameraCalibration& cal) {
  return StackTheta(cal.theta_rad, cal.theta_terms_rad);
}

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_THETA_COEFFICIENTS_H_
