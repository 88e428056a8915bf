// Whether the data can tell a time-varying boresight's terms apart (ba/model/
// theta_model.h), before solving: per camera the information of [theta0; terms] from the
// collinearity residuals alone (nuisance known, an upper bound as for the angles,
// ba/calib/observability.h), each exposure's d r / d theta times its basis. A term is
// undetermined when the data leave a direction of the Jacobi-scaled information empty
// (all passes at one argument of latitude, one day of data: the term is then a copy of
// theta0 or of another term); it is named by the largest component of that direction,
// with the spread of days and of u that shows why. A term whose effect over the
// campaign (its sd; the rate's times the days spanned) exceeds max_sd_rad from the data
// alone is undetermined too, as an angle is (ObservabilityOptions::max_sd_rad). A rate
// needs sightings spanning kMinDriftDays: within a day it cannot be told from the
// orbit-periodic terms (15 orbits a day) or from a pass's own geometry.
#ifndef BORESIGHT_BA_CALIB_THETA_MODEL_OBSERVABILITY_H_
#define BORESIGHT_BA_CALIB_THETA_MODEL_OBSERVABILITY_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "ba/calib/sightings.h"
#include "ba/model/theta_model.h"

namespace boresight {

constexpr double kMinDriftDays = 1.0;

struct ThetaModelObservability {
  int camera = -1;
  Eigen::MatrixXd information;  // of [theta0; terms] (3 (1 + m)), rad^-2 (rate: per day)
  Eigen::VectorXd sd;  // conditional sds, rad (rate rad/day); inf if undetermined
  double scaled_condition = 0.0;
  double days_span = 0.0;                   // of the camera's sighting images
  double u_min_rad = 0.0, u_max_rad = 0.0;  // the same, argument of latitude
  int distinct_u = 0;                       // u values more than 1 deg apart
  std::string diagnostic;                   // empty when every term is determined
};

// Per camera with sightings (held angles skipped in every term). Requires the model to
// apply (ThetaModelApplies). max_condition, max_sd_rad: as ObservabilityOptions'.
std::vector<ThetaModelObservability> AnalyseThetaModelObservability(
    const CalibrationData& data, const ThetaModel& model,
    const std::vector<Eigen::Vector3i>& held, double max_condition, double max_sd_rad);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_THETA_MODEL_OBSERVABILITY_H_
