// The Ceres refinement of one point: collinearity residuals of its observations with
// the boresight angles held at the calibration (or, when the calibration gives their
// covariance, a block with that Gaussian prior, marginalised), the calibrated focal
// length (likewise), each image's star-tracker and GPS corrections with their priors,
// and optionally a HeightResidual (the single-image surface). The point's covariance is
// the marginal of the same problem (ba/calib/covariance.h), so it carries every prior.
#ifndef BORESIGHT_BA_GEOREF_LOCATE_H_
#define BORESIGHT_BA_GEOREF_LOCATE_H_

#include <ceres/problem.h>
#include <Eigen/Core>

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ba/calib/calibration_result.h"
#include "ba/georef/line_of_sight.h"
#include "ba/model/exposure.h"
#include "ba/model/image_set.h"

namespace boresight {

// What every locator needs: the set, its exposures and the calibration per camera.
struct GeorefContext {
  const ImageSet* set = nullptr;
  std::vector<Exposure> exposures;                  // per image
  std::vector<CameraCalibrationInput> calibration;  // per camera
};

// A height prior h(P) = height_m +- sigma_m (m; sigma > 0).
struct HeightConstraint {
  double height_m = 0.0;
  double sigma_m = 1.0;
};

struct LocateOptions {
  bool estimate_attitudes = true;  // per-image star-tracker correction with its prior
  bool estimate_positions = true;  // per-image GPS correction with its prior
  bool propagate_theta = true;     // theta as a block with the calibration's covariance
  bool propagate_focal = true;     // focal as a block with the calibration's sd
  int max_iterations = 50;         // Levenberg-Marquardt, >= 1
  // Initial trust region: large, so that from a start 100 km off the first steps are
  // Gauss-Newton steps and not crawls.
  double initial_trust_region_radius = 1e12;
  bool compute_covariance = true;
  // false: no solve, only the covariance at the initial position (closed form, fuzzy).
  bool solve = true;
  bool IsValid(std::string* why) const;
};

struct PointSolution {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  std::optional<Eigen::Matrix3d> covariance_m2;
  int iterations = 0;
  bool converged = false;
  double final_cost = 0.0;
  bool theta_propagated = false;  // a theta prior was in the problem
  bool focal_propagated = false;
  std::vector<ObservationResidual> residuals;  // per observation used, at the solution
  std::string covariance_warning;              // why there is no covariance
};

// The problem LocatePoint solves, built but not solved, every block at its starting value
// (theta at the calibration, corrections 0, the point at initial_m). The Cramer-Rao bound
// of an object (ba/stats/cramer_rao_objects.h) sets the blocks to the truth and takes the
// point's marginal covariance of this same problem. Not copyable: the problem holds the
// blocks' addresses (std::map nodes and `point` never move).
struct LocateProblem {
  LocateProblem() = default;
  LocateProblem(const LocateProblem&) = delete;
  LocateProblem& operator=(const LocateProblem&) = delete;

  // Keyed by camera index: theta (rad) and df, the relative correction of the
  // calibrated focal length (f = f_cal (1 + df)).
  std::map<int, std::array<double, 3>> theta;
  std::map<int, double> focal;
  // Keyed by image index: delta (rad, C_JE = C_JE* Exp(delta)), dR (m, O = R* + dR).
  std::map<int, std::array<double, 3>> attitude, position;
  std::array<double, 3> point = {0, 0, 0};  // ECEF, m
  std::unique_ptr<ceres::Problem> problem;
  bool theta_propagated = false;  // a theta prior is in the problem (else theta constant)
  bool focal_propagated = false;
};

// Builds the problem of one point (see LocatePoint). False with *error when the options
// are invalid or initial_m is not in front of a camera.
bool BuildLocateProblem(const GeorefContext& context,
                        const std::vector<int>& observations,
                        const std::optional<HeightConstraint>& height,
                        const Eigen::Vector3d& initial_m, const LocateOptions& options,
                        LocateProblem* out, std::string* error);

// Locates one point from `observations` (indices into the set), starting at initial_m
// (which must be in front of every camera). False with *error when the start is not in
// front of a camera or the solver fails.
bool LocatePoint(const GeorefContext& context, const std::vector<int>& observations,
                 const std::optional<HeightConstraint>& height,
                 const Eigen::Vector3d& initial_m, const LocateOptions& options,
                 PointSolution* solution, std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_GEOREF_LOCATE_H_
