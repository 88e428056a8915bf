// Geo-referencing of an image set after calibration: every `object` and `check` point
// is located in its own problem (so a check point never influences anything else),
// from two or more images by the intersection of the lines of sight (eq. 2) refined
// with Ceres, or from one image with a height source (ellipsoid, per-point height,
// terrain grid). Check points' errors against their catalogue give empirical accuracy.
#ifndef BORESIGHT_BA_GEOREF_GEOREF_H_
#define BORESIGHT_BA_GEOREF_GEOREF_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "ba/georef/line_of_sight.h"
#include "ba/georef/locate.h"
#include "ba/georef/terrain.h"
#include "ba/model/image_set.h"
#include "ba/stats/accuracy.h"

namespace boresight {

enum class GeorefMethod {
  kAuto,    // multi for points seen in >= 2 images with enough convergence, else single
  kMulti,   // lines of sight only; points seen once are not located
  kSingle,  // a height source for every point (with all of its observations)
};
enum class SingleSolver {
  kCeres,       // collinearity + HeightResidual, started at the closed form
  kClosedForm,  // the exact line / raised-ellipsoid intersection (first observation)
  kFuzzy,       // the paper's eqs. (4)-(5) with the fuzzy observer (first observation)
};
enum class HeightSourceKind {
  kEllipsoid,  // h = 0
  kPoints,     // points.csv h_m (sigma_u_m when given)
  kTerrain,    // a terrain grid
};
const char* GeorefMethodName(GeorefMethod m);      // "auto", "multi", "single"
const char* SingleSolverName(SingleSolver s);      // "ceres", "closed_form", "fuzzy"
const char* HeightSourceName(HeightSourceKind k);  // "ellipsoid", "points", "terrain"

struct HeightSource {
  HeightSourceKind kind = HeightSourceKind::kEllipsoid;
  // sd of the height (m, > 0) for the ellipsoid and the terrain, and for points.csv rows
  // without sigma_u_m.
  double sigma_m = 1.0;
  const TerrainGrid* terrain = nullptr;  // kTerrain: the grid (not owned)
  std::string label;                     // for reports, e.g. the terrain file's path
};

struct GeorefOptions {
  GeorefMethod method = GeorefMethod::kAuto;
  SingleSolver single_solver = SingleSolver::kCeres;
  // Lines of sight converging below this (rad) are near-parallel: reported, and in
  // kAuto the point is located with the height source instead.
  double min_convergence_rad = 1.0 * kDegToRad;
  HeightSource height;
  LocateOptions locate;
  FuzzySingleOptions fuzzy;
  // Locate the check points only (the adjustment's checks, after its solve).
  bool only_checks = false;
  bool IsValid(std::string* why) const;
};

// One located (or not) point.
struct LocatedPoint {
  int point = -1;      // index into the set
  std::string method;  // "multi", "single" or "" (not located)
  std::string solver;  // "ceres", "closed_form", "fuzzy", "adjust"
  bool located = false;
  std::string note;  // why not located, or what was special
  int n_images = 0;
  int n_observations = 0;
  double convergence_rad = 0.0;  // largest angle between its lines of sight
  bool near_parallel = false;
  Eigen::Vector3d initial_m = Eigen::Vector3d::Zero();  // intersection or closed form
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Geodetic geodetic;
  std::optional<Eigen::Matrix3d> covariance_m2;
  std::optional<PointAccuracy> accuracy;
  // Single image: the height source's value and sd at the point.
  std::optional<double> height_used_m, height_sigma_m;
  std::optional<double> closed_form_difference_m;  // fuzzy: |fuzzy - closed form|
  int iterations = 0;
  // Check points: estimate - catalogue in the catalogue's east/north/up frame, and its
  // squared Mahalanobis norm with the estimate's and the catalogue's covariance.
  std::optional<Eigen::Vector3d> check_error_enu_m;
  std::optional<double> check_nees;
};

// Empirical accuracy over check points: RMSE per axis, CE90 / LE90 as the 90th
// percentiles (linear interpolation between order statistics) of the horizontal error
// and of |up error|.
struct CheckPointStats {
  int n = 0;
  Eigen::Vector3d rmse_enu_m = Eigen::Vector3d::Zero();
  double rmse_horizontal_m = 0.0;
  double ce90_m = 0.0;
  double le90_m = 0.0;
  // The errors against their own covariance (the estimate's plus the catalogue's
  // sigma_e/n/u_m): mean of e^T (C + S)^-1 e over the nees_n check points that have
  // both; 3 when the covariances are right (the points share theta's error, so the mean
  // scatters more than chi2(3 n) / n would).
  int nees_n = 0;
  double mean_nees = 0.0;
};
CheckPointStats CheckStatsOf(const std::vector<Eigen::Vector3d>& errors_enu_m);
// Fills stats' nees_n and mean_nees from the points' check_nees.
void AddCheckNees(const std::vector<LocatedPoint>& points, CheckPointStats* stats);

struct GeorefResult {
  std::vector<LocatedPoint> points;  // the set's object and check points, in set order
  bool theta_propagated = false;     // some point's problem carried theta's covariance
  bool focal_propagated = false;
  CheckPointStats checks;
  std::vector<ObservationResidual> residuals;  // of every observation used
  std::vector<std::string> warnings;
};

// The context of a set: exposures and, per camera, the calibration to apply.
bool MakeGeorefContext(const ImageSet& set,
                       const std::vector<CameraCalibrationInput>& cal,
                       GeorefContext* context, std::string* error);

// Locates every object and check point. False with *error for invalid options, an
// exposure outside the EOP table, or height-source data the run cannot use (a point
// without h_m for kPoints, a point outside the terrain grid).
bool RunGeoref(const GeorefContext& context, const GeorefOptions& options,
               GeorefResult* result, std::string* error);

// The point where the line of sight of point k meets the height source, the source's
// height there and its sd; for the terrain, iterated with the closed-form intersection
// until the height at the intersection is the one used. False with *error naming the
// point (no h_m for kPoints, off the terrain grid, a line that misses the surface).
bool SurfacePoint(const ImageSet& set, const HeightSource& source, int point,
                  const LineOfSight& line, Eigen::Vector3d* surface_m, double* height_m,
                  double* sigma_m, std::string* error);

// The terrain part of SurfacePoint for any line: the ellipsoid intersection, then the
// terrain's height there, until the height changes by less than 0.1 mm (30 steps at
// most). False with *error (off the grid, a no-data post, no settling), unprefixed.
bool IntersectTerrain(const LineOfSight& line, const TerrainGrid& terrain,
                      Eigen::Vector3d* surface_m, double* height_m, std::string* error);

// Fills geodetic, accuracy and (for check points) the error of a located point.
void FinishLocatedPoint(const ImageSet& set, LocatedPoint* p);

}  // namespace boresight

#endif  // BORESIGHT_BA_GEOREF_GEOREF_H_
