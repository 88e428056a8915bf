// Definitions and parsing of the calibrate flags (see calibration_flags.h).
#include "apps/calibration_flags.h"

#include <sstream>

#include "apps/interior_flags.h"
#include "apps/robust_flags.h"
#include "ba/model/units.h"

DEFINE_string(solver, "ceres",
              "solver: ceres (full nonlinear least squares, the production solver) | "
              "iterated | linear | fuzzy | all (one row each, ceres first)");
DEFINE_int32(iterations, 12, "N_L of the iterated least squares (>= 1)");
DEFINE_int32(fuzzy_passes, 60, "N_L of the fuzzy observer (>= 1)");
DEFINE_string(fuzzy_gain, "kalman", "fuzzy observer gain: kalman | projection");
DEFINE_string(fuzzy_order, "image",
              "fuzzy observer loop order: image (N_L passes per image, the paper's "
              "reading) | sweep (N_L passes over all images)");
DEFINE_double(fuzzy_s0_arcmin, 10.0, "fuzzy kalman: a-priori sd of each angle, arcmin (> 0)");
DEFINE_double(fuzzy_r_rad, 0.0,
              "fuzzy kalman: direction noise r, rad; 0 = derived per observation from the "
              "set's sigmas (pixel, star tracker, GPS, marker)");
DEFINE_double(fuzzy_lambda, 1.0, "fuzzy projection: relaxation lambda in (0, 2)");
DEFINE_double(fuzzy_eps, 0.0, "fuzzy projection: regularisation eps >= 0");
DEFINE_string(model, "collinearity",
              "ceres residual: collinearity (pixels) | direction (the paper's eq. 1)");
DEFINE_bool(estimate_points, true, "ceres: estimate marker coordinates with their prior");
DEFINE_bool(estimate_attitudes, true,
            "ceres: estimate each image's star-tracker error with its prior");
DEFINE_bool(estimate_positions, true, "ceres: estimate each image's GPS error with its prior");
DEFINE_bool(correlate_star_tracker, true,
            "ceres, telemetry sets: the star-tracker corrections with their joint prior "
            "(shared samples, attitude_noise.csv's Gauss-Markov part); false: each exposure "
            "alone with its own sigma, the naive estimator, for comparisons");
DEFINE_bool(estimate_focal, true,
            "ceres: estimate the focal length where camera.csv gives sigma_focal_rel > 0");
DEFINE_int32(max_iterations, 100, "ceres: maximum Levenberg-Marquardt iterations (>= 1)");
DEFINE_string(hold, "", "angles to hold at the model value for every camera: any of t1,t2,t3");
DEFINE_bool(hold_unobservable, false,
            "hold angles the observability check finds unobservable (default: refuse)");
DEFINE_double(max_condition, 1e10,
              "observability: largest eigenvalue ratio of theta's information (> 1)");
DEFINE_double(max_sd_arcsec, 600.0,
              "observability: an angle whose sd from the data alone exceeds this (arcsec) "
              "is unobservable");
DEFINE_string(
    theta_model, "constant",
    "ceres: how theta changes over the set's exposures: constant, drift (a rate "
    "per day), orbital:K (K harmonics of the argument of latitude, 1 to 4) or "
    "drift+orbital:K; writes theta_model.csv and theta_per_image.csv");
DEFINE_double(model_alpha, 0.01,
              "--theta_model: level of the likelihood-ratio test between the nested "
              "models (0 to 0.5)");
DEFINE_bool(trace, false, "write trace.csv: theta after every pass/iteration of each solver");

