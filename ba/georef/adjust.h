// The joint adjustment: one Ceres problem over every image of a set, with the boresight
// angles of each camera, the control points (with their catalogue priors), the object
// points (free; with a height prior when seen once), per-image star-tracker and GPS
// corrections with their priors and, if asked, the focal length. Check points never
// enter; they are located afterwards with the adjusted calibration. Points are
// eliminated by the Schur complement, in the solve (DENSE_SCHUR, SPARSE_SCHUR for a
// large reduced system) and in the covariance.
#ifndef BORESIGHT_BA_GEOREF_ADJUST_H_
#define BORESIGHT_BA_GEOREF_ADJUST_H_

#include <optional>
#include <string>
#include <vector>

#include "ba/calib/calibrate.h"
#include "ba/calib/calibration_result.h"
#include "ba/georef/georef.h"
#include "ba/model/image_set.h"

namespace boresight {

struct AdjustOptions {
  bool estimate_attitudes = true;  // per-image star-tracker corrections with priors
  bool estimate_positions = true;  // per-image GPS corrections with priors
  bool estimate_points = true;     // control points with their catalogue priors
  // Per camera where camera.csv declares sigma_focal_rel > 0, with that prior: holding a
  // focal length the data call uncertain leaves its error out of the covariance (corner
  // objects ~2x over-confident in tests/georef/adjust_test.cc).
  bool estimate_focal = true;
  // Per camera (empty: none): angles held at 0.
  std::vector<Eigen::Vector3i> held;
  // Height prior for objects seen in one image (and its sd), as in georef.
  HeightSource height;
  int max_iterations = 100;
  // Reduced camera system (all but the points) up to this many columns: DENSE_SCHUR;
  // above: SPARSE_SCHUR (SuiteSparse). The system is dense when points are seen in many
  // images; 2000 columns factorise in about a second.
  int dense_schur_max_columns = 2000;
  // Also run calibrate-then-georef on the same set for the report's comparison.
  bool compare_two_step = true;
  bool IsValid(std::string* why) const;
};

// Where the time of an adjustment went (Ceres' own clocks, and ours for the covariance).
struct AdjustTimings {
  std::vector<double> iteration_seconds;  // per Levenberg-Marquardt iteration
  double solve_seconds = 0.0;             // ceres::Solve in all
  double linear_solver_seconds = 0.0;
  double jacobian_seconds = 0.0;
  double residual_seconds = 0.0;
  double covariance_seconds = 0.0;  // every marginal covariance (Schur complement)
};

struct AdjustResult {
  // Solver "adjust": theta (and focal) per camera with marginal covariance, iterations,
  // cost, sigma0, and the pixel residuals of every observation used.
  CalibrationResult calibration;
  std::vector<LocatedPoint> points;  // every point of the set, in set order
  CheckPointStats checks;
  std::string linear_solver;  // "DENSE_SCHUR" or "SPARSE_SCHUR"
  std::string schur_structure;  // Ceres' eliminator, e.g. "2,3,3" or "d,d,d" (generic)
  int reduced_columns = 0;      // tangent size of the reduced camera system
  AdjustTimings timings;
  int parameter_blocks = 0;
  int residual_blocks = 0;
  std::vector<std::string> warnings;
  // calibrate (ceres, default options, unobservable angles held) then georef (auto).
  bool two_step_done = false;
  std::string two_step_error;
  CalibrationRun two_step_calibration;
  GeorefResult two_step_georef;
};

bool RunAdjustment(const ImageSet& set, const AdjustOptions& options,
                   AdjustResult* result, std::string* error);

// The calibration a georef applies, from a calibration result's cameras (focal and its
// sd included); cameras the result does not have get theta 0 and the model focal.
std::vector<CameraCalibrationInput> CalibrationInputs(const ImageSet& set,
                                                      const CalibrationResult& result);

}  // namespace boresight

#endif  // BORESIGHT_BA_GEOREF_ADJUST_H_
