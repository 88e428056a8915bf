// Can the images tell the camera's clock offset? A clock error dt moves every exposure
// along the orbit by v dt and turns the attitude by rate dt, so what separates it from
// the boresight angles and from the GPS's own along-track error is the motion during
// the shots: pitch-rate manoeuvres and exposures seen from different directions. Before
// solving, per camera whose clock is estimated, the joint information of [theta | dt |
// the along-track GPS correction of each of its images] from the clocked collinearity
// residuals (at the model; attitudes, markers and the GPS's other axes taken as known:
// an upper bound of what the full problem has) plus the GPS and clock priors is inverted.
// It gives dt's sd from the data alone (no clock prior), its correlation with each angle
// and with the GPS along-track corrections; a dt the data tell less well than its prior
// does is named unobservable, with those figures.
#ifndef BORESIGHT_BA_CALIB_CLOCK_OBSERVABILITY_H_
#define BORESIGHT_BA_CALIB_CLOCK_OBSERVABILITY_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "ba/calib/sightings.h"

namespace boresight {

struct CameraClockObservability {
  int camera = -1;
  double prior_sd_s = 0.0;  // camera.csv's sigma_time_offset_s
  double sd_s = 0.0;        // with the data and the prior
  double sd_data_s = 0.0;   // from the data alone (inf: the data cannot tell it)
  // Correlation of dt with t1, t2, t3 (NaN for a held angle), with the prior.
  Eigen::Vector3d correlation_theta = Eigen::Vector3d::Constant(0.0);
  // The largest |correlation| of dt with an image's along-track GPS correction, signed,
  // and that image (-1 when the positions are not estimated).
  double correlation_along = 0.0;
  int along_image = -1;
  bool unobservable = false;
  std::string summary;     // one line: the figures above
  std::string diagnostic;  // when unobservable: why, with the figures
};

// For every camera with control sightings whose clock is estimated (camera.csv's
// sigma_time_offset_s > 0); `held` angles (per camera, may be empty) leave the problem,
// and with estimate_positions false the GPS positions are taken as known.
std::vector<CameraClockObservability> AnalyseClockObservability(
    const CalibrationData& data, const std::vector<Eigen::Vector3i>& held,
    bool estimate_positions);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_CLOCK_OBSERVABILITY_H_
