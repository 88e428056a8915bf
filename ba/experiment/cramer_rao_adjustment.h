// The Cramer-Rao bound of the joint adjustment: the inverse Fisher information of the
// very spec RunAdjustment solves (ba/georef/adjust_spec.h: every image's collinearity
// residuals, the per-image star-tracker and GPS priors, the markers' catalogue priors,
// the focal prior, the height prior of each object seen once), with every block at its
// TRUE value, marginalised by the same Schur-complement covariance. So the adjustment's
// bound is not a second model: it is the adjustment's own covariance at the truth.
// Measurement model: every whitened residual N(0, 1) (pixel rounding as a Gaussian of
// variance p^2/12, the set's sigma_px); robust losses are ignored.
#ifndef BORESIGHT_BA_EXPERIMENT_CRAMER_RAO_ADJUSTMENT_H_
#define BORESIGHT_BA_EXPERIMENT_CRAMER_RAO_ADJUSTMENT_H_

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ba/georef/adjust_spec.h"
#include "ba/model/image_set.h"
#include "ba/experiment/cramer_rao_objects.h"

namespace boresight {

struct AdjustmentBound {
  std::vector<CameraBound> cameras;  // cameras with observations, in camera order
  // Per point of the set: the bound on its ECEF covariance (m^2) for the points the
  // adjustment estimates (objects, markers with a catalogue prior); none otherwise.
  std::vector<std::optional<Eigen::Matrix3d>> point_covariance_m2;
};

// `truth` in the adjustment's terms (GeorefTruthOfSimulation of the model calibration:
// per camera theta and the true focal length, per image the true corrections, per point
// the true ECEF position). Objects seen once get their height prior at the true height
// with the height source's sd. False with *error when the information is singular.
bool CramerRaoAdjustment(const ImageSet& set, const AdjustOptions& options,
                         const GeorefTruth& truth, AdjustmentBound* bound,
                         std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_EXPERIMENT_CRAMER_RAO_ADJUSTMENT_H_
