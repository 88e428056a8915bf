// Shared set-up of the geo-referencing tests: the paper's Table 3 / Table 4 scenarios
// (objects on a 4 x 4 grid, camera aimed at O7), optionally noise-free, simulated with
// a fixed seed, and the calibration input that is the simulator's truth.
#ifndef BORESIGHT_TESTS_GEOREF_GEOREF_TEST_UTIL_H_
#define BORESIGHT_TESTS_GEOREF_GEOREF_TEST_UTIL_H_

#include <memory>
#include <vector>

#include "ba/georef/georef.h"
#include "ba/sim/scenario.h"
#include "ba/sim/simulator.h"

namespace boresight::testing {

// Table 3 row 1: no markers, 16 objects, two images at +-2.5 deg aimed at O7.
ScenarioOptions Table3();
// Table 4: the same with one image at 2.5 deg.
ScenarioOptions Table4();
// Every measurement error off (the boresight and focal truth still drawn).
ScenarioOptions NoiseFree(ScenarioOptions options);
// The joint adjustment's set: Table 1 (2 markers 2.8 km apart, two images at +-2.5 deg)
// with a 4 x 4 grid of objects over 2 km.
ScenarioOptions JointScenario();

struct GeorefCase {
  ImageSet set;
  SimulationReport report;
  GeorefContext context;  // with the true calibration (no covariance)
};
std::unique_ptr<GeorefCase> SimulateGeoref(const ScenarioOptions& options, uint64_t seed,
                                           int run);

// The simulator's true camera as a calibration.
std::vector<CameraCalibrationInput> TrueCalibration(const ImageSet& set,
                                                    const SimulationReport& report);

}  // namespace boresight::testing

#endif  // BORESIGHT_TESTS_GEOREF_GEOREF_TEST_UTIL_H_
