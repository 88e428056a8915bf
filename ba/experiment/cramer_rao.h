// The Cramer-Rao bound of the boresight angles: the inverse Fisher information of the
// calibration spec's own residuals and priors (ba/calib/calibration_spec.h),
// evaluated with every parameter block at its TRUE value, theta's block marginalised
// over all nuisance blocks. Measurement model it assumes: every whitened residual is
// N(0, 1); pixel rounding enters as a Gaussian of variance p^2/12 (sigma_px of the set).
#ifndef BORESIGHT_BA_EXPERIMENT_CRAMER_RAO_H_
#define BORESIGHT_BA_EXPERIMENT_CRAMER_RAO_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "ba/calib/ceres_calibration.h"
#include "ba/calib/sightings.h"
#include "ba/estimation/problem_spec.h"
#include "ba/sim/simulator.h"

namespace boresight {

// True values in the problem's parameterisation (corrections to the measured values).
struct CalibrationTruth {
  std::vector<Eigen::Vector3d> theta_rad;     // per camera
  std::vector<double> focal_rel;              // per camera, df = f_true / f_model - 1
  std::vector<Eigen::Vector3d> attitude_rad;  // per image, delta: C_JE = C_JE* Exp(delta)
  std::vector<Eigen::Vector3d> position_m;    // per image, dR = O_true - R*
  std::vector<Eigen::Vector3d> point_m;       // per point, true ECEF
  // Per camera, the true interior block [dcx, dcy, k1, k2, k3, p1, p2] (dcx = true cx -
  // camera.csv's); empty: the camera.csv values are the truth.
  std::vector<InteriorVector> interior;
  // Per camera, the true clock correction dt (s: true offset - camera.csv's), for the
  // cameras whose clock is estimated (0 otherwise); their images' corrections above are
  // then taken from the poses moved by it, as the clocked residual sees them.
  std::vector<double> clock_s;
  // Per camera, the true terms of a theta model after theta0 (theta_rad is theta0);
  // empty: theta constant.
  std::vector<std::vector<Eigen::Vector3d>> theta_terms_rad;
};

// Per image, the true corrections to the measured pose of `exposures` (delta: C_JE =
// C_JE* Exp(delta); dR = O_true - R*), from the measured values as a problem sees them,
// so the corrected pose is the true one whatever rounding the files carried.
void TrueImageCorrections(const std::vector<Exposure>& exposures, const SimTruth& truth,
                          std::vector<Eigen::Vector3d>* attitude_rad,
                          std::vector<Eigen::Vector3d>* position_m);

// The truth of a simulated set in the problem's terms (the set holds one camera).
CalibrationTruth TruthOfSimulation(const CalibrationData& data, const SimTruth& truth);

// The calibration spec as the solver builds it (robust loss off, nothing excluded) with
// every block starting at the truth: its J^T J there is the Fisher information the
// bounds invert.
ProblemSpec CalibrationSpecAtTruth(const CalibrationData& data,
                                   const CeresCalibrationOptions& model,
                                   const CalibrationTruth& truth);

// Per camera that has control sightings, in camera order: the bound on the covariance
// of [theta0; terms] of model.theta_model (3 (1 + m) square, rad^2, the rate per day).
bool CramerRaoThetaModel(const CalibrationData& data,
                         const CeresCalibrationOptions& model,
                         const CalibrationTruth& truth,
                         std::vector<Eigen::MatrixXd>* covariance, std::string* error);

// Per camera that has control sightings, in camera order: the bound on the covariance
// of its interior block (px and unitless; rows and columns of held parameters zero).
bool CramerRaoInterior(const CalibrationData& data, const CeresCalibrationOptions& model,
                       const CalibrationTruth& truth,
                       std::vector<Eigen::Matrix<double, 7, 7>>* covariance,
                       std::string* error);

// Per camera that has control sightings, in camera order: the bound on the covariance
// of theta (rad^2), for the nuisance switches of `model` (estimate_* on: the nuisance is
// unknown with its prior; off: known exactly). Robust loss is ignored (the bound is for
// the Gaussian model). False with *error when the information is singular.
bool CramerRaoTheta(const CalibrationData& data, const CeresCalibrationOptions& model,
                    const CalibrationTruth& truth, std::vector<Eigen::Matrix3d>* covariance,
                    std::string* error);

// The bound split by error source. The efficient estimator's covariance P = F^-1, with
// F = sum_s F_s over the residual groups s, is sum_s P F_s P: each term is what source s
// alone contributes (every other source off, the same weights), so the shares add up to
// the bound. This is the bound of the paper's error budget (experiment
// --error_source=only:SOURCE).
enum class BoundSource { kPixels, kStarTracker, kGps, kMarkers, kFocal, kClock };
constexpr int kBoundSources = 6;
struct BoundShares {
  Eigen::Matrix3d total;                   // P_theta, as CramerRaoTheta gives it
  Eigen::Matrix3d share[kBoundSources];    // (P F_s P)_theta, indexed by BoundSource
};
// Camera 0's theta only (the series' single-camera sets); dense, small problems.
bool CramerRaoThetaShares(const CalibrationData& data, const CeresCalibrationOptions& model,
                          const CalibrationTruth& truth, BoundShares* shares,
                          std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_EXPERIMENT_CRAMER_RAO_H_