namespace boresight::app {

bool FuzzyOptionsFromFlags(FuzzyOptions* o, std::string* why) {
  if (FLAGS_fuzzy_gain == "kalman") o->gain = FuzzyGain::kKalman;
  else if (FLAGS_fuzzy_gain == "projection") o->gain = FuzzyGain::kProjection;
  else {
    *why = "--fuzzy_gain: expected kalman|projection, found '" + FLAGS_fuzzy_gain + "'";
    return false;
  }
  if (FLAGS_fuzzy_order == "image") o->loop_order = FuzzyLoopOrder::kImage;
  else if (FLAGS_fuzzy_order == "sweep") o->loop_order = FuzzyLoopOrder::kSweep;
  else {
    *why = "--fuzzy_order: expected image|sweep, found '" + FLAGS_fuzzy_order + "'";
    return false;
  }
  o->s0_rad = FLAGS_fuzzy_s0_arcmin * kArcminToRad;
  o->r_rad = FLAGS_fuzzy_r_rad;
  o->lambda = FLAGS_fuzzy_lambda;
  o->eps = FLAGS_fuzzy_eps;
  return true;
}

void NuisanceFromFlags(CeresCalibrationOptions* c) {
  c->estimate_points = FLAGS_estimate_points;
  c->estimate_attitudes = FLAGS_estimate_attitudes;
  c->estimate_positions = FLAGS_estimate_positions;
  c->correlate_star_tracker = FLAGS_correlate_star_tracker;
  c->estimate_focal = FLAGS_estimate_focal;
  c->solver.max_iterations = FLAGS_max_iterations;
}

bool CalibrateOptionsFromFlags(CalibrateOptions* o, std::string* why) {
  if (!ParseSolvers(FLAGS_solver, &o->solvers)) {
    *why = "--solver: expected ceres|iterated|linear|fuzzy|all, found '" + FLAGS_solver + "'";
    return false;
  }
  o->iterated.iterations = FLAGS_iterations;
  o->iterated.trace = FLAGS_trace;
  o->fuzzy.passes = FLAGS_fuzzy_passes;
  if (!FuzzyOptionsFromFlags(&o->fuzzy, why)) return false;
  o->fuzzy.trace = FLAGS_trace;
  CeresCalibrationOptions& c = o->ceres;
  if (FLAGS_model == "collinearity") c.model = MeasurementModel::kCollinearity;
  else if (FLAGS_model == "direction") c.model = MeasurementModel::kDirection;
  else {
    *why = "--model: expected collinearity|direction, found '" + FLAGS_model + "'";
    return false;
  }
  NuisanceFromFlags(&c);
  if (!RobustFromFlags(&c.robust, &c.robust_scale_px, &c.reject_sigma, why) ||
      !InteriorFromFlags(&c.estimate_interior, why))
    return false;
  c.trace = FLAGS_trace;
  // One thread: Ceres' multi-threaded evaluation and Schur elimination sum in an order
  // that depends on the thread count, and calibrate's files must be byte-identical for
  // the same inputs. Calibration problems are small; series parallelise over runs.
  c.solver.num_threads = 1;
  Eigen::Vector3i hold = Eigen::Vector3i::Zero();
  if (!FLAGS_hold.empty()) {
    std::stringstream in(FLAGS_hold);
    std::string item;
    while (std::getline(in, item, ',')) {
      if (item == "t1") hold[0] = 1;
      else if (item == "t2") hold[1] = 1;
      else if (item == "t3") hold[2] = 1;
      else {
        *why = "--hold: expected a comma list of t1, t2, t3, found '" + item + "'";
        return false;
      }
    }
  }
  o->held.assign(64, hold);  // every camera (HeldAngles reads past the end as none)
  o->hold_unobservable = FLAGS_hold_unobservable;
  std::string model_why;
  if (!ParseThetaModel(FLAGS_theta_model, &o->ceres.theta_model, &model_why)) {
    *why = "--theta_model: " + model_why;
    return false;
  }
  o->model_alpha = FLAGS_model_alpha;
  if (!o->ceres.theta_model.IsConstant() &&
      (o->solvers.size() != 1 || o->solvers[0] != SolverKind::kCeres)) {
    *why = "--theta_model=" + FLAGS_theta_model +
           " is estimated by the ceres solver only "
           "(the reference solvers estimate one constant theta): use --solver=ceres";
    return false;
  }
  o->observability.max_condition = FLAGS_max_condition;
  o->observability.max_sd_rad = FLAGS_max_sd_arcsec * kArcsecToRad;
  // Each solver validates its own options; report the first problem as a usage error.
  if (!o->iterated.IsValid(why) || !o->fuzzy.IsValid(why) || !o->ceres.IsValid(why)) {
    *why = "invalid options: " + *why;
    return false;
  }
  return true;
}

}  // namespace boresight::app
