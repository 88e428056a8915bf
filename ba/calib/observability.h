// Can the image set determine each boresight angle? Before solving, the information
// matrix of theta (sum of J_theta^T J_theta of the whitened collinearity residuals at
// the initial estimate, i.e. with the nuisance quantities known) is decomposed; an angle
// whose conditional sd is beyond the limit, or that dominates an eigenvector of a
// near-zero eigenvalue, is named, with the figure that shows it.
#ifndef BORESIGHT_BA_CALIB_OBSERVABILITY_H_
#define BORESIGHT_BA_CALIB_OBSERVABILITY_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "ba/calib/sightings.h"

namespace boresight {

struct ObservabilityOptions {
  // An information matrix with eigenvalue ratio (max/min) above this is degenerate.
  double max_condition = 1e10;
  // An angle whose sd (from the information alone) exceeds this is unobservable (rad);
  // default 1 deg: far beyond any boresight error worth calibrating.
  double max_sd_rad = 1.745329251994330e-2;
};

struct CameraObservability {
  int camera = -1;
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();  // rad^-2
  Eigen::Vector3d sd_rad = Eigen::Vector3d::Zero();        // conditional sds (inf if singular)
  double condition = 0.0;                                  // eigenvalue ratio max/min
  Eigen::Vector3i unobservable = Eigen::Vector3i::Zero();  // angles the data cannot fix
  int sightings = 0;
  int markers = 0;
  int images = 0;
  std::vector<std::string> diagnostics;  // one line each, naming the angle and the figure
};

std::vector<CameraObservability> AnalyseObservability(const CalibrationData& data,
                                                      const ObservabilityOptions& options);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_OBSERVABILITY_H_
