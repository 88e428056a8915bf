// `boresight georef --dataset=DIR --calibration=FILE --out=DIR`: locates the set's object
// (and check) points with the boresight calibration of calibrate's calibration.csv, from
// two or more images (lines of sight) or one image and a height source, and writes
// points.csv, objects.csv, residuals.csv, report.md and the outputs for the next tools
// (objects.gpkg, rpc/<image_id>_RPC.TXT) into --out (atomic).
// Exit 0 ok, 1 bad data / failed run, 2 bad usage.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "apps/command.h"
#include "apps/common_flags.h"
#include "apps/finite_results.h"
#include "apps/geodata_flags.h"
#include "apps/telemetry_flags.h"
#include "apps/terrain_flags.h"
#include "apps/theta_model_flags.h"
#include "ba/georef/georef.h"
#include "io/applied_theta_model_report.h"
#include "io/calibration_io.h"
#include "io/fit_warnings.h"
#include "io/geodata_export.h"
#include "io/georef_io.h"
#include "io/georef_report.h"
#include "io/image_set_io.h"
#include "io/output_dir.h"
#include "io/text_file.h"

DEFINE_string(calibration, "",
              "calibration.csv written by `boresight calibrate` (georef, rpc: required)");
DEFINE_string(
    method, "auto",
    "auto (lines of sight for points seen in >= 2 images, else the height "
    "source) | multi (lines of sight only) | single (height source for every point)");
DEFINE_string(
    single_solver, "ceres",
    "one-image solver: ceres (collinearity + height residual, from the closed "
    "form) | closed_form (exact line / raised-ellipsoid intersection) | fuzzy (the "
    "paper's eqs. 4-5 with the fuzzy observer)");
DEFINE_string(height_source, "ellipsoid",
              "height for one-image points: ellipsoid (h = 0) | points (points.csv h_m, "
              "sigma_u_m) | terrain:FILE (a lat_deg,lon_deg,h_m grid, io/terrain_io.h) | "
              "dem:FILE (any raster GDAL reads, in its own reference system; "
              "--dem_vertical, --dem_sigma_m)");
DEFINE_double(height_sigma_m, 1.0,
              "sd of the height source, m (> 0; points: where sigma_u_m is empty; a DEM "
              "takes --dem_sigma_m)");
DEFINE_double(min_convergence_deg, 1.0,
              "lines of sight converging below this angle (deg, >= 0) are near-parallel");
DEFINE_int32(passes, 50000, "fuzzy single-image solver: N_L passes (>= 1; paper 50,000)");
DEFINE_string(
    eq4_sign, "derived",
    "fuzzy: sign of eq. (4): derived (e°^T dr = s - a, for r* = r + dr) | printed "
    "(a - s, as in the paper; diverges)");
DEFINE_bool(propagate_calibration, true,
            "carry the calibration's theta covariance (and focal sd) into the points' "
            "covariance");
DEFINE_bool(nuisance, true,
            "estimate each image's star-tracker and GPS errors with their priors (so the "
            "sds include them)");

