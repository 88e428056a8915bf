// The joint adjustment as a specification of the estimation core: every image of a set,
// the boresight angles of each camera, the control points (with their catalogue priors),
// the object points (free; with a height prior when seen once), per-image star-tracker
// and GPS corrections with their priors and, if asked, the focal length. Check points
// never enter. The solver (adjust.h) and its Cramer-Rao bound build the same spec.
#ifndef BORESIGHT_BA_GEOREF_ADJUST_SPEC_H_
#define BORESIGHT_BA_GEOREF_ADJUST_SPEC_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "ba/calib/interior_selection.h"
#include "ba/estimation/problem_spec.h"
#include "ba/estimation/solve.h"
#include "ba/georef/georef.h"
#include "ba/model/exposure.h"
#include "ba/model/image_set.h"
#include "ba/model/orbit_phase.h"
#include "ba/model/theta_model.h"

namespace boresight {

struct AdjustOptions {
  bool estimate_attitudes = true;  // per-image star-tracker corrections with priors
  bool estimate_positions = true;  // per-image GPS corrections with priors
  bool estimate_points = true;     // control points with their catalogue priors
  // Per camera where camera.csv declares sigma_focal_rel > 0, with that prior: holding a
  // focal length the data call uncertain leaves its error out of the covariance (corner
  // objects ~2x over-confident in tests/georef/adjust_test.cc).
  bool estimate_focal = true;
  // Interior parameters where camera.csv gives a prior sigma (ba/calib/interior_selection.h).
  InteriorSelection estimate_interior;
  // Per camera (empty: none): angles held at 0.
  std::vector<Eigen::Vector3i> held;
  // Height prior for objects seen in one image (and its sd), as in georef.
  HeightSource height;
  // Robust loss on the pixel residuals, and iterative rejection of gross errors
  // (ba/estimation/outlier_rejection.h): a mis-measured object pixel or marker.
  RobustLoss robust = RobustLoss::kNone;
  double robust_scale_px = 3.0;
  double reject_sigma = 0.0;  // 0 = off, else >= 2
  int max_reject_rounds = 10;
  SolverSettings solver;  // 100 iterations; DENSE_SCHUR up to 2000 reduced columns
  // How theta changes over the set's exposures (FLIGHT-DATA.md --theta_model), as in
  // calibrate: every camera's theta block is [theta0; terms].
  ThetaModel theta_model;
  bool IsValid(std::string* why) const;
};

// Where the adjustment starts: objects from their lines of sight with the model
// mounting (theta = 0) or, when seen once or along near-parallel lines, on the height
// source (which then stays as the object's height prior). The boresight error of ~10'
// moves them by ~2 km, well inside Ceres' reach.
struct AdjustmentStart {
  std::vector<Eigen::Vector3d> point_m;                 // per point (control: catalogue)
  std::vector<std::optional<HeightConstraint>> height;  // per point
  std::vector<int> n_images;                            // per point, images that see it
  std::vector<std::vector<int>> observations;           // per point, its observations
  // Per image, with a theta model: days since the set's first exposure and u.
  std::vector<OrbitPhase> phases;
};
bool AdjustmentStartOf(const ImageSet& set, const std::vector<Exposure>& exposures,
                       const HeightSource& height, AdjustmentStart* start,
                       std::string* error);

// Spec indices are the set's. Every block at its starting value (theta 0, corrections
// 0, points at `start`).
ProblemSpec AdjustmentSpec(const ImageSet& set, const std::vector<Exposure>& exposures,
                           const AdjustOptions& options, const AdjustmentStart& start);

}  // namespace boresight

#endif  // BORESIGHT_BA_GEOREF_ADJUST_SPEC_H_
