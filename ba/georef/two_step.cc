// calibrate-then-georef for the adjust report (see two_step.h).
#include "ba/georef/two_step.h"

#include "ba/georef/adjust.h"

namespace boresight {

TwoStepComparison RunTwoStep(const ImageSet& set, const HeightSource& height,
                             const ThetaModel& theta_model) {
  TwoStepComparison t;
  CalibrationData data;
  CalibrateOptions co;
  co.hold_unobservable = true;
  co.ceres.theta_model = theta_model;
  GeorefContext context;
  GeorefOptions go;
  go.height = height;
  t.done = BuildCalibrationData(set, &data, &t.error) &&
           RunCalibration(data, co, &t.calibration, &t.error) &&
           MakeGeorefContext(set, CalibrationInputs(set, t.calibration.results.front()),
                             &context, &t.error) &&
           RunGeoref(context, go, &t.georef, &t.error);
  if (t.done) t.error.clear();
  return t;
}

}  // namespace boresight
