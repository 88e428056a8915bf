// Full nonlinear least squares for the boresight angles with Ceres: collinearity
// residuals (pixels) over theta per camera and, by default, every nuisance quantity the
// image set gives a sigma for (marker coordinates, per-image star-tracker attitude and
// GPS position, focal length when sigma_focal_rel > 0), each with its prior, so that the
// covariance of theta accounts for them. Levenberg-Marquardt, Schur solvers.
#ifndef BORESIGHT_BA_CALIB_CERES_CALIBRATION_H_
#define BORESIGHT_BA_CALIB_CERES_CALIBRATION_H_

#include <string>
#include <vector>

#include "ba/calib/calibration_result.h"
#include "ba/calib/interior_selection.h"
#include "ba/calib/sightings.h"
#include "ba/estimation/problem_spec.h"
#include "ba/estimation/solve.h"
#include "ba/model/theta_model.h"

namespace boresight {

struct CeresCalibrationOptions {
  MeasurementModel model = MeasurementModel::kCollinearity;
  // Nuisance blocks, each estimated with its prior when on (and the set gives a sigma).
  bool estimate_points = true;     // marker coordinates (ENU sigmas of points.csv)
  bool estimate_attitudes = true;  // per-image star-tracker error (sigma_st*)
  // Telemetry sets: the star-tracker corrections with their joint prior (shared samples,
  // Gauss-Markov; ba/calib/star_tracker_correlation.h). false: each exposure with its
  // own sigma as if independent, the naive estimator, kept for comparisons only.
  bool correlate_star_tracker = true;
  bool estimate_positions = true;  // per-image GPS error (sigma_pos_m)
  bool estimate_focal = true;      // per camera, only when sigma_focal_rel > 0
  // Interior parameters, each only when camera.csv gives it a prior sigma.
  InteriorSelection estimate_interior;
  RobustLoss robust = RobustLoss::kNone;
  double robust_scale_px = 3.0;    // Huber/Cauchy scale in pixels (> 0)
  // Per camera (empty = none held): angles (t1, t2, t3) held at 0, set by the
  // observability check or by the user.
  std::vector<Eigen::Vector3i> held;
  // Per camera (empty = none held): the clock offset held at camera.csv's time_offset_s
  // although sigma_time_offset_s > 0 (the clock observability check, --hold_unobservable).
  std::vector<bool> held_clock;
  // Iterations, tolerances, threads and the linear-solver rule (ba/estimation/solve.h).
  SolverSettings solver;
  bool compute_covariance = true;
  // Iterative rejection of gross errors (mis-identified markers): after a solve, every
  // sighting whose |residual| / sigma_px exceeds reject_sigma is dropped and the problem
  // solved again, until none is added (at most max_reject_rounds). 0 = off. Best with a
  // robust loss, whose first solve is not dragged by the outliers.
  double reject_sigma = 0.0;
  int max_reject_rounds = 10;
  // Sightings (indices into CalibrationData::sightings) left out of the problem; set by
  // the rejection loop.
  std::vector<bool> excluded_sightings;
  bool trace = false;  // theta after every Levenberg-Marquardt iteration
  // How theta changes over the set's exposures (FLIGHT-DATA.md --theta_model): every
  // camera estimates theta0 and the model's terms; constant is the set as before.
  ThetaModel theta_model;

  bool IsValid(std::string* why) const;
};

// Whether `model` can be estimated from `data`: its orbital terms need every image's
// argument of latitude (ba/model/orbit_phase.h). False with *error naming the first
// image without one.
bool ThetaModelApplies(const CalibrationData& data, const ThetaModel& model,
                       std::string* error);

bool SolveCeres(const CalibrationData& data, const CeresCalibrationOptions& options,
                CalibrationResult* result, std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_CERES_CALIBRATION_H_
