// The one description of an estimation problem of the measurement model: per camera the
// boresight angles theta, the focal correction df and the interior orientation, per
// image the star-tracker and GPS corrections, per point its ECEF position, each
// constant, free, or free with a Gaussian prior, and the pixel measurements that tie
// them together. Calibration, single-point location, the joint adjustment and every
// Cramer-Rao bound are such specifications, handed to one builder
// (estimation_problem.h). Units: rad, m, px; frames as in
// residuals/collinearity_residual.h (C_EK = Exp(-theta) C_EK*, C_JE = C_JE* Exp(delta)).
#ifndef BORESIGHT_BA_ESTIMATION_PROBLEM_SPEC_H_
#define BORESIGHT_BA_ESTIMATION_PROBLEM_SPEC_H_

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "residuals/collinearity_residual.h"
#include "residuals/observation.h"

namespace boresight {

enum class RobustLoss { kNone, kHuber, kCauchy };
enum class MeasurementModel {
  kCollinearity,  // image residuals in pixels (the production model)
  kDirection,     // the paper's e_J* - e_J (for comparison with the reference solvers)
};

// A height prior h(P) = height_m +- sigma_m (m above WGS 84; sigma > 0).
struct HeightConstraint {
  double height_m = 0.0;
  double sigma_m = 1.0;
};

// A Gaussian prior N(mean, W^-1 W^-T) on a camera's whole theta block, W the
// square-root information (residuals/gaussian_prior_residual.h; zero rows for held
// components): 3 values for a constant theta, 3 (1 + m) for [theta0; terms] of a theta
// model (the rate's rows in rad per day), as a calibration's covariance gives them.
struct ThetaPrior {
  Eigen::VectorXd mean_rad = Eigen::VectorXd::Zero(3);
  Eigen::MatrixXd sqrt_information = Eigen::MatrixXd::Zero(3, 3);
};

struct CameraSpec {
  int source = -1;        // index of the camera in the caller's set (for truth, reports)
  PinholeCamera pinhole;  // focal_m is the focal length df corrects (f = f (1 + df))
  Eigen::Vector3d theta_rad = Eigen::Vector3d::Zero();  // starting value
  bool theta_constant = false;                         // the whole block held
  Eigen::Vector3i held = Eigen::Vector3i::Zero();      // components held at their start
  std::optional<ThetaPrior> theta_prior;               // none: theta free without prior
  double focal_rel = 0.0;                 // starting df
  std::optional<double> focal_sigma_rel;  // prior sd of df (> 0); none: df held
  // Starting interior orientation [dcx_px, dcy_px, k1, k2, k3, p1, p2]
  // (residuals/collinearity_residual.h). Zero: the pinhole camera.
  InteriorVector interior = InteriorVector::Zero();
  // Its prior: a component with interior_sigma > 0 is estimated with the Gaussian prior
  // N(interior_mean, sigma^2) (the camera's catalogue value); 0 holds it at its start.
  InteriorVector interior_mean = InteriorVector::Zero();
  InteriorVector interior_sigma = InteriorVector::Zero();
  bool EstimatesInterior() const { return (interior_sigma.array() > 0.0).any(); }
  // The clock correction dt (s) of the camera's exposure epochs (FLIGHT-DATA.md: true
  // epoch = t_utc + time_offset_s + dt; the images' poses are those at dt = 0). With a
  // prior sd (> 0) dt is estimated through the poses' motion
  // (residuals/clocked_collinearity_residual.h); none: no clock block, the poses as given.
  double clock_s = 0.0;
  std::optional<double> clock_sigma_s;
  // With ProblemSpec::theta_terms: the starting values of those terms (rad; the rate in
  // rad per day), one per term, or empty for zeros. theta_rad is then theta0, and held
  // components and theta_constant apply to every term.
  std::vector<Eigen::Vector3d> theta_terms_rad;
};

struct ImageSpec {
  int source = -1;
  std::string name;   // the image's id, for messages
  MeasuredPose pose;  // the measured values the corrections apply to
  Eigen::Vector3d attitude_rad = Eigen::Vector3d::Zero();  // starting delta
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();    // starting dR
  std::optional<Eigen::Vector3d> attitude_sigma_rad;  // prior sd per E axis; none: held
  std::optional<double> position_sigma_m;             // prior sd per axis; none: held
  // The exposure's basis of ProblemSpec::theta_terms (ThetaModel::Basis): its cameras see
  // theta0 + sum_j theta_basis[j] term_j. Empty when the problem has no terms.
  std::vector<double> theta_basis;
};

struct PointSpec {
  int source = -1;
  std::string name;  // the point's id, for messages
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // starting value, ECEF
  enum class Kind {
    kConstant,  // known (a marker taken as exact)
    kFree,      // unknown, no prior (an object)
    kPrior,     // unknown with the catalogue prior below (a marker with ENU sigmas)
  };
  Kind kind = Kind::kConstant;
  Eigen::Vector3d prior_mean_m = Eigen::Vector3d::Zero();  // kPrior: catalogue, ECEF
  double prior_lat_rad = 0.0, prior_lon_rad = 0.0;         // kPrior: its ENU frame
  Eigen::Vector3d prior_sigma_enu_m = Eigen::Vector3d::Ones();
  std::optional<HeightConstraint> height;  // kFree: a height prior (single image)
};

struct MeasurementSpec {
  int camera = -1, image = -1, point = -1;  // indices into the spec's vectors
  PixelObservation pixel;
  int observation = -1;             // index into the caller's observations (reports)
  double direction_sigma_rad = 0.0;  // MeasurementModel::kDirection only (> 0)
  bool excluded = false;            // left out of the problem (rejected as an outlier)
};

// A joint Gaussian prior N(0, covariance) on the stacked attitude corrections
// [delta_images[0]; delta_images[1]; ...] (rad): star-tracker errors correlated between
// exposures (residuals/joint_attitude_prior_residual.h). Its images have no
// attitude_sigma_rad of their own. The builder keeps the rows and columns of the images
// the problem uses (a Gaussian's marginal) and raises eigenvalues below floor_variance.
struct AttitudeGroupPrior {
  std::vector<int> images;     // indices into ProblemSpec::images
  Eigen::MatrixXd covariance;  // 3n x 3n, rad^2
  double floor_variance = 0.0;  // > 0
};

struct ProblemSpec {
  MeasurementModel model = MeasurementModel::kCollinearity;
  std::vector<CameraSpec> cameras;
  std::vector<ImageSpec> images;
  std::vector<AttitudeGroupPrior> attitude_groups;
  std::vector<PointSpec> points;
  std::vector<MeasurementSpec> measurements;
  RobustLoss robust = RobustLoss::kNone;  // on the measurements only, never the priors
  double robust_scale_px = 3.0;           // Huber/Cauchy scale in pixels (> 0)
  // A boresight that changes over time (ba/model/theta_model.h): the names of the terms
  // after theta0 that every camera estimates, each a 3-vector (residuals/
  // theta_model_residual.h). Empty: theta constant, the problem as before the terms.
  std::vector<std::string> theta_terms;

  // False with *why naming the first inconsistent entry (index out of range,
  // a sigma that is not > 0, every angle of a camera held, a clock estimated with the
  // direction model, a theta basis of the wrong size, a theta prior not as wide as the
  // theta block).
  bool IsValid(std::string* why) const;
};

const char* RobustLossName(RobustLoss loss);  // "none", "huber", "cauchy"
// "none|huber|cauchy" -> loss. False if unknown.
bool ParseRobustLoss(const std::string& text, RobustLoss* loss);

}  // namespace boresight

#endif  // BORESIGHT_BA_ESTIMATION_PROBLEM_SPEC_H_
