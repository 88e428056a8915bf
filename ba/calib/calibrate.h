// One calibration run as the `calibrate` command performs it: the observability check
// (which refuses, or holds, angles the data cannot determine), then each requested
// solver on the same data, each with its pixel residuals. No I/O.
#ifndef BORESIGHT_BA_CALIB_CALIBRATE_H_
#define BORESIGHT_BA_CALIB_CALIBRATE_H_

#include <string>
#include <vector>

#include "ba/calib/calibration_result.h"
#include "ba/calib/ceres_calibration.h"
#include "ba/calib/clock_observability.h"
#include "ba/calib/fuzzy_observer.h"
#include "ba/calib/interior_correlation.h"
#include "ba/calib/observability.h"
#include "ba/calib/pass_estimates.h"
#include "ba/calib/reference_solvers.h"
#include "ba/calib/sightings.h"
#include "ba/calib/theta_model_choice.h"
#include "ba/calib/theta_model_observability.h"

namespace boresight {

enum class SolverKind { kCeres, kIterated, kLinear, kFuzzy };
const char* SolverName(SolverKind kind);  // "ceres", "iterated", "linear", "fuzzy"
// "ceres|iterated|linear|fuzzy|all" -> kinds (all: ceres first). False if unknown.
bool ParseSolvers(const std::string& text, std::vector<SolverKind>* kinds);

struct CalibrateOptions {
  std::vector<SolverKind> solvers = {SolverKind::kCeres};
  CeresCalibrationOptions ceres;
  IteratedOptions iterated;  // its `held` is overwritten by the run's
  FuzzyOptions fuzzy;
  ObservabilityOptions observability;
  InteriorCorrelationOptions interior_correlation;
  // Angles the user holds, per camera (empty: none).
  std::vector<Eigen::Vector3i> held;
  // Angles (and clock offsets) found unobservable: hold them at 0 (at camera.csv's
  // time_offset_s) (true) or refuse to calibrate (false).
  bool hold_unobservable = false;
  // A time-varying theta (ceres.theta_model not constant): the level of the model-choice
  // test (ba/calib/theta_model_choice.h).
  double model_alpha = 0.01;
};

struct CalibrationRun {
  std::vector<CameraObservability> observability;
  // Cameras whose interior orientation ceres estimates: the joint correlations.
  std::vector<CameraCorrelation> interior_correlations;
  // Cameras whose clock offset ceres estimates: what the data tell of it.
  std::vector<CameraClockObservability> clock_observability;
  // Per camera: the clock offset held at camera.csv's value (unobservable, held).
  std::vector<bool> held_clock;
  // Named findings about the data and the result (images without markers, markers off
  // the sensor, angles beyond the small-angle regime), one line each.
  std::vector<std::string> warnings;
  std::vector<Eigen::Vector3i> held;        // per camera, what every solver held
  std::vector<CalibrationResult> results;   // one per solver, in the requested order
  // A time-varying theta: what the data tell of its terms, and the nested models'
  // likelihood-ratio test.
  std::vector<ThetaModelObservability> theta_observability;
  std::optional<ThetaModelChoice> theta_model_choice;
  // Per camera of the set: its passes, each calibrated alone with a constant theta.
  std::vector<std::vector<PassEstimate>> pass_estimates;
};

// False with *error when a marker lies behind the camera (named), when an angle is
// unobservable and not held (the error names the camera, the angle and the figure), when
// a combination of angles and interior parameters is determined by neither the data nor
// the priors (named), when a clock offset is unobservable and not held (named, with its
// figures), or when a solver fails. Strongly correlated pairs are warnings.
bool RunCalibration(const CalibrationData& data, const CalibrateOptions& options,
                    CalibrationRun* run, std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_CALIBRATE_H_
