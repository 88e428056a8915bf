// The joint adjustment: one Ceres problem over every image of a set, with the boresight
// angles of each camera, the control points (with their catalogue priors), the object
// points (free; with a height prior when seen once), per-image star-tracker and GPS
// corrections with their priors and, if asked, the focal length. Check points never
// enter; they are located afterwards with the adjusted calibration. Points are
// eliminated by the Schur complement (DENSE_SCHUR, SPARSE_SCHUR at scale).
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
  bool estimate_focal = false;     // per camera, where sigma_focal_rel > 0
  // Per camera (empty: none): angles held at 0.
  std::vector<Eigen::Vector3i> held;
  // Height prior for objects seen in one image (and its sd), as in georef.
  HeightSource height;
  int max_iterations = 100;
  int sparse_threshold_blocks = 400;  // above: SPARSE_SCHUR (SuiteSparse)
  int num_threads = 1;
  // Also run calibrate-then-georef on the same set for the report's comparison.
  bool compare_two_step = true;
  bool IsValid(std::string* why) const;
};

struct AdjustResult {
  // Solver "adjust": theta (and focal) per camera with marginal covariance, iterations,
  // cost, sigma0, and the pixel residuals of every observation used.
  CalibrationResult calibration;
  std::vector<LocatedPoint> points;  // every point of the set, in set order
  CheckPointStats checks;
  std::string linear_solver;  // "DENSE_SCHUR" or "SPARSE_SCHUR"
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