namespace boresight::app {
namespace {

constexpr char kName[] = "georef";

// Parses --height_source; the terrain (if any) is read later, as data.
bool ParseHeightSource(const std::string& text, HeightSourceKind* kind,
                       TerrainInput* terrain) {
  if (text == "ellipsoid")
    *kind = HeightSourceKind::kEllipsoid;
  else if (text == "points")
    *kind = HeightSourceKind::kPoints;
  else if (ParseTerrainInput(text, terrain))
    *kind = HeightSourceKind::kTerrain;
  else
    return false;
  return true;
}

bool OptionsFromFlags(GeorefOptions* o, TerrainInput* terrain, std::string* why) {
  if (FLAGS_method == "auto")
    o->method = GeorefMethod::kAuto;
  else if (FLAGS_method == "multi")
    o->method = GeorefMethod::kMulti;
  else if (FLAGS_method == "single")
    o->method = GeorefMethod::kSingle;
  else {
    *why = "--method: expected auto|multi|single, found '" + FLAGS_method + "'";
    return false;
  }
  if (FLAGS_single_solver == "ceres")
    o->single_solver = SingleSolver::kCeres;
  else if (FLAGS_single_solver == "closed_form")
    o->single_solver = SingleSolver::kClosedForm;
  else if (FLAGS_single_solver == "fuzzy")
    o->single_solver = SingleSolver::kFuzzy;
  else {
    *why = "--single_solver: expected ceres|closed_form|fuzzy, found '" +
           FLAGS_single_solver + "'";
    return false;
  }
  if (!ParseHeightSource(FLAGS_height_source, &o->height.kind, terrain)) {
    *why = "--height_source: expected ellipsoid|points|terrain:FILE|dem:FILE, found '" +
           FLAGS_height_source + "'";
    return false;
  }
  if (!DemVerticalFlagValid(why)) return false;
  o->height.label = terrain->path;
  // A DEM's own height error is the height prior of the points located on it.
  o->height.sigma_m = terrain->kind == TerrainInput::Kind::kDem ? FLAGS_dem_sigma_m
                                                                : FLAGS_height_sigma_m;
  o->min_convergence_rad = FLAGS_min_convergence_deg * kDegToRad;
  o->fuzzy.passes = FLAGS_passes;
  if (FLAGS_eq4_sign == "derived")
    o->fuzzy.printed_sign = false;
  else if (FLAGS_eq4_sign == "printed")
    o->fuzzy.printed_sign = true;
  else {
    *why = "--eq4_sign: expected derived|printed, found '" + FLAGS_eq4_sign + "'";
    return false;
  }
  o->locate.propagate_theta = o->locate.propagate_focal = FLAGS_propagate_calibration;
  o->locate.estimate_attitudes = o->locate.estimate_positions = FLAGS_nuisance;
  // The terrain grid is not read yet: validate everything else.
  if (!o->locate.IsValid(why) || !o->fuzzy.IsValid(why)) {
    *why = "invalid options: " + *why;
    return false;
  }
  return true;
}

int RunGeorefCommand() {
  if (FLAGS_dataset.empty()) return UsageError(kName, "missing --dataset=DIR");
  if (FLAGS_calibration.empty()) return UsageError(kName, "missing --calibration=FILE");
  if (FLAGS_out.empty()) return UsageError(kName, "missing --out=DIR");
  std::error_code ec;
  if (std::filesystem::exists(FLAGS_out, ec))
    return UsageError(
        kName, "--out: expected a directory that does not exist yet, found " + FLAGS_out);
  GeorefOptions options;
  TerrainInput terrain_input;
  std::string why;
  if (!OptionsFromFlags(&options, &terrain_input, &why) || !OutputCrsFlagValid(&why))
    return UsageError(kName, why);

  ImageSet set;
  std::string error;
  std::vector<io::CameraCalibrationRecord> records;
  std::vector<CameraCalibrationInput> calibration;
  std::vector<std::string> calibration_warnings;  // report.md lists them first
  std::vector<std::string>
      theta_said;  // of those, what stderr says too (the theta model)
  TerrainGrid terrain;
  GeorefContext context;
  GeorefResult result;
  if (!ReadDatasetWithFlags(FLAGS_dataset, &set, &error) ||
      !io::ReadCalibrationCsv(FLAGS_calibration, &records, &error) ||
      !io::CalibrationInputsFromRecords(set, records, FLAGS_calibration, &calibration,
                                        &calibration_warnings, &error) ||
      !ApplyThetaModelFlag(set, FLAGS_calibration, &calibration, &calibration_warnings,
                           &error, /*said=*/&theta_said) ||
      !ReadTerrainInput(terrain_input, &terrain, &error)) {
    std::cerr << error << "\n";
    return kExitBadData;
  }
  if (terrain_input.kind != TerrainInput::Kind::kNone) options.height.terrain = &terrain;
  std::string output_crs;
  if (!OutputCrsOf(set, FLAGS_dataset, &output_crs, &why)) return UsageError(kName, why);
  // The calibrated clock offset replaces camera.csv's: the exposures are interpolated at
  // the epochs the calibration found.
  io::ApplyCalibratedClockOffsets(records, &set);
  if (!MakeGeorefContext(set, calibration, &context, &error)) {
    std::cerr << FLAGS_dataset << "/" << error << "\n";
    return kExitBadData;
  }
  // Which theta is applied is said on stderr too: theta0 as a constant where the
  // calibration has a model, or a model carried beyond its data.
  theta_said.insert(theta_said.end(), context.warnings.begin(), context.warnings.end());
  for (const std::string& w : theta_said)
    std::cerr << "boresight georef: warning: " << w << "\n";
  if (!RunGeoref(context, options, &result, &error)) {
    std::cerr << "boresight georef: " << error << "\n";
    return kExitBadData;
  }
  // A diverged solve is named by its quantity before anything is written.
  for (const std::string& bad :
       {NonFinitePoints(set, result.points), NonFiniteResiduals(set, result.residuals)})
    if (!bad.empty()) {
      std::cerr << "boresight georef: " << bad << "\n";
      return kExitBadData;
    }
  result.warnings.insert(result.warnings.begin(), calibration_warnings.begin(),
                         calibration_warnings.end());
  for (const io::CameraCalibrationRecord& r : records)
    if (std::any_of(r.interior_sd.begin(), r.interior_sd.end(),
                    [](const std::optional<double>& sd) { return sd.has_value(); }))
      result.warnings.push_back(
          "camera '" + r.camera_id + "': its estimated interior orientation is applied as "
          "known (calibration.csv carries no covariance of it with theta): the object sds "
          "leave its uncertainty out; `boresight adjust` estimates it with the objects");
  for (const io::CameraCalibrationRecord& r : records)
    if (r.sd_time_offset_s)
      result.warnings.push_back(
          "camera '" + r.camera_id + "': its estimated clock offset is applied as known "
          "(calibration.csv carries no covariance of it with theta): the object sds leave "
          "its uncertainty out; `boresight adjust` estimates it with the objects");
  int located = 0;
  for (const LocatedPoint& p : result.points) located += p.located;
  LOG(INFO) << "located " << located << " of " << result.points.size() << " point(s)";
  if (!result.warnings.empty())
    LOG(WARNING) << result.warnings.size() << " warning(s), see report.md";
  // Fit failures are said one by one, with what to try (io/fit_warnings.h).
  for (const std::string& w : io::FitFailuresFirst(result.warnings))
    if (io::IsFitFailure(w)) std::cerr << io::StderrWarningLine("georef", w) << "\n";

  CalibrationResult residuals;
  residuals.residuals = result.residuals;
  io::OutputDir dir;
  const std::string source = HeightSourceName(options.height.kind);
  std::string report =
      io::GeorefReportMarkdown(FLAGS_dataset, FLAGS_calibration, set, options, result) +
      io::AppliedThetaModelSection(set, context.calibration, FLAGS_theta_model_csv);
  io::RpcExport rpc;
  std::vector<std::string> geodata_warnings;
  if (!dir.Open(FLAGS_out, &error) ||
      !io::WriteRpcDirectory(context, &result.points, FLAGS_rpc_height_margin_m,
                             "measured", false, 1, dir.path(), &rpc, &error) ||
      !io::WriteGeodata(context, result.points, options.height.terrain, output_crs,
                        dir.path(), &geodata_warnings, &error)) {
    std::cerr << "boresight georef: " << error << "\n";
    return kExitBadData;
  }
  report += io::GeodataReportSection(result.points, output_crs, geodata_warnings) +
            io::RpcReportSection(set, rpc);
  if (!io::WritePointsCsv(set, io::PointEstimatesOf(set, result.points),
                          dir.path() + "/points.csv", &error) ||
      !io::WriteObjectsCsv(set, result.points, source, dir.path() + "/objects.csv",
                           &error) ||
      !io::WriteResidualsCsv(set, residuals, dir.path() + "/residuals.csv", &error) ||
      !io::WriteTextFile(dir.path() + "/report.md", report, &error) ||
      !dir.Commit(&error)) {
    std::cerr << "boresight georef: " << error << "\n";
    return kExitBadData;
  }
  std::cout << "located " << located << " of " << result.points.size()
            << " object/check point(s); theta covariance "
            << (result.theta_propagated ? "propagated" : "not propagated") << "\n";
  if (result.checks.n > 0) std::cout << io::CheckPointLine(result.checks) << "\n";
  for (const std::string& w : geodata_warnings)
    std::cerr << "boresight georef: warning: " << w << "\n";
  for (const std::string& w : rpc.warnings)
    std::cerr << "boresight georef: warning: " << w << "\n";
  std::cout << "wrote " << FLAGS_out
            << "/{points.csv,objects.csv,residuals.csv,report.md,objects.gpkg,rpc/}\n";
  return kExitOk;
}

const Registrar kRegistrar({
    .name = kName,
    .summary = "locate object points with a calibration (lines of sight, or one image "
               "and a height)",
    .usage = "boresight georef --dataset=DIR --calibration=FILE --out=DIR "
             "[--method=auto|multi|single] "
             "[--height_source=ellipsoid|points|terrain:FILE|dem:FILE] "
             "[--output_crs=wgs84|dataset] [--rpc_height_margin_m=M] "
             "[--theta_model_csv=FILE]",
    .flag_files = {"apps/cmd_georef.cc", "apps/telemetry_flags.cc",
                   "apps/terrain_flags.cc", "apps/geodata_flags.cc",
                   "apps/theta_model_flags.cc"},
    .common_flags = {"dataset", "out"},
    .run = RunGeorefCommand,
});

}  // namespace
}  // namespace boresight::app
