// The Cramer-Rao bound of geo-referenced object positions: for each object, the inverse
// Fisher information of the very problem georef solves for it (ba/georef/locate.h:
// collinearity residuals of its observations, each image's star-tracker and GPS priors,
// the height prior of a single-image object, theta and the focal length with the
// calibration's covariance), evaluated with every block at its TRUE value and the point's
// block marginalised over the rest. Measurement model: every whitened residual N(0, 1)
// (pixel rounding as a Gaussian of variance p^2/12, the set's sigma_px). Each object is
// bounded in its own problem, as georef locates it; a bias (an object off the height the
// method assumes) is not a variance and is not in the bound.
#ifndef BORESIGHT_BA_EXPERIMENT_CRAMER_RAO_OBJECTS_H_
#define BORESIGHT_BA_EXPERIMENT_CRAMER_RAO_OBJECTS_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "ba/calib/ceres_calibration.h"
#include "ba/calib/sightings.h"
#include "ba/experiment/cramer_rao.h"
#include "ba/georef/georef.h"
#include "ba/sim/simulator.h"

namespace boresight {

// The calibration's bound per camera (in camera order, cameras with control sightings):
// theta's covariance (rad^2, as CramerRaoTheta) and, when the model estimates the focal
// length, the sd of its relative correction df (f = f_model (1 + df)), both marginals of
// the calibration problem at the truth. False with *error when the information is
// singular.
struct CameraBound {
  int camera = -1;
  Eigen::Matrix3d theta_covariance_rad2 = Eigen::Matrix3d::Zero();
  std::optional<double> sd_focal_rel;
};
bool CramerRaoCameras(const CalibrationData& data, const CeresCalibrationOptions& model,
                      const CalibrationTruth& truth, std::vector<CameraBound>* bounds,
                      std::string* error);

// True values of a geo-referencing set in the locate problem's terms (one per camera,
// image and point of the set).
struct GeorefTruth {
  std::vector<Eigen::Vector3d> theta_rad;     // per camera
  std::vector<double> focal_m;                // per camera, the true focal length
  std::vector<Eigen::Vector3d> attitude_rad;  // per image, delta: C_JE = C_JE* Exp(delta)
  std::vector<Eigen::Vector3d> position_m;    // per image, dR = O_true - R*
  std::vector<Eigen::Vector3d> point_m;       // per point, true ECEF
};
// From the measured exposures of `context` (so the corrected pose is the true one).
GeorefTruth GeorefTruthOfSimulation(const GeorefContext& context, const SimTruth& truth);

struct ObjectBound {
  int point = -1;      // index into the set
  std::string method;  // "multi", "single", or "" (not located: `note` says why)
  std::string note;
  int n_images = 0;
  double convergence_rad = 0.0;
  Eigen::Matrix3d covariance_m2 = Eigen::Matrix3d::Zero();      // ECEF
  Eigen::Matrix3d covariance_enu_m2 = Eigen::Matrix3d::Zero();  // at the true position
};

// Per object point of the set (set order): the bound, for the method georef would use
// with `options` (method, min_convergence, height source sd; options.locate's switches
// say which nuisance is unknown with its prior and whether the calibration's theta and
// focal covariance of context.calibration enter). Single-image objects get a height
// prior of the source's sd at their true height (kPoints: sigma_u_m when given; a
// terrain's values are not read). False with *error when a point's information is
// singular or the options are invalid.
bool CramerRaoObjects(const GeorefContext& context, const GeorefOptions& options,
                      const GeorefTruth& truth, std::vector<ObjectBound>* bounds,
                      std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_EXPERIMENT_CRAMER_RAO_OBJECTS_H_
