// The comparison the adjust report makes: calibrate (Ceres, default options,
// unobservable angles held, adjust's theta model) then georef (auto) on the same set. Not
// part of the estimator: the command runs it when asked and hands it to the report.
#ifndef BORESIGHT_BA_GEOREF_TWO_STEP_H_
#define BORESIGHT_BA_GEOREF_TWO_STEP_H_

#include <string>

#include "ba/calib/calibrate.h"
#include "ba/georef/georef.h"
#include "ba/model/image_set.h"

namespace boresight {

struct TwoStepComparison {
  bool done = false;
  std::string error;  // why not, when !done
  CalibrationRun calibration;
  GeorefResult georef;
};

// Never fails: a step that cannot run is recorded in `error`.
TwoStepComparison RunTwoStep(const ImageSet& set, const HeightSource& height,
                             const ThetaModel& theta_model = {});

}  // namespace boresight

#endif  // BORESIGHT_BA_GEOREF_TWO_STEP_H_
