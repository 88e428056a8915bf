// The Ceres refinement of one point, a specification of the estimation core:
// collinearity residuals of its observations with
// the boresight angles held at the calibration (or, when the calibration gives their
// covariance, a block with that Gaussian prior, marginalised), the calibrated focal
// length (likewise), each image's star-tracker and GPS corrections with their priors,
// and optionally a HeightResidual (the single-image surface). The point's covariance is
// the marginal of the same problem (ba/estimation/covariance.h), so it carries every prior.
#ifndef BORESIGHT_BA_GEOREF_LOCATE_H_
#define BORESIGHT_BA_GEOREF_LOCATE_H_

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "ba/calib/calibration_result.h"
#include "ba/estimation/problem_spec.h"
#include "ba/estimation/solve.h"
#include "ba/georef/line_of_sight.h"
#include "ba/model/exposure.h"
#include "ba/model/image_set.h"

namespace boresight {

// What every locator needs: the set, its exposures and the calibration per camera.
struct GeorefContext {
  const ImageSet* set = nullptr;
  std::vector<Exposure> exposures;                  // per image
  std::vector<CameraCalibrationInput> calibration;  // per camera (theta models resolved)
  std::vector<std::string> warnings;  // a theta model carried beyond its data
};

struct LocateOptions {
  bool estimate_attitudes = true;  // per-image star-tracker correction with its prior
  bool estimate_positions = true;  // per-image GPS correction with its prior
  bool propagate_theta = true;     // theta as a block with the calibration's covariance
  bool propagate_focal = true;     // focal as a block with the calibration's sd
  // Levenberg-Marquardt: 50 iterations; a large initial trust region, so that from a
  // start 100 km off the first steps are Gauss-Newton steps and not crawls; DENSE_QR.
  SolverSettings solver = LocateSolverSettings();
  bool compute_covariance = true;
  // false: no solve, only the covariance at the initial position (closed form, fuzzy).
  bool solve = true;
  bool IsValid(std::string* why) const { return solver.IsValid(why); }

  static SolverSettings LocateSolverSettings() {
    SolverSettings s;
    s.max_iterations = 50;
    s.function_tolerance = 1e-12;
    s.parameter_tolerance = 1e-12;
    s.gradient_tolerance = 1e-14;
    s.initial_trust_region_radius = 1e12;
    // One point's problem (its images' corrections, theta, focal) is small: QR of the
    // whole, the most accurate factorisation, as long as it stays small.
    s.dense_qr_max_columns = 200;
    return s;
  }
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

// The specification of one point's location (see LocatePoint), every block at its
// starting value (theta at the calibration, corrections 0, the point at initial_m). Its
// cameras and images are those of `observations`, in index order (`source` is the set's
// index); the point is the spec's point 0. The Cramer-Rao bound of an object
// (ba/experiment/cramer_rao_objects.h) sets the starting values to the truth and asks the
// point's marginal covariance of this same specification.
ProblemSpec LocateSpec(const GeorefContext& context, const std::vector<int>& observations,
                       const std::optional<HeightConstraint>& height,
                       const Eigen::Vector3d& initial_m, const LocateOptions& options);

// Locates one point from `observations` (indices into the set), starting at initial_m
// (which must be in front of every camera). False with *error when the start is not in
// front of a camera or the solver fails.
bool LocatePoint(const GeorefContext& context, const std::vector<int>& observations,
                 const std::optional<HeightConstraint>& height,
                 const Eigen::Vector3d& initial_m, const LocateOptions& options,
                 PointSolution* solution, std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_GEOREF_LOCATE_H_
