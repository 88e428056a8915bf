// `boresight adjust --dataset=DIR --out=DIR`: one bundle adjustment over every image of
// the set (boresight angles, control and object points, per-image star-tracker and GPS
// corrections with priors, focal length if asked); check points held out. Writes
// calibration.csv, points.csv, objects.csv, residuals.csv, report.md, objects.gpkg and
// rpc/<image_id>_RPC.TXT (at the adjusted poses) (atomic); the report compares the
// result with calibrate-then-georef on the same set.
// Exit 0 ok, 1 bad data / failed run, 2 bad usage.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>

#include "apps/command.h"
#include "apps/common_flags.h"
#include "apps/convergence_flags.h"
#include "apps/covariance_flags.h"
#include "apps/finite_results.h"
#include "apps/geodata_flags.h"
#include "apps/interior_flags.h"
#include "apps/robust_flags.h"
#include "apps/telemetry_flags.h"
#include "apps/terrain_flags.h"
#include "ba/georef/adjust.h"
#include "ba/georef/adjust_sigma0_scaling.h"
#include "ba/georef/two_step.h"
#include "io/adjust_report.h"
#include "io/calibration_io.h"
#include "io/fit_warnings.h"
#include "io/geodata_export.h"
#include "io/georef_io.h"
#include "io/image_set_io.h"
#include "io/output_dir.h"
#include "io/text_file.h"
#include "io/theta_model_io.h"
#include "io/theta_model_report.h"

DEFINE_string(objects_height, "ellipsoid",
              "height prior for objects seen in one image: ellipsoid (h = 0) | points "
              "(points.csv h_m, sigma_u_m) | terrain:FILE | dem:FILE (a raster GDAL "
              "reads; --dem_vertical, --dem_sigma_m)");
DEFINE_double(objects_height_sigma_m, 1.0, "sd of that height prior, m (> 0)");
DEFINE_bool(adjust_focal, true,
            "estimate each camera's focal length where camera.csv gives sigma_focal_rel > 0 "
            "(with that prior); --noadjust_focal holds it at the model value");
DEFINE_int32(adjust_max_iterations, 100, "maximum Levenberg-Marquardt iterations (>= 1)");
DEFINE_bool(compare, true, "also run calibrate-then-georef and compare in report.md");
DEFINE_string(schur_step, "batched",
              "the Schur solve: batched (boresight's own Levenberg-Marquardt, the "
              "reduced system by parts, each by batched products) | ceres (Ceres' "
              "DENSE_SCHUR or SPARSE_SCHUR, the reference; one thread)");

DECLARE_string(theta_model);  // apps/calibration_flags.cc: the same model, as calibrate's

