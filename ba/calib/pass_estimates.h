// The campaign seen pass by pass: the images grouped into passes (a new pass where two
// exposures in time order are more than kPassGapS apart), and each pass calibrated on
// its own with a constant theta (the ceres solver, the same nuisance and priors, the
// other passes' sightings left out). Beside a time-varying model these show what each
// pass alone says: the points the model's curve must go through.
#ifndef BORESIGHT_BA_CALIB_PASS_ESTIMATES_H_
#define BORESIGHT_BA_CALIB_PASS_ESTIMATES_H_

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "ba/calib/ceres_calibration.h"
#include "ba/calib/sightings.h"

namespace boresight {

constexpr double kPassGapS = 600.0;

struct PassEstimate {
  std::vector<int> images;  // set indices, in time order
  double days = 0.0;        // mean over the pass's images
  bool has_u = false;
  double u_rad = 0.0;  // circular mean over the pass's images, [0, 2 pi)
  bool ok = false;     // solved (a pass without markers, or failing, is not)
  Eigen::Vector3d theta_rad = Eigen::Vector3d::Zero();
  std::optional<Eigen::Matrix3d> covariance_rad2;
};

// The passes of camera `camera`'s images, each solved with `options` (theta model
// constant). A pass that cannot be solved is kept with ok = false.
std::vector<PassEstimate> EstimatePerPass(const CalibrationData& data,
                                          const CeresCalibrationOptions& options,
                                          int camera);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_PASS_ESTIMATES_H_
