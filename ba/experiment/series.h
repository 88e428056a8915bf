// Monte-Carlo series of the paper's tables: for each row (a named scenario variant with
// its N_L), R runs of simulate -> calibrate with the fuzzy observer and the iterated
// least squares at that N_L, Ceres full least squares, and the Cramer-Rao bound at the
// run's truth. Geo-referencing rows (Tables 3-4) calibrate on their calibration
// scenario, then simulate the row's scenario with the same (seed, k) -- the same camera
// truth -- and locate its objects with the fuzzy observer's calibration. Run k of every row uses the streams (seed, k) (common random numbers: rows
// that differ only in N_L see the same image sets), and results are collected by k, so
// they do not depend on the thread count or on sharding (run k is in shard k mod N).
#ifndef BORESIGHT_BA_EXPERIMENT_SERIES_H_
#define BORESIGHT_BA_EXPERIMENT_SERIES_H_

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ba/calib/ceres_calibration.h"
#include "ba/calib/fuzzy_observer.h"
#include "ba/calib/reference_solvers.h"
#include "ba/experiment/calibration_before.h"
#include "ba/experiment/cramer_rao.h"
#include "ba/experiment/error_source.h"
#include "ba/georef/georef.h"
#include "ba/sim/scenario.h"

namespace boresight {

struct SeriesRow {
  std::string name;  // the paper's row label, e.g. "60A"
  int n_l = 1;       // N_L of the fuzzy observer and the iterated least squares (>= 1)
  ScenarioOptions scenario;
  // Geo-referencing rows: the scenario calibrated before `scenario` is geo-referenced
  // (the paper calibrates as in Table 1 or 2, then images the objects). Without it the
  // row is a calibration row and `scenario` is what is calibrated.
  std::optional<ScenarioOptions> calibration;
  // Rows with the same key promise the same scenario: each run is simulated, solved
  // with Ceres and bounded once for all of them (only N_L differs).
  std::string scenario_key;
};

struct SeriesOptions {
  int runs = 100;      // R >= 1: runs 0 .. R-1
  uint64_t seed = 1;
  int threads = 1;     // >= 1 worker threads
  int shard_index = 0;  // 0-based, < shard_count: this shard holds runs k = index mod count
  int shard_count = 1;
  bool crlb = true;     // compute the Cramer-Rao bound of each run
  // Which bound: kAll, the whole bound; one source (the error budget), that source's
  // share of it, (P F_s P)_theta (ba/experiment/cramer_rao.h); kLinearisation has no share.
  ErrorSource bound_source = ErrorSource::kAll;
  FuzzyOptions fuzzy;          // passes set per row
  IteratedOptions iterated;    // iterations set per row
  CeresCalibrationOptions ceres;  // num_threads forced to 1 (runs are the parallel unit)
  // Geo-referencing rows: lines of sight of 2+ images are intersected and refined with
  // Ceres ("multi"); a one-image set is located on the ellipsoid with Ceres
  // ("single_ceres") and, when georef_fuzzy_passes > 0, with the paper's eqs. (4)-(5)
  // and the fuzzy observer ("single_fuzzy"). No point covariance is computed: the
  // series' scatter is the accuracy.
  GeorefOptions georef;
  int georef_fuzzy_passes = 0;
  // Called from the calling thread about 5 times a second and once at the end.
  std::function<void(int done, int total)> progress;

