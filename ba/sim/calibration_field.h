// The calibration-field scenario of issue 13, as ScenarioOptions for tests and benchmarks
// (the command line has the same in data/experiments/calibration-field.flags): a dense
// grid of control points with relief, as real calibration sites are, imaged at five
// pitches from +15 to -15 deg, with a camera whose principal point and distortion are
// unknown within their priors (the true camera drawn from those priors, as the focal
// length is). Two cameras:
// - narrow: the paper's camera (3 m at nadir, 7 um pixels, f = 1.563 m), an 8 x 8 grid
//   over 6 km (the frame's half-angle is 0.4 deg: a principal-point shift and a
//   boresight rotation are nearly the same motion of every point);
// - wide: 50 m at nadir with 5.5 um pixels (f = 73.7 mm, about +-16 deg), a 12 x 12
//   grid over 200 km, k1 = -0.05 (2 % of the radius at the corner).
#ifndef BORESIGHT_BA_SIM_CALIBRATION_FIELD_H_
#define BORESIGHT_BA_SIM_CALIBRATION_FIELD_H_

#include "ba/sim/scenario.h"

namespace boresight {

enum class FieldCamera { kNarrow, kWide };

ScenarioOptions CalibrationFieldScenario(FieldCamera camera);

}  // namespace boresight

#endif  // BORESIGHT_BA_SIM_CALIBRATION_FIELD_H_
