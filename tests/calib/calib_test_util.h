// Shared set-up of the calibration tests: simulated image sets of the paper's scenarios
// with chosen error sources, and the error of a solver's theta against the truth.
#ifndef BORESIGHT_TESTS_CALIB_CALIB_TEST_UTIL_H_
#define BORESIGHT_TESTS_CALIB_CALIB_TEST_UTIL_H_

#include <memory>

#include "ba/calib/calibration_result.h"
#include "ba/calib/sightings.h"
#include "ba/sim/scenario.h"
#include "ba/sim/simulator.h"

namespace boresight::testing {

// Table 1 (2 images at +-2.5 deg, 2 markers 2.8 km apart) or Table 2 (12 images from
// +25 to -25 deg) with every error source as in the paper.
ScenarioOptions Table1();
ScenarioOptions Table2();
// The same with every error source off except the initial boresight angles.
ScenarioOptions NoiseFree(ScenarioOptions options);

// A simulated set with its calibration data (the data points into the set).
struct SimulatedCase {
  ImageSet set;
  SimulationReport report;
  CalibrationData data;
};
std::unique_ptr<SimulatedCase> Simulated(const ScenarioOptions& options, uint64_t seed,
                                         int run);

// theta_estimated - theta_true of camera 0, arcsec.
Eigen::Vector3d ErrorArcsec(const CalibrationResult& result, const SimulatedCase& c);

}  // namespace boresight::testing

#endif  // BORESIGHT_TESTS_CALIB_CALIB_TEST_UTIL_H_