  bool IsValid(std::string* why) const;
  bool InShard(int run) const { return run % shard_count == shard_index; }
};

// One run of one row. Errors are the residual boresight angles after correction,
// theta_r = -Log(Exp(-theta_true) Exp(theta_hat)) (~ theta_true - theta_hat), rad.
struct RunRecord {
  int row = 0;  // index into the rows
  int run = 0;
  bool ok = false;
  std::string failure;  // solver and message when !ok
  Eigen::Vector3d fuzzy_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d iterated_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d ceres_rad = Eigen::Vector3d::Zero();
  // Ceres' reported variances (rad^2) and NEES e^T P^-1 e; NaN without a covariance.
  // These and the bound are of the residual angles: P mapped by J_r(theta_true).
  Eigen::Vector3d ceres_var_rad2 = Eigen::Vector3d::Constant(NAN);
  double ceres_nees = NAN;
  // The Cramer-Rao bound's variances (rad^2); NaN when not computed or singular.
  Eigen::Vector3d crlb_var_rad2 = Eigen::Vector3d::Constant(NAN);
  // Geo-referencing rows: per georef solver, the ECEF error (estimate - truth, m) of
  // each object in set order; NaN for an object the solver did not locate.
  struct ObjectErrors {
    std::string solver;  // "multi", "single_ceres", "single_fuzzy"
    std::vector<Eigen::Vector3d> error_m;
  };
  std::vector<ObjectErrors> georef;
  // A camera with interior priors (camera.csv sigmas): Ceres' error (estimate - truth)
  // of [cx, cy, k1, k2, k3, p1, p2] (px, unitless), its reported variances and the
  // bound's, NaN for a held parameter, and the NEES of the estimated ones with the
  // reported covariance. With lens distortion the fuzzy observer and the iterated least
  // squares (pinhole models) are not run: their errors are NaN.
  bool has_interior = false;
  using Vector7d = Eigen::Matrix<double, 7, 1>;
  Vector7d interior_error = Vector7d::Constant(NAN);
  Vector7d interior_var = Vector7d::Constant(NAN);
  Vector7d interior_crlb_var = Vector7d::Constant(NAN);
  double interior_nees = NAN;
};

// Runs the shard's runs of every row; *records sorted by (row, run). False with *error
// when the options are invalid or a scenario cannot be simulated (a configuration
// error, named by row and run); a failing solver only marks its record.
bool RunSeries(const std::vector<SeriesRow>& rows, const SeriesOptions& options,
               std::vector<RunRecord>* records, std::string* error);

// Per interior parameter over a row's successful runs: the Monte-Carlo mean and sd of
// Ceres' error, the bound's sd (sqrt of the mean variance) and the reported sd; NaN for
// a held parameter.
struct InteriorSeries {
  int n = 0;
  RunRecord::Vector7d mean = RunRecord::Vector7d::Constant(NAN);
  RunRecord::Vector7d sd = RunRecord::Vector7d::Constant(NAN);
  RunRecord::Vector7d crlb_sd = RunRecord::Vector7d::Constant(NAN);
  RunRecord::Vector7d reported_sd = RunRecord::Vector7d::Constant(NAN);
  int dof = 0;  // estimated parameters: the NEES' degrees of freedom per run
  double nees_mean = NAN, nees_lo = NAN, nees_hi = NAN;  // 95 % interval of the mean
};

struct SolverStats {
  Eigen::Vector3d mean_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d sd_rad = Eigen::Vector3d::Zero();  // sample sd (n - 1)
};

// One georef solver's statistics over a row's runs: per object (set order) the mean and
// sample sd of the ECEF X, Y, Z errors, and over the objects the smallest and largest sd
// and |mean| per axis (the cells of the paper's Tables 3-4).
struct ObjectSeries {
  std::string solver;
  std::vector<int> n;  // runs that located the object
  std::vector<Eigen::Vector3d> mean_m, sd_m;
  Eigen::Vector3d sd_min_m = Eigen::Vector3d::Constant(NAN);
  Eigen::Vector3d sd_max_m = Eigen::Vector3d::Constant(NAN);
  Eigen::Vector3d abs_mean_min_m = Eigen::Vector3d::Constant(NAN);
  Eigen::Vector3d abs_mean_max_m = Eigen::Vector3d::Constant(NAN);
};

// The statistics and the consistency checks of one row.
struct RowSummary {
  int n = 0;       // runs that succeeded
  int failed = 0;  // runs that did not (excluded from every column)
  SolverStats fuzzy, iterated, ceres;
  // sqrt(mean of the per-run bound variances): the bound on the series' sd, the runs'
  // geometries (pointing error) being random.
  bool has_crlb = false;
  Eigen::Vector3d crlb_sd_rad = Eigen::Vector3d::Zero();
  // efficiency = CRLB sd / Monte-Carlo sd, per axis (1 = efficient).
  Eigen::Vector3d efficiency_fuzzy = Eigen::Vector3d::Zero();
  Eigen::Vector3d efficiency_iterated = Eigen::Vector3d::Zero();
  Eigen::Vector3d efficiency_ceres = Eigen::Vector3d::Zero();
  // Ceres' reported sd (sqrt of the mean reported variance) and NEES consistency.
  int n_nees = 0;
  Eigen::Vector3d ceres_reported_sd_rad = Eigen::Vector3d::Zero();
  double nees_mean = NAN;
  double nees_lo = NAN, nees_hi = NAN;  // 95 % interval of the mean NEES (chi2(3 n) / n)
  bool nees_consistent = false;
  // 95 % interval of (sample sd / true sd) for n runs: the sampling noise of any sd here.
  double sd_ratio_lo = NAN, sd_ratio_hi = NAN;
  // Ceres' efficiency (CRLB sd / MC sd) beyond 1 +- `tolerance` on some axis, and why
  // if known; beyond_sampling: on some axis also outside the sampling interval of n runs
  // (else the runs cannot tell the flagged axes from efficient ones).
  bool flagged = false;
  bool beyond_sampling = false;
  std::string reason;
  std::vector<ObjectSeries> objects;  // geo-referencing rows: one per georef solver
  std::optional<InteriorSeries> interior;  // rows whose camera has interior priors
};

// `records`: the runs of one row, sorted by run. Sums run in that order, so a merged
// set of shards gives the same numbers bit for bit.
RowSummary SummariseRow(const std::vector<RunRecord>& records, double tolerance = 0.10);

// The mean NEES of n runs of a d-dimensional error: 95 % interval [lo, hi] of
// chi2(d n) / n, and whether `mean` lies in it.
void NeesInterval(int n, int d, double* lo, double* hi);

}  // namespace boresight

#endif  // BORESIGHT_BA_EXPERIMENT_SERIES_H_
