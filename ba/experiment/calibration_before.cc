// The calibration before a geo-referencing row (see calibration_before.h).
#include "ba/experiment/calibration_before.h"

#include <cmath>

namespace boresight {

ScenarioOptions GeorefScenarioOf(const ScenarioOptions& calibration,
                                 ScenarioOptions georef) {
  // Same (seed, run) and same error pass would repeat the calibration images'
  // star-tracker, GPS and pointing draws (errors below the bound in Tables 3-4).
  if (georef.error_pass == calibration.error_pass)
    georef.error_pass = calibration.error_pass + 1;
  return georef;
}

bool CalibrationFitsCamera(const ImageSet& calibration_set, const ImageSet& georef_set,
                           std::string* why) {
  // Relative to the calibration's focal length: a simulated camera's focal length is
  // pixel * altitude / resolution, equal to the last bit for the same camera.
  if (calibration_set.cameras.size() != georef_set.cameras.size() ||
      std::abs(calibration_set.cameras[0].focal_m - georef_set.cameras[0].focal_m) >
          1e-9 * calibration_set.cameras[0].focal_m) {
    *why =
        "the calibration set's camera is not the geo-referencing set's (model focal "
        "length or number of cameras differs)";
    return false;
  }
  return true;
}

}  // namespace boresight