namespace boresight::app {
namespace {

constexpr char kName[] = "adjust";

int RunAdjustCommand() {
  if (FLAGS_dataset.empty()) return UsageError(kName, "missing --dataset=DIR");
  if (FLAGS_out.empty()) return UsageError(kName, "missing --out=DIR");
  std::error_code ec;
  if (std::filesystem::exists(FLAGS_out, ec))
    return UsageError(
        kName, "--out: expected a directory that does not exist yet, found " + FLAGS_out);
  AdjustOptions options;
  TerrainInput terrain_input;
  const std::string& hs = FLAGS_objects_height;
  if (hs == "ellipsoid")
    options.height.kind = HeightSourceKind::kEllipsoid;
  else if (hs == "points")
    options.height.kind = HeightSourceKind::kPoints;
  else if (ParseTerrainInput(hs, &terrain_input)) {
    options.height.kind = HeightSourceKind::kTerrain;
    options.height.label = terrain_input.path;
  } else {
    return UsageError(
        kName,
        "--objects_height: expected ellipsoid|points|terrain:FILE|dem:FILE, "
        "found '" +
            hs + "'");
  }
  // A DEM's own height error is the height prior of the objects located on it.
  options.height.sigma_m = terrain_input.kind == TerrainInput::Kind::kDem
                               ? FLAGS_dem_sigma_m
                               : FLAGS_objects_height_sigma_m;
  options.estimate_focal = FLAGS_adjust_focal;
  options.solver.max_iterations = FLAGS_adjust_max_iterations;
  if (FLAGS_schur_step != "batched" && FLAGS_schur_step != "ceres")
    return UsageError(
        kName, "--schur_step: expected batched|ceres, found '" + FLAGS_schur_step + "'");
  options.solver.batched_schur = FLAGS_schur_step == "batched";
  // The threads of the batched Schur step, the Schur covariance, the points' record and
  // the RPC fits (the bits do not depend on them); Ceres' own solver (a part of the
  // reduced system over dense_schur_max_columns) stays on one.
  options.solver.schur_threads =
      FLAGS_threads > 0
          ? FLAGS_threads
          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  std::string error;
  if (!DemVerticalFlagValid(&error) || !OutputCrsFlagValid(&error))
    return UsageError(kName, error);
  if (!RobustFromFlags(&options.robust, &options.robust_scale_px, &options.reject_sigma,
                       &error) ||
      !InteriorFromFlags(&options.estimate_interior, &error))
    return UsageError(kName, error);
  std::string model_why;
  if (!ParseThetaModel(FLAGS_theta_model, &options.theta_model, &model_why))
    return UsageError(kName, "--theta_model: " + model_why);
  if (!options.IsValid(&error)) return UsageError(kName, "invalid options: " + error);

  ImageSet set;
  TerrainGrid terrain;
  if (!ReadDatasetWithFlags(FLAGS_dataset, &set, &error) ||
      !ReadTerrainInput(terrain_input, &terrain, &error)) {
    std::cerr << error << "\n";
    return kExitBadData;
  }
  if (terrain_input.kind != TerrainInput::Kind::kNone) options.height.terrain = &terrain;
  std::string output_crs;
  if (!OutputCrsOf(set, FLAGS_dataset, &output_crs, &error))
    return UsageError(kName, error);
  AdjustResult result;
  if (!RunAdjustment(set, options, &result, &error)) {
    std::cerr << "boresight adjust: " << error << "\n";
    return kExitBadData;
  }
  LOG(INFO) << "adjusted " << result.parameter_blocks << " parameter blocks in "
            << result.calibration.iterations << " iterations";
  // The policy calibrate has: an unconverged solution is not written unless asked for.
  if (!result.calibration.converged && !FLAGS_allow_unconverged) {
    std::cerr << "boresight adjust: expected a converged adjustment, found "
              << result.calibration.termination
              << " (rerun with --allow_unconverged to write it anyway)\n";
    return kExitBadData;
  }
  // A diverged solve is named by its quantity before anything is written.
  for (const std::string& bad : {NonFiniteCalibration(set, result.calibration),
                                 NonFinitePoints(set, result.points)})
    if (!bad.empty()) {
      std::cerr << "boresight adjust: " << bad << "\n";
      return kExitBadData;
    }
  // Before anything is written: every output shows the same (scaled) figures.
  if (FLAGS_scale_covariance_by_sigma0) {
    std::string why;
    if (!ScaleAdjustCovarianceBySigma0(&result, &why))
      result.warnings.push_back("--scale_covariance_by_sigma0 not applied: " + why);
  }
  std::optional<TwoStepComparison> two_step;
  if (FLAGS_compare) two_step = RunTwoStep(set, options.height, options.theta_model);
  CalibrationRun run;
  run.results.push_back(result.calibration);
  for (const CameraCalibration& c : result.calibration.cameras)
    run.held.push_back(c.held);
  io::OutputDir dir;
  std::string report = io::AdjustReportMarkdown(FLAGS_dataset, set, options, result,
                                                two_step ? &*two_step : nullptr);
  // The outputs for the next tools at the adjusted calibration and poses.
  GeorefContext adjusted;
  adjusted.set = &set;
  adjusted.exposures = result.exposures;
  adjusted.calibration = CalibrationInputs(set, result.calibration);
  io::RpcExport rpc;
  std::vector<std::string> geodata_warnings;
  if (!ResolveThetaModels(set, adjusted.exposures, &adjusted.calibration,
                          &adjusted.warnings, &error) ||
      !dir.Open(FLAGS_out, &error) ||
      !io::WriteRpcDirectory(adjusted, &result.points, FLAGS_rpc_height_margin_m,
                             "adjusted", false, options.solver.schur_threads, dir.path(),
                             &rpc, &error) ||
      !io::WriteGeodata(adjusted, result.points, options.height.terrain, output_crs,
                        dir.path(), &geodata_warnings, &error)) {
    std::cerr << "boresight adjust: " << error << "\n";
    return kExitBadData;
  }
  report += io::AdjustThetaModelSection(set, result.calibration) +
            io::GeodataReportSection(result.points, output_crs, geodata_warnings) +
            io::RpcReportSection(set, rpc);
  if (!io::WriteCalibrationCsv(set, run, dir.path() + "/calibration.csv", &error) ||
      (!options.theta_model.IsConstant() &&
       !io::WriteThetaModelFiles(set, result.phases, result.calibration, dir.path(),
                                 &error)) ||
      !io::WritePointsCsv(set, io::PointEstimatesOf(set, result.points),
                          dir.path() + "/points.csv", &error) ||
      !io::WriteObjectsCsv(set, result.points, HeightSourceName(options.height.kind),
                           dir.path() + "/objects.csv", &error) ||
      !io::WriteResidualsCsv(set, result.calibration, dir.path() + "/residuals.csv",
                             &error) ||
      !io::WriteTextFile(dir.path() + "/report.md", report, &error) ||
      !dir.Commit(&error)) {
    std::cerr << "boresight adjust: " << error << "\n";
    return kExitBadData;
  }
  for (const CameraCalibration& c : result.calibration.cameras) {
    std::cout << set.cameras[c.camera].id << " adjust:";
    for (int i = 0; i < 3; ++i) {
      char buf[64];
      std::snprintf(buf, sizeof(buf), " t%d %+.3f\"", i + 1,
                    c.theta_rad[i] * kRadToArcsec);
      std::cout << buf;
      if (c.covariance_rad2) {
        std::snprintf(buf, sizeof(buf), " ± %.3f\"",
                      std::sqrt((*c.covariance_rad2)(i, i)) * kRadToArcsec);
        std::cout << buf;
      }
    }
    std::cout << "\n";
  }
  if (result.checks.n > 0) std::cout << io::CheckPointLine(result.checks) << "\n";
  // What makes the numbers untrustworthy (no convergence, a rejected chi-square test,
  // rejected observations, points without covariance) is said on stderr too.
  for (const std::string& w : io::AdjustWarnings(result))
    std::cerr << io::StderrWarningLine("adjust", w) << "\n";
  for (const std::string& w : geodata_warnings)
    std::cerr << io::StderrWarningLine("adjust", w) << "\n";
  for (const std::string& w : rpc.warnings)
    std::cerr << io::StderrWarningLine("adjust", w) << "\n";
  // Timings go to stdout, not into the output files, which stay byte-identical.
  std::cout << io::AdjustTimingLine(result) << "\n";
  std::cout << "wrote " << FLAGS_out
            << "/{calibration.csv,points.csv,objects.csv,residuals.csv,report.md,"
               "objects.gpkg,rpc/"
            << (options.theta_model.IsConstant()
                    ? ""
                    : ",theta_model.csv,theta_model_covariance.csv,theta_per_image.csv")
            << "}\n";
  return kExitOk;
}

const Registrar kRegistrar({
    .name = kName,
    .summary = "one bundle adjustment over everything (angles, points, per-image errors)",
    .usage =
        "boresight adjust --dataset=DIR --out=DIR [--objects_height=ellipsoid|points|"
        "terrain:FILE|dem:FILE] [--noadjust_focal] [--robust=none|huber|cauchy] "
        "[--robust_scale_px=PX] [--reject_sigma=K] [--output_crs=wgs84|dataset] "
        "[--rpc_height_margin_m=M] [--theta_model=constant|drift|orbital:K|"
        "drift+orbital:K] [--threads=N] [--schur_step=batched|ceres]",
    .flag_files = {"apps/cmd_adjust.cc", "apps/telemetry_flags.cc",
                   "apps/robust_flags.cc", "apps/interior_flags.cc",
                   "apps/convergence_flags.cc", "apps/terrain_flags.cc",
                   "apps/geodata_flags.cc", "apps/covariance_flags.cc"},
    .common_flags = {"dataset", "out", "theta_model", "threads"},
    .run = RunAdjustCommand,
});

}  // namespace
}  // namespace boresight::app
