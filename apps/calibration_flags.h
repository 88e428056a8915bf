// The flags of `calibrate`, shared with `experiment` (which honours the fuzzy observer's
// and the nuisance flags, its N_L coming from a rows file): definitions and their
// parsing into the solvers' options live here once.
#ifndef BORESIGHT_APPS_CALIBRATION_FLAGS_H_
#define BORESIGHT_APPS_CALIBRATION_FLAGS_H_

#include <gflags/gflags.h>

#include <string>

#include "ba/calib/calibrate.h"

DECLARE_bool(trace);
DECLARE_bool(correlate_star_tracker);

namespace boresight::app {

// Every calibrate flag into *o; false with *why (naming the flag) on a bad value.
bool CalibrateOptionsFromFlags(CalibrateOptions* o, std::string* why);

// The fuzzy observer's gain, loop order, s0, r, lambda and eps (not its passes).
bool FuzzyOptionsFromFlags(FuzzyOptions* o, std::string* why);

// The Ceres nuisance switches (--estimate_*) and --max_iterations.
void NuisanceFromFlags(CeresCalibrationOptions* c);

}  // namespace boresight::app

#endif  // BORESIGHT_APPS_CALIBRATION_FLAGS_H_
