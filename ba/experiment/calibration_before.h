// A geo-referencing row and the calibration before it (Tables 3-4): the paper calibrates
// on one set, then images the objects with the same camera. Run k simulates both sets
// with the streams (seed, k), so they share the camera truth; the rules here say which
// errors the geo-referencing set draws and when a calibration describes its camera at
// all. Used alike by the series and by the planner, so a planned row is the experiment's
// row.
#ifndef BORESIGHT_BA_EXPERIMENT_CALIBRATION_BEFORE_H_
#define BORESIGHT_BA_EXPERIMENT_CALIBRATION_BEFORE_H_

#include <string>

#include "ba/model/image_set.h"
#include "ba/sim/scenario.h"

namespace boresight {

// The geo-referencing scenario of a row as the series simulates it after calibrating on
// `calibration`: the same camera truth, its own measurement errors (the next error pass
// when both would draw the same: the calibration would cancel them image for image).
ScenarioOptions GeorefScenarioOf(const ScenarioOptions& calibration,
                                 ScenarioOptions georef);

// A calibration describes the camera it was computed for: another model focal length
// (e.g. another resolution) or another number of cameras means another camera, and the
// result would not apply. False with *why (the sets' roles named) when it does not.
bool CalibrationFitsCamera(const ImageSet& calibration_set, const ImageSet& georef_set,
                           std::string* why);

}  // namespace boresight

#endif  // BORESIGHT_BA_EXPERIMENT_CALIBRATION_BEFORE_H_
