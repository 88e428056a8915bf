// `boresight calibrate --dataset=DIR --solver=ceres|iterated|linear|fuzzy|all --out=DIR`:
// estimates each camera's boresight angles from the control points of an image set and
// writes calibration.csv, residuals.csv, points.csv and report.md into --out (atomic).
// Exit 0 ok, 1 bad data / unobservable / failed solve, 2 bad usage.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

#include "apps/command.h"
#include "apps/common_flags.h"
#include "ba/calib/calibrate.h"
#include "io/calibration_io.h"
#include "io/calibration_report.h"
#include "io/csv_writer.h"
#include "io/image_set_io.h"
#include "io/output_dir.h"
#include "io/text_file.h"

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
DEFINE_bool(estimate_focal, true,
            "ceres: estimate the focal length where camera.csv gives sigma_focal_rel > 0");
DEFINE_string(robust, "none", "ceres robust loss: none | huber | cauchy");
DEFINE_double(robust_scale_px, 3.0, "ceres robust loss scale, pixels (> 0)");
DEFINE_double(reject_sigma, 0.0,
              "ceres: drop observations with |residual| / sigma_px above this and solve "
              "again until none is added (0 = off; >= 2; e.g. 5 with --robust=cauchy)");
DEFINE_int32(max_iterations, 100, "ceres: maximum Levenberg-Marquardt iterations (>= 1)");
DEFINE_string(hold, "", "angles to hold at the model value for every camera: any of t1,t2,t3");
DEFINE_bool(hold_unobservable, false,
            "hold angles the observability check finds unobservable (default: refuse)");
DEFINE_double(max_condition, 1e10,
              "observability: largest eigenvalue ratio of theta's information (> 1)");
DEFINE_double(max_sd_arcsec, 600.0,
              "observability: an angle whose sd from the data alone exceeds this (arcsec) "
              "is unobservable");
DEFINE_bool(allow_unconverged, false,
            "write the results even when Ceres stops without converging (exit 0); "
            "default: report the termination and exit 1 without output");
DEFINE_bool(trace, false, "write trace.csv: theta after every pass/iteration of each solver");

