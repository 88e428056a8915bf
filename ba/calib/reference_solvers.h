// The paper's solvers of equation (1), kept as reference solvers: `linear` (one
// least-squares step from theta = 0, the paper's N_L = 1) and `iterated` (re-linearised
// and solved N_L times). Each camera is solved on its own sightings; equations are
// weighted by 1/DirectionSigma^2 (equal weights for a homogeneous set, as in the paper).
#ifndef BORESIGHT_BA_CALIB_REFERENCE_SOLVERS_H_
#define BORESIGHT_BA_CALIB_REFERENCE_SOLVERS_H_

#include <string>
#include <vector>

#include "ba/calib/calibration_result.h"
#include "ba/calib/sightings.h"

namespace boresight {

struct IteratedOptions {
  // Number of linearise-and-solve steps, the paper's N_L (>= 1; 1 = the linear solver).
  int iterations = 12;
  // Per camera (empty = none held): angles (t1, t2, t3) held at zero, set by the
  // observability check or by the user.
  std::vector<Eigen::Vector3i> held;
  // Record theta after every step.
  bool trace = false;

  bool IsValid(std::string* why) const;
};

// One Gauss-Newton step per iteration on equation (1). Solver name "iterated", or
// "linear" when options.iterations == 1.
bool SolveIterated(const CalibrationData& data, const IteratedOptions& options,
                   CalibrationResult* result, std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_REFERENCE_SOLVERS_H_
