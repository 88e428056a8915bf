// Gaussian priors as whitened residuals: a point's catalogue position with east/north/up
// sigmas, and the per-image star-tracker (delta, rad about E axes), GPS (dR, m) and the
// camera's relative focal-length (df) corrections, each with prior mean zero. The
// Jacobians are constant, precomputed at construction.
#ifndef BORESIGHT_RESIDUALS_PRIOR_RESIDUALS_H_
#define BORESIGHT_RESIDUALS_PRIOR_RESIDUALS_H_

#include <ceres/sized_cost_function.h>

#include <Eigen/Core>

namespace boresight {

// W (P - P0), W = diag(1/sigma_e, 1/sigma_n, 1/sigma_u) EcefFromEnu(lat, lon)^T: the
// point's error in the local east/north/up frame, whitened. One block: P (3, m ECEF).
class PointPriorResidual final : public ceres::SizedCostFunction<3, 3> {
 public:
  // point0_m: prior position, ECEF m; ecef_from_enu: columns east, north, up at the
  // point (ba/geometry/wgs84.h EcefFromEnu); sigma_enu_m: each > 0 (checked).
  PointPriorResidual(const Eigen::Vector3d& point0_m,
                     const Eigen::Matrix3d& ecef_from_enu,
                     const Eigen::Vector3d& sigma_enu_m);
  // The same with the frame at geodetic latitude and longitude (rad).
  PointPriorResidual(const Eigen::Vector3d& point0_m, double lat_rad, double lon_rad,
                     const Eigen::Vector3d& sigma_enu_m);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  Eigen::Vector3d point0_m_;
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> sqrt_information_;  // W
};

// delta / sigma per E axis: the star-tracker error of one image. One block: delta (3,
// rad).
class AttitudePriorResidual final : public ceres::SizedCostFunction<3, 3> {
 public:
  // sigma_rad: about E axes 1, 2, 3, each > 0 (checked).
  explicit AttitudePriorResidual(const Eigen::Vector3d& sigma_rad);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  Eigen::Vector3d inv_sigma_;
};

// dR / sigma: the GPS error of one image, the same sigma per axis. One block: dR (3, m).
class PositionPriorResidual final : public ceres::SizedCostFunction<3, 3> {
 public:
  explicit PositionPriorResidual(double sigma_m);  // > 0 (checked)

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  double inv_sigma_;
};

// x / sigma: a zero-mean prior on one scalar. One block: x (1). A value "known exactly"
// (sigma 0) gets no prior: hold the block constant instead. The two uses below are
// separate types so that the error budget (ba/experiment/cramer_rao.cc) can tell them.
class ScalarPriorResidual : public ceres::SizedCostFunction<1, 1> {
 public:
  explicit ScalarPriorResidual(double sigma);  // > 0 (checked)

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  double inv_sigma_;
};

// df / sigma_rel: the camera's relative focal-length error.
class FocalPriorResidual final : public ScalarPriorResidual {
 public:
  using ScalarPriorResidual::ScalarPriorResidual;
};

// dt / sigma_s: the correction of the camera's clock offset (FLIGHT-DATA.md
// sigma_time_offset_s), s.
class ClockPriorResidual final : public ScalarPriorResidual {
 public:
  using ScalarPriorResidual::ScalarPriorResidual;
};

// (x - mean) / sigma per component of the camera's interior-orientation block
// [dcx_px, dcy_px, k1, k2, k3, p1, p2] (collinearity_residual.h): each parameter with its
// own prior. A component with sigma 0 is held by the problem (a SubsetManifold) and gets
// a zero row. One block: the interior (7).
class InteriorPriorResidual final : public ceres::SizedCostFunction<7, 7> {
 public:
  // sigma: each >= 0 and at least one > 0 (checked); mean in the block's units.
  InteriorPriorResidual(const Eigen::Matrix<double, 7, 1>& mean,
                        const Eigen::Matrix<double, 7, 1>& sigma);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  Eigen::Matrix<double, 7, 1> mean_;
  Eigen::Matrix<double, 7, 1> inv_sigma_;  // 0 for held components
};

}  // namespace boresight

#endif  // BORESIGHT_RESIDUALS_PRIOR_RESIDUALS_H_
