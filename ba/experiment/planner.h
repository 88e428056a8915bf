// Planning a campaign without Monte Carlo: the Cramer-Rao bound of a scenario, the Fisher
// information of the estimator's own residuals and priors at the scenario's truth.
// - A calibration scenario: the bound of the boresight angles (cramer_rao.h).
// - A geo-referencing scenario (objects): the bound of each object's position
//   (cramer_rao_objects.h), theta and the focal length entering with the covariance of
//   the bound of the calibration before it, as georef applies a calibration.
// The truth includes the random pointing error and true angles, so bounds are averaged
// (as variances) over draws k = 0..draws-1, each with the streams (seed, k); the
// calibration and the geo-referencing sets of draw k share the camera as run k of the
// experiment does (calibration_before.h). No estimate is computed.
#ifndef BORESIGHT_BA_EXPERIMENT_PLANNER_H_
#define BORESIGHT_BA_EXPERIMENT_PLANNER_H_

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ba/calib/ceres_calibration.h"
#include "ba/experiment/cramer_rao_objects.h"
#include "ba/georef/georef.h"
#include "ba/model/image_set.h"
#include "ba/sim/campaign.h"
#include "ba/sim/scenario.h"

namespace boresight {

// Geo-referencing: what theta and the focal length are known with.
enum class PlanTheta {
  kCalibration,  // unknown, with the covariance of the calibration's bound
  kKnown,        // exact
};
enum class PlanFocal {
  kCalibration,  // the sd of the calibration's bound (exact when it does not estimate it)
  kPrior,        // the camera's sigma_focal_rel (a calibration that does not estimate it)
  kKnown,        // exact
};

struct PlanOptions {
  int draws = 20;     // geometries the bound is averaged over (>= 1)
  uint64_t seed = 1;  // draw k uses the streams (seed, k)
  // The nuisance (attitude, GPS, markers, focal) unknown with its prior, as Ceres
  // estimates it; false: known exactly.
  bool nuisance = true;
  PlanTheta theta = PlanTheta::kCalibration;
  PlanFocal focal = PlanFocal::kCalibration;
  // Objects seen in one image: sd of the height prior at their true height, m (> 0).
  double height_sigma_m = 1.0;
  // The calibration before a geo-referencing scenario: its own scenario (a row's), or,
  // when empty, the geo-referencing set itself (which then needs markers).
  std::optional<ScenarioOptions> calibration;

  bool NeedsCalibration() const {
    return theta == PlanTheta::kCalibration || focal == PlanFocal::kCalibration;
  }
  // False for a geo-referencing `scenario` whose bound needs a calibration that neither
  // `calibration` nor the scenario's own markers give.
  bool HasCalibrationFor(const ScenarioOptions& scenario) const;
  bool IsValid(std::string* why) const;
};

// A scenario with objects to locate (an object grid) is planned as geo-referencing.
bool IsGeorefScenario(const ScenarioOptions& scenario);

// The calibration problem the bound is of: Ceres' spec, its nuisance switches all on or
// all off with options.nuisance.
CeresCalibrationOptions PlanCalibrationModel(const PlanOptions& options);

// The georef options the experiment uses for `set` (series.h): the intersection for two
// or more images, the ellipsoid with a height prior of options.height_sigma_m for one;
// the calibration's theta and focal covariance propagated.
GeorefOptions PlanGeorefOptions(const ImageSet& set, const PlanOptions& options);

// ---- Calibration scenarios: the bound of theta. ----

struct ThetaBound {
  Eigen::Vector3d sd_rad = Eigen::Vector3d::Zero();  // camera 0, sqrt(mean variance)
  int images = 0, sightings = 0;                     // of the last draw
  // A camera with interior priors (camera.csv sigmas): the bound of [cx, cy, k1, k2, k3,
  // p1, p2] (px, unitless; sqrt of the mean variance; 0 for a parameter held).
  bool has_interior = false;
  Eigen::Matrix<double, 7, 1> interior_sd = Eigen::Matrix<double, 7, 1>::Zero();
};

// False with *error ("draw k: ...") when a draw cannot be simulated or its information
// is singular (an unobservable layout).
bool BoundTheta(const ScenarioOptions& scenario, const PlanOptions& options,
                ThetaBound* bound, std::string* error);

// ---- Campaigns with a time-varying boresight: the bound of each term. ----
struct ThetaModelBound {
  std::vector<std::string> terms;  // "theta0", then the model's
  // Per component of [theta0; terms] (rad, the rate rad per day), sqrt(mean variance);
  // 0 for a held one.
  Eigen::VectorXd sd;
  int images = 0, sightings = 0;  // of the last draw
};
// The bound of `model`'s terms on the campaign `campaign` of `scenario` (its true model
// and terms as simulated; a term the truth lacks is taken as zero, where the bound is
// evaluated). False with *error ("draw k: ...") when a draw cannot be simulated, the
// model needs what the set lacks, or the information is singular.
bool BoundThetaModel(const ScenarioOptions& scenario, const CampaignOptions& campaign,
                     const ThetaModel& model, const PlanOptions& options,
                     ThetaModelBound* bound, std::string* error);

// ---- Geo-referencing scenarios: the bound of each object. ----

// The calibration georef applies in a plan, per camera of `set`: the true angles (their
// value does not enter the information), the model focal length, and the covariances
// options.theta and options.focal ask for, from `cameras` (the calibration's bound).
std::vector<CameraCalibrationInput> PlannedCalibrationInputs(
    const ImageSet& set, const Eigen::Vector3d& theta_true_rad,
    const std::vector<CameraBound>& cameras, const PlanOptions& options);

struct PlannedObject {
  std::string id;
  std::string method;  // "multi", "single", or "" (never bounded: not seen, or seen once)
  int n_images = 0;    // in the first draw that bounded it
  int draws = 0;       // draws that bounded it
  Eigen::Vector3d sd_xyz_m = Eigen::Vector3d::Constant(NAN);  // ECEF X, Y, Z
  Eigen::Vector3d sd_enu_m = Eigen::Vector3d::Constant(NAN);  // east, north, up
};

// The bound of a geo-referencing scenario's objects; sd = sqrt(mean variance over the
// draws that bounded the object).
struct ObjectsBound {
  int images = 0;
  std::optional<Eigen::Vector3d> theta_sd_rad;  // the calibration prior (none: known)
  std::optional<double> focal_sd_rel;           // its focal sd (none: known)
  std::vector<PlannedObject> objects;           // in set order

  // Smallest and largest sd over the bounded objects, per axis (NaN when none).
  Eigen::Vector3d XyzMin() const;
  Eigen::Vector3d XyzMax() const;
  Eigen::Vector3d EnuMin() const;
  Eigen::Vector3d EnuMax() const;
  int Bounded() const;  // objects with draws > 0
};

// False with *error (bad data: a draw that cannot be simulated, a calibration of another
// camera, singular information).
bool BoundObjects(const ScenarioOptions& scenario, const PlanOptions& options,
                  ObjectsBound* bound, std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_EXPERIMENT_PLANNER_H_
