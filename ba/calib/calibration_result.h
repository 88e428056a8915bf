// What a calibration solver returns: per camera the boresight angles theta (rad, the
// DATASET.md convention C_EK = exp(-Phi(theta)) C_EK*), their covariance when the
// solver gives one, the focal length, and the solver's run statistics.
#ifndef BORESIGHT_BA_CALIB_CALIBRATION_RESULT_H_
#define BORESIGHT_BA_CALIB_CALIBRATION_RESULT_H_

#include <Eigen/Core>
#include <bitset>
#include <optional>
#include <string>
#include <vector>

#include "ba/estimation/estimation_problem.h"  // ObservationResidual
#include "ba/geometry/utc_time.h"
#include "ba/model/camera_model.h"
#include "ba/model/theta_model.h"

namespace boresight {

struct CameraCalibration {
  int camera = -1;
  Eigen::Vector3d theta_rad = Eigen::Vector3d::Zero();
  // Angles held at their initial value because the data cannot determine them.
  Eigen::Vector3i held = Eigen::Vector3i::Zero();
  std::optional<Eigen::Matrix3d> covariance_rad2;  // of theta (rows of held angles zero)
  // A theta model (ba/model/theta_model.h): theta_rad is theta0, these the further terms
  // (rad, the rate rad per day), and the covariance of [theta0; terms] (3 (1 + m)).
  std::vector<Eigen::Vector3d> theta_terms_rad;
  std::optional<Eigen::MatrixXd> theta_model_covariance_rad2;
  double focal_m = 0.0;                            // model or estimated
  std::optional<double> sd_focal_m;
  // The principal point and distortion the solver used: estimated (ceres, adjust) with
  // camera.csv's values where held; none: camera.csv's (the reference solvers).
  std::optional<InteriorOrientation> interior;
  // Which of [cx, cy, k1, k2, k3, p1, p2] were estimated, and their covariance (px and
  // unitless; rows and columns of held ones zero) when the solver gives one.
  std::bitset<7> interior_estimated;
  std::optional<Eigen::Matrix<double, 7, 7>> interior_covariance;
  // The camera's clock offset (FLIGHT-DATA.md time_offset_s): camera.csv's model value
  // plus the estimated dt, and dt's sd when it was estimated with a covariance.
  double time_offset_s = 0.0;
  bool clock_estimated = false;
  std::optional<double> sd_time_offset_s;
  // The joint covariance of the camera's estimated parameters, named in
  // parameter_names (t1 t2 t3, df the relative focal correction, the estimated interior
  // parameters, dt; held ones left out): where their correlations are read. None when
  // the covariance method gave marginal blocks only (sparse).
  std::optional<Eigen::MatrixXd> parameter_covariance;
  std::vector<std::string> parameter_names;
};

// One line of a solver's per-pass trace (fuzzy observer, iterated least squares).
struct PassTrace {
  int pass = 0;
  int camera = 0;
  Eigen::Vector3d theta_rad = Eigen::Vector3d::Zero();
};

// The held mask of `camera` from a per-camera list (empty list: nothing held).
inline Eigen::Vector3i HeldAngles(const std::vector<Eigen::Vector3i>& held, int camera) {
  return camera < static_cast<int>(held.size()) ? held[camera] : Eigen::Vector3i::Zero();
}

struct CalibrationResult {
  std::string solver;  // "ceres", "iterated", "linear", "fuzzy"
  std::vector<CameraCalibration> cameras;
  int iterations = 0;
  double final_cost = 0.0;  // 1/2 sum of squared whitened residuals of the solver's model
  bool converged = false;
  std::string termination;  // solver's own words
  // A-posteriori standard deviation of unit weight and its chi-square test (ceres).
  std::optional<double> sigma0;
  int degrees_of_freedom = 0;
  std::optional<double> chi2_p_value;
  // Set when every covariance of this result was multiplied by sigma0^2
  // (--scale_covariance_by_sigma0, ba/calib/sigma0_scaling.h): the sigma0 applied.
  std::optional<double> covariance_scaled_by_sigma0;
  std::vector<PassTrace> trace;
  // Pixel residuals of the control sightings at the solution (nuisance at their
  // estimates for ceres, at their measured values for the reference solvers).
  std::vector<ObservationResidual> residuals;
  int rejected_observations = 0;  // by iterative rejection (ceres --reject_sigma)
  // Adjusted marker positions (ECEF, m) with covariance, per point (ceres with
  // estimate_points); empty otherwise.
  std::vector<std::optional<Eigen::Vector3d>> points_m;
  std::vector<std::optional<Eigen::Matrix3d>> point_covariances_m2;
  std::vector<std::string> warnings;
  double seconds = 0.0;  // wall time of the solve
  // A theta model (the ceres solver, adjust): the model of every camera's
  // theta_terms_rad, the epoch t0 its days count from and the days its exposures span
  // (what georef needs to apply it: CalibrationInputs).
  ThetaModel theta_model;
  UtcTime theta_t0;
  double theta_span_days = 0.0;
};

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_CALIBRATION_RESULT_H_
