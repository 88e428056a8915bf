// The star tracker's error as the streams describe it (FLIGHT-DATA.md "Telemetry
// streams", attitude_noise.csv): exposures between the same samples share their white
// noise through the interpolation weights, and the Gauss-Markov part is correlated as
// exp(-|t_a - t_b| / tau). Chosen: one joint prior over the per-exposure corrections
// delta (not corrections per sample with a process prior), because the estimation core
// keeps one attitude block per image, every solver, report and bound reads them, and the
// joint covariance is exact for both parts; its cost is a dense 3n x 3n prior over the
// images the problem uses, which the reduced camera system absorbs (docs/telemetry.md).
#ifndef BORESIGHT_BA_CALIB_STAR_TRACKER_CORRELATION_H_
#define BORESIGHT_BA_CALIB_STAR_TRACKER_CORRELATION_H_

#include <vector>

#include <Eigen/Core>

#include "ba/estimation/problem_spec.h"
#include "ba/model/exposure.h"
#include "ba/model/image_set.h"

namespace boresight {

// The covariance (rad^2, 3n x 3n) of the attitude errors of exposures `images` (set
// indices) of a telemetry set: sum over shared samples of W_a,k S_k W_b,k^T (S_k the
// sample's white variances) plus diag(gm_sigma^2) exp(-|t_a - t_b| / tau). Its diagonal
// blocks' diagonals are the exposures' sigma_st_rad squared.
Eigen::MatrixXd StarTrackerCovariance(const ImageSet& set,
                                      const std::vector<Exposure>& exposures,
                                      const std::vector<int>& images);

// For a telemetry set, the images of `spec` with an attitude prior (ImageSpec::source the
// set index) lose their independent priors to one AttitudeGroupPrior with that
// covariance; a set without streams is left as it is (its images.csv sigmas are
// per-exposure and independent by DATASET.md).
void CorrelateStarTrackerErrors(const ImageSet& set, const std::vector<Exposure>& exposures,
                                ProblemSpec* spec);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_STAR_TRACKER_CORRELATION_H_
