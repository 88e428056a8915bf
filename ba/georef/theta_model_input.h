// A calibrated boresight that changes over time (FLIGHT-DATA.md "Boresight that changes
// over time"), as geo-referencing applies it: the model, its terms, the covariance of
// [theta0; terms] and the epoch t0 its days count from, all from the calibration; then,
// for the set being located, each image's basis and theta. The calibration's t0 is
// kept, so a set taken weeks later gets theta0 + rate x (its epoch - t0), the drift
// carried forward, and its sd grows with the rate's.
#ifndef BORESIGHT_BA_GEOREF_THETA_MODEL_INPUT_H_
#define BORESIGHT_BA_GEOREF_THETA_MODEL_INPUT_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "ba/geometry/utc_time.h"
#include "ba/model/exposure.h"
#include "ba/model/image_set.h"
#include "ba/model/theta_model.h"

namespace boresight {

struct ThetaModelInput {
  ThetaModel model;
  std::vector<Eigen::Vector3d> terms_rad;          // after theta0 (rate rad per day)
  std::optional<Eigen::MatrixXd> covariance_rad2;  // of [theta0; terms], 3 (1 + m)
  UtcTime t0;  // where the model's days start (the calibration's first exposure)
  double span_days = 0.0;  // the calibration's exposures cover [t0, t0 + span_days]
  // Per image of the set being located (ResolveThetaModels): the basis of the terms
  // (ThetaModel::Basis) and theta there; empty for another camera's images.
  std::vector<std::vector<double>> image_basis;
  std::vector<Eigen::Vector3d> image_theta_rad;
};

struct CameraCalibrationInput;

// Fills image_basis and image_theta_rad of every camera with a model, for `set`'s
// images (exposures as ComputeExposures gives them). False with *error naming the image
// when an orbital model meets an image without an argument of latitude, or when the
// cameras' models differ or only some cameras have one (the core estimates one list of
// terms). An image outside the
// calibration's span (by more than a day) gets a line in *warnings: its theta is the
// model carried beyond its data.
bool ResolveThetaModels(const ImageSet& set, const std::vector<Exposure>& exposures,
                        std::vector<CameraCalibrationInput>* calibration,
                        std::vector<std::string>* warnings, std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_GEOREF_THETA_MODEL_INPUT_H_
