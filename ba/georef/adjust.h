// The joint adjustment: the spec of adjust_spec.h solved by the estimation core, points
// eliminated by the Schur complement in the solve and in the covariance, so that every
// object of a million-observation adjustment gets its covariance. Check points never
// enter; they are located afterwards with the adjusted calibration.
#ifndef BORESIGHT_BA_GEOREF_ADJUST_H_
#define BORESIGHT_BA_GEOREF_ADJUST_H_

#include <optional>
#include <string>
#include <vector>

#include "ba/calib/calibration_result.h"
#include "ba/georef/adjust_spec.h"
#include "ba/georef/georef.h"
#include "ba/model/image_set.h"

namespace boresight {

// Where the time of an adjustment went (Ceres' own clocks, and ours for the covariance).
struct AdjustTimings {
  std::vector<double> iteration_seconds;  // per Levenberg-Marquardt iteration
  double solve_seconds = 0.0;             // ceres::Solve in all (the last round's)
  double linear_solver_seconds = 0.0;
  double jacobian_seconds = 0.0;
  double residual_seconds = 0.0;
  double covariance_seconds = 0.0;  // every marginal covariance (Schur complement)
};

struct AdjustResult {
  // Solver "adjust": theta (and focal) per camera with marginal covariance, iterations,
  // cost, sigma0, and the pixel residuals of every observation used (rejected ones
  // marked outlier).
  CalibrationResult calibration;
  std::vector<LocatedPoint> points;  // every point of the set, in set order
  CheckPointStats checks;
  // Per image the measured pose with its adjusted star-tracker and GPS corrections
  // (an image the adjustment did not use keeps the measured one); epochs unchanged.
  std::vector<Exposure> exposures;
  std::string linear_solver;    // "DENSE_SCHUR" or "SPARSE_SCHUR"
  // Ceres' eliminator, e.g. "2,3,3" or "d,d,d" (generic); "batched": the batched step.
  std::string schur_structure;
  int reduced_columns = 0;      // tangent size of the reduced camera system
  // The batched step's parts of that system (0: Ceres' solver), the columns they
  // share and the largest part's columns (solve.h's SolveReport).
  int reduced_parts = 0, reduced_shared = 0, largest_part_columns = 0;
  // The parts the covariance held that system in (0: no Schur covariance), and the
  // columns they share (schur_covariance.h).
  int covariance_parts = 0;
  int covariance_shared = 0;
  AdjustTimings timings;
  int parameter_blocks = 0;
  int residual_blocks = 0;
  int reject_rounds = 1;  // solves (rejection rounds)
  std::vector<std::string> warnings;
  // With a theta model: per image, days since the set's first exposure and u.
  std::vector<OrbitPhase> phases;
};

bool RunAdjustment(const ImageSet& set, const AdjustOptions& options,
                   AdjustResult* result, std::string* error);

// The calibration a georef applies, from a calibration result's cameras (focal and its
// sd included); cameras the result does not have get theta 0 and the model focal.
std::vector<CameraCalibrationInput> CalibrationInputs(const ImageSet& set,
                                                      const CalibrationResult& result);

}  // namespace boresight

#endif  // BORESIGHT_BA_GEOREF_ADJUST_H_