namespace boresight::app {
namespace {

constexpr char kName[] = "calibrate";

bool OptionsFromFlags(CalibrateOptions* o, std::string* why) {
  if (!ParseSolvers(FLAGS_solver, &o->solvers)) {
    *why = "--solver: expected ceres|iterated|linear|fuzzy|all, found '" + FLAGS_solver + "'";
    return false;
  }
  o->iterated.iterations = FLAGS_iterations;
  o->iterated.trace = FLAGS_trace;
  o->fuzzy.passes = FLAGS_fuzzy_passes;
  if (FLAGS_fuzzy_gain == "kalman") o->fuzzy.gain = FuzzyGain::kKalman;
  else if (FLAGS_fuzzy_gain == "projection") o->fuzzy.gain = FuzzyGain::kProjection;
  else {
    *why = "--fuzzy_gain: expected kalman|projection, found '" + FLAGS_fuzzy_gain + "'";
    return false;
  }
  if (FLAGS_fuzzy_order == "image") o->fuzzy.loop_order = FuzzyLoopOrder::kImage;
  else if (FLAGS_fuzzy_order == "sweep") o->fuzzy.loop_order = FuzzyLoopOrder::kSweep;
  else {
    *why = "--fuzzy_order: expected image|sweep, found '" + FLAGS_fuzzy_order + "'";
    return false;
  }
  o->fuzzy.s0_rad = FLAGS_fuzzy_s0_arcmin * kArcminToRad;
  o->fuzzy.r_rad = FLAGS_fuzzy_r_rad;
  o->fuzzy.lambda = FLAGS_fuzzy_lambda;
  o->fuzzy.eps = FLAGS_fuzzy_eps;
  o->fuzzy.trace = FLAGS_trace;
  CeresCalibrationOptions& c = o->ceres;
  if (FLAGS_model == "collinearity") c.model = CalibrationModel::kCollinearity;
  else if (FLAGS_model == "direction") c.model = CalibrationModel::kDirection;
  else {
    *why = "--model: expected collinearity|direction, found '" + FLAGS_model + "'";
    return false;
  }
  c.estimate_points = FLAGS_estimate_points;
  c.estimate_attitudes = FLAGS_estimate_attitudes;
  c.estimate_positions = FLAGS_estimate_positions;
  c.estimate_focal = FLAGS_estimate_focal;
  if (FLAGS_robust == "none") c.robust = RobustLoss::kNone;
  else if (FLAGS_robust == "huber") c.robust = RobustLoss::kHuber;
  else if (FLAGS_robust == "cauchy") c.robust = RobustLoss::kCauchy;
  else {
    *why = "--robust: expected none|huber|cauchy, found '" + FLAGS_robust + "'";
    return false;
  }
  c.robust_scale_px = FLAGS_robust_scale_px;
  c.max_iterations = FLAGS_max_iterations;
  c.reject_sigma = FLAGS_reject_sigma;
  c.trace = FLAGS_trace;
  // One thread: Ceres' multi-threaded evaluation and Schur elimination sum in an order
  // that depends on the thread count, and calibrate's files must be byte-identical for
  // the same inputs. Calibration problems are small; series parallelise over runs.
  c.num_threads = 1;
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
  if (!(FLAGS_max_condition > 1.0)) {
    *why = "--max_condition: expected > 1";
    return false;
  }
  if (!(FLAGS_max_sd_arcsec > 0.0)) {
    *why = "--max_sd_arcsec: expected > 0";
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

std::string TraceCsv(const ImageSet& set, const CalibrationRun& run) {
  io::CsvWriter out("trace.csv", {"solver", "camera_id", "pass", "t1_arcsec", "t2_arcsec",
                                  "t3_arcsec"});
  for (const CalibrationResult& r : run.results)
    for (const PassTrace& t : r.trace) {
      out.Text(r.solver);
      out.Id(set.cameras[t.camera].id);
      out.Integer(t.pass);
      for (int i = 0; i < 3; ++i) out.Number(t.theta_rad[i] * kRadToArcsec);
      out.EndRow();
    }
  return out.content();
}

// Markers' adjusted positions (ceres) or catalogue, with their image counts.
std::vector<io::PointEstimate> PointEstimates(const CalibrationData& data,
                                              const CalibrationResult& primary) {
  const ImageSet& set = *data.set;
  std::vector<io::PointEstimate> out(set.points.size());
  std::vector<std::set<int>> images(set.points.size());
  for (const Observation& o : set.observations) images[o.point].insert(o.image);
  for (size_t k = 0; k < set.points.size(); ++k) {
    out[k].n_images = static_cast<int>(images[k].size());
    if (k < primary.points_m.size() && primary.points_m[k]) {
      out[k].position_m = primary.points_m[k];
      out[k].covariance_m2 = primary.point_covariances_m2[k];
    }
  }
  return out;
}

int RunCalibrate() {
  if (FLAGS_dataset.empty()) return UsageError(kName, "missing --dataset=DIR");
  if (FLAGS_out.empty()) return UsageError(kName, "missing --out=DIR");
  std::error_code ec;
  if (std::filesystem::exists(FLAGS_out, ec))
    return UsageError(kName, "--out: expected a directory that does not exist yet, found " +
                                 FLAGS_out);
  CalibrateOptions options;
  std::string why;
  if (!OptionsFromFlags(&options, &why)) return UsageError(kName, why);

  ImageSet set;
  std::string error;
  if (!io::ReadImageSet(FLAGS_dataset, &set, &error)) {
    std::cerr << error << "\n";
    return kExitBadData;
  }
  CalibrationData data;
  if (!BuildCalibrationData(set, &data, &error)) {
    std::cerr << FLAGS_dataset << "/" << error << "\n";
    return kExitBadData;
  }
  CalibrationRun run;
  if (!RunCalibration(data, options, &run, &error)) {
    std::cerr << "boresight calibrate: " << error << "\n";
    return kExitBadData;
  }
  for (const CalibrationResult& r : run.results) {
    LOG(INFO) << r.solver << ": " << r.iterations << " iterations, "
              << r.seconds * 1e3 << " ms, " << r.termination;
    if (!r.converged && !FLAGS_allow_unconverged) {
      std::cerr << "boresight calibrate: " << r.solver << " did not converge ("
                << r.termination << "); rerun with --allow_unconverged to write it anyway\n";
      return kExitBadData;
    }
  }
  const CalibrationResult& primary = run.results.front();
  io::OutputDir dir;
  const std::string report = io::CalibrationReportMarkdown(FLAGS_dataset, data, options, run);
  if (!dir.Open(FLAGS_out, &error) ||
      !io::WriteCalibrationCsv(set, run, dir.path() + "/calibration.csv", &error) ||
      !io::WriteResidualsCsv(set, primary, dir.path() + "/residuals.csv", &error) ||
      !io::WritePointsCsv(set, PointEstimates(data, primary), dir.path() + "/points.csv",
                          &error) ||
      !io::WriteTextFile(dir.path() + "/report.md", report, &error) ||
      (FLAGS_trace && !io::WriteTextFile(dir.path() + "/trace.csv", TraceCsv(set, run), &error)) ||
      !dir.Commit(&error)) {
    std::cerr << "boresight calibrate: " << error << "\n";
    return kExitBadData;
  }
  // The headline for the terminal: each solver's angles; the details are in report.md.
  for (const CalibrationResult& r : run.results)
    for (const CameraCalibration& cal : r.cameras) {
      std::cout << set.cameras[cal.camera].id << " " << r.solver << ":";
      for (int i = 0; i < 3; ++i) {
        std::cout << " t" << i + 1 << " ";
        if (cal.held[i]) {
          std::cout << "held";
          continue;
        }
        char buf[64];
        std::snprintf(buf, sizeof(buf), "%+.3f\"", cal.theta_rad[i] * kRadToArcsec);
        std::cout << buf;
        if (cal.covariance_rad2) {
          std::snprintf(buf, sizeof(buf), " ± %.3f\"",
                        std::sqrt((*cal.covariance_rad2)(i, i)) * kRadToArcsec);
          std::cout << buf;
        }
      }
      std::cout << "\n";
    }
  std::cout << "wrote " << FLAGS_out << "/{calibration.csv,residuals.csv,points.csv,report.md}\n";
  return kExitOk;
}

const Registrar kRegistrar({
    .name = kName,
    .summary = "estimate the boresight angles of each camera from control points",
    .usage = "boresight calibrate --dataset=DIR --solver=ceres|iterated|linear|fuzzy|all "
             "--out=DIR",
    .flag_files = {"apps/cmd_calibrate.cc"},
    .common_flags = {"dataset", "out"},
    .run = RunCalibrate,
});

}  // namespace
}  // namespace boresight::app
