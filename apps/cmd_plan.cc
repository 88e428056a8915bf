// `boresight plan --flagfile=F [--row=NAME] [--sweep=flag:v1,v2,...] [--draws=20]
// [--out=DIR]`: Cramer-Rao bounds of a planned campaign without Monte Carlo, the Fisher
// information of the estimator's own residuals and priors at the scenario's truth.
// - A calibration scenario: the bound of the boresight angles (ba/experiment/cramer_rao.h).
// - A geo-referencing scenario (objects, --object_grid): the bound of each object's
//   position (ba/experiment/cramer_rao_objects.h), theta and the focal length entering with
//   the covariance of the bound of the calibration before it (--row's
//   --calibration.flagfile, or the same set when it has markers).
// The truth includes the random pointing error and true angles, so bounds are averaged
// (as variances) over --draws geometries, streams (seed, 0..draws-1), run k of the
// calibration and of the geo-referencing sets sharing the camera as in the experiment; no
// estimate is computed. A sweep prints one line per value of one scenario flag; --out
// writes the table and (geo-referencing) objects_bound.csv and object_sd.{dat,gp,png},
// atomically.
#include <gflags/gflags.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "apps/command.h"
#include "apps/common_flags.h"
#include "apps/row_flags.h"
#include "apps/scenario_flags.h"
#include "ba/calib/sightings.h"
#include "ba/experiment/cramer_rao.h"
#include "ba/experiment/cramer_rao_objects.h"
#include "ba/experiment/series.h"
#include "ba/georef/georef.h"
#include "ba/model/units.h"
#include "ba/sim/simulator.h"
#include "io/experiment_io.h"
#include "io/gnuplot_runner.h"
#include "io/output_dir.h"
#include "io/plan_io.h"
#include "io/text_file.h"

DEFINE_string(
    sweep, "",
    "flag:v1,v2,... a scenario flag and its values (use ';' between values that "
    "contain commas, e.g. pitches_deg:2.5,-2.5;25,-25)");
DEFINE_int32(draws, 20,
             "geometries (pointing error, true angles) the bound is averaged over");
DEFINE_double(target_t3_arcsec, 0.0,
              "> 0: mark the lines whose bound on t3 is below this");
DEFINE_bool(plan_nuisance, true,
            "bound with the nuisance (attitude, GPS, markers, focal) unknown with its "
            "prior, as Ceres estimates it; false: nuisance known exactly");
DEFINE_string(
    row, "",
    "a row of the rows file (--plan_rows): its scenario flags apply before the "
    "sweep, and a geo-referencing row's --calibration.flagfile is the calibration "
    "before it (empty = the flagfile's scenario as it is)");
DEFINE_string(plan_rows, "",
              "rows file of --row; empty = the --flagfile with .flags replaced by .rows");
DEFINE_string(plan_theta, "calibration",
              "geo-referencing: calibration (theta unknown with the covariance of the "
              "calibration's bound) | known (theta exact)");
DEFINE_string(
    plan_focal, "calibration",
    "geo-referencing: calibration (the focal length with the sd of the "
    "calibration's bound; exact when the calibration does not estimate it) | prior "
    "(the camera's sigma_focal_rel: a calibration that does not estimate it, like "
    "the paper's fuzzy observer) | known");
DEFINE_double(
    plan_height_sigma_m, 1.0,
    "geo-referencing, objects seen in one image: sd of the height prior, m (> 0; "
    "georef's --height_sigma_m)");
DEFINE_double(
    target_sd_m, 0.0,
    "> 0, geo-referencing: mark the lines whose largest object sd (over the objects "
    "and X, Y, Z) is below this, m");

namespace boresight::app {
namespace {

constexpr char kName[] = "plan";

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string Fixed3(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g", v);
  return buf;
}

// ---- Calibration scenarios: the bound of theta. ----

struct Bound {
  Eigen::Vector3d sd_rad = Eigen::Vector3d::Zero();
  int images = 0, sightings = 0;
};

CeresCalibrationOptions CalibrationModel() {
  CeresCalibrationOptions model;
  model.estimate_attitudes = model.estimate_positions = model.estimate_points =
      model.estimate_focal = FLAGS_plan_nuisance;
  return model;
}

// False with *error (bad data) when a draw cannot be simulated or the information is
// singular (an unobservable layout).
bool BoundOf(const ScenarioOptions& scenario, Bound* bound, std::string* error) {
  const CeresCalibrationOptions model = CalibrationModel();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int k = 0; k < FLAGS_draws; ++k) {
    ImageSet set;
    SimulationReport report;
    CalibrationData data;
    std::vector<Eigen::Matrix3d> cov;
    if (!Simulate(scenario, FLAGS_seed, k, &set, error, &report) ||
        !BuildCalibrationData(set, &data, error) ||
        !CramerRaoTheta(data, model, TruthOfSimulation(data, report.truth), &cov,
                        error) ||
        cov.empty()) {
      *error = "draw " + std::to_string(k) + ": " + *error;
      return false;
    }
    sum += cov[0].diagonal();
    bound->images = static_cast<int>(set.images.size());
    bound->sightings = static_cast<int>(data.sightings.size());
  }
  bound->sd_rad = (sum / FLAGS_draws).cwiseSqrt();
  return true;
}

// ---- Geo-referencing scenarios: the bound of each object. ----

enum class ThetaPrior { kCalibration, kKnown };
enum class FocalPrior { kCalibration, kPrior, kKnown };

struct ObjectPlan {
  ThetaPrior theta = ThetaPrior::kCalibration;
  FocalPrior focal = FocalPrior::kCalibration;
  // The calibration before: its own scenario (a --row's), or the geo-referencing set
  // itself when this is empty and the set has markers.
  std::optional<ScenarioOptions> calibration;
  bool NeedsCalibration() const {
    return theta == ThetaPrior::kCalibration || focal == FocalPrior::kCalibration;
  }
};

// The georef options the experiment uses for a set (ba/experiment/series.cc): the
// intersection for two or more images, the ellipsoid with a height prior for one.
GeorefOptions GeorefOptionsFor(const ImageSet& set) {
  GeorefOptions o;
  o.method = set.images.size() >= 2 ? GeorefMethod::kMulti : GeorefMethod::kSingle;
  o.height.kind = HeightSourceKind::kEllipsoid;
  o.height.sigma_m = FLAGS_plan_height_sigma_m;
  o.locate.estimate_attitudes = o.locate.estimate_positions = FLAGS_plan_nuisance;
  o.locate.propagate_theta = o.locate.propagate_focal = true;
  return o;
}

// Bounds every object over the draws (variances averaged). False with *error (bad data).
bool ObjectBoundOf(const ScenarioOptions& scenario, const ObjectPlan& plan,
                   io::PlanObjectLine* line, std::string* error) {
  const CeresCalibrationOptions model = CalibrationModel();
  std::vector<Eigen::Vector3d> sum_xyz, sum_enu;
  Eigen::Vector3d theta_sum = Eigen::Vector3d::Zero();
  double focal_sum = 0.0;
  int theta_n = 0, focal_n = 0;
  for (int k = 0; k < FLAGS_draws; ++k) {
    const std::string draw = "draw " + std::to_string(k) + ": ";
    ImageSet set, calibration_set;
    SimulationReport report, calibration_report;
    // With a calibration before, the geo-referencing set draws its own errors, as the
    // experiment simulates it.
    const ScenarioOptions georef =
        plan.calibration ? GeorefScenarioOf(*plan.calibration, scenario) : scenario;
    if (!Simulate(georef, FLAGS_seed, k, &set, error, &report)) {
      *error = draw + *error;
      return false;
    }
    std::vector<CameraBound> cameras;
    if (plan.NeedsCalibration()) {
      const ImageSet* cal = &set;
      const SimulationReport* cal_report = &report;
      if (plan.calibration) {
        if (!Simulate(*plan.calibration, FLAGS_seed, k, &calibration_set, error,
                      &calibration_report)) {
          *error = draw + "the calibration: " + *error;
          return false;
        }
        // As the experiment: a calibration of another camera does not apply.
        if (calibration_set.cameras.size() != set.cameras.size() ||
            std::abs(calibration_set.cameras[0].focal_m - set.cameras[0].focal_m) >
                1e-9 * set.cameras[0].focal_m) {
          *error =
              "the calibration set's camera is not the geo-referencing set's (model "
              "focal length or number of cameras differs)";
          return false;
        }
        cal = &calibration_set;
        cal_report = &calibration_report;
      }
      CalibrationData data;
      if (!BuildCalibrationData(*cal, &data, error) ||
          !CramerRaoCameras(data, model, TruthOfSimulation(data, cal_report->truth),
                            &cameras, error)) {
        *error = draw + "the calibration's bound: " + *error;
        return false;
      }
    }
    // The calibration georef applies: the true angles (their value does not enter the
    // information), the model focal length, and the covariances the plan asks for.
    std::vector<CameraCalibrationInput> inputs(set.cameras.size());
    for (size_t c = 0; c < set.cameras.size(); ++c) {
      inputs[c].theta_rad = report.truth.theta_rad;
      inputs[c].focal_m = set.cameras[c].focal_m;
      if (plan.focal == FocalPrior::kPrior && set.cameras[c].sigma_focal_rel > 0.0)
        inputs[c].sd_focal_m = set.cameras[c].sigma_focal_rel * set.cameras[c].focal_m;
    }
    for (const CameraBound& b : cameras) {
      CameraCalibrationInput& in = inputs.at(b.camera);
      if (plan.theta == ThetaPrior::kCalibration) {
        in.covariance_rad2 = b.theta_covariance_rad2;
        theta_sum += b.theta_covariance_rad2.diagonal();
        ++theta_n;
      }
      if (plan.focal == FocalPrior::kCalibration && b.sd_focal_rel) {
        in.sd_focal_m = *b.sd_focal_rel * in.focal_m;
      }
    }
    for (const CameraCalibrationInput& in : inputs)
      if (in.sd_focal_m) {
        focal_sum += std::pow(*in.sd_focal_m / in.focal_m, 2);
        ++focal_n;
      }
    GeorefContext context;
    std::vector<ObjectBound> bounds;
    if (!MakeGeorefContext(set, inputs, &context, error) ||
        !CramerRaoObjects(context, GeorefOptionsFor(set),
                          GeorefTruthOfSimulation(context, report.truth), &bounds,
                          error)) {
      *error = draw + *error;
      return false;
    }
    if (line->objects.empty()) {
      line->images = static_cast<int>(set.images.size());
      for (const ObjectBound& b : bounds) {
        io::PlannedObject o;
        o.id = set.points[b.point].id;
        line->objects.push_back(o);
      }
      sum_xyz.assign(bounds.size(), Eigen::Vector3d::Zero());
      sum_enu.assign(bounds.size(), Eigen::Vector3d::Zero());
    }
    if (bounds.size() != line->objects.size()) {
      *error = draw + "the number of objects changed between draws";
      return false;
    }
    for (size_t j = 0; j < bounds.size(); ++j) {
      const ObjectBound& b = bounds[j];
      if (b.method.empty()) continue;
      io::PlannedObject& o = line->objects[j];
      if (o.draws++ == 0) {
        o.method = b.method;
        o.n_images = b.n_images;
      } else if (o.method != b.method) {
        o.method = "mixed";
      }
      sum_xyz[j] += b.covariance_m2.diagonal();
      sum_enu[j] += b.covariance_enu_m2.diagonal();
    }
  }
  for (size_t j = 0; j < line->objects.size(); ++j) {
    io::PlannedObject& o = line->objects[j];
    if (o.draws == 0) continue;
    o.sd_xyz_m = (sum_xyz[j] / o.draws).cwiseSqrt();
    o.sd_enu_m = (sum_enu[j] / o.draws).cwiseSqrt();
  }
  if (theta_n > 0) line->theta_sd_rad = (theta_sum / theta_n).cwiseSqrt();
  if (focal_n > 0) line->focal_sd_rel = std::sqrt(focal_sum / focal_n);
  return true;
}

std::string RangeCell(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return "-";
  return io::FormatArcsec(lo) + " - " + io::FormatArcsec(hi);
}

// The measurement model of the object bound, for the output.
std::string ObjectModelText(const ObjectPlan& plan,
                            const std::string& calibration_label) {
  std::ostringstream m;
  m << "Model: per object, the problem georef solves for it (ba/georef/locate.h) at the "
       "truth, its position marginalised over the rest. Included: the collinearity of "
       "the object's observations (every whitened residual N(0, 1); pixel rounding as a "
       "Gaussian of variance p^2/12); per image the star-tracker attitude and GPS "
       "position "
    << (FLAGS_plan_nuisance ? "unknown with their priors" : "known exactly")
    << "; for objects seen in one image, on the ellipsoid, a height prior of sd "
    << io::FormatArcsec(FLAGS_plan_height_sigma_m)
    << " m at their true height (a height bias, e.g. objects 40 m above the surface the "
       "method assumes, is not a variance and is not in the bound); theta "
    << (plan.theta == ThetaPrior::kCalibration
            ? "unknown with the covariance of the calibration's bound (" +
                  calibration_label + ")"
            : std::string("known exactly"))
    << "; the focal length "
    << (plan.focal == FocalPrior::kCalibration ? "with the sd of the calibration's bound "
                                                 "(exact when it does not estimate it)"
        : plan.focal == FocalPrior::kPrior
            ? "with the camera's prior sd sigma_focal_rel (a calibration that does not "
              "estimate it)"
            : "known exactly")
    << ". Theta and focal enter as independent priors, as georef applies a calibration "
       "(their correlation is dropped). Objects are bounded one at a time; their errors "
       "are correlated through theta, the focal length and each image's errors. Averaged "
       "as variances over "
    << FLAGS_draws << " geometries (seed " << FLAGS_seed
    << "); cells: smallest - largest over the objects of the per-object sd.";
  return m.str();
}

bool ParseEnums(ObjectPlan* plan, std::string* why) {
  if (FLAGS_plan_theta == "calibration")
    plan->theta = ThetaPrior::kCalibration;
  else if (FLAGS_plan_theta == "known")
    plan->theta = ThetaPrior::kKnown;
  else {
    *why = "--plan_theta: expected calibration|known, found '" + FLAGS_plan_theta + "'";
    return false;
  }
  if (FLAGS_plan_focal == "calibration")
    plan->focal = FocalPrior::kCalibration;
  else if (FLAGS_plan_focal == "prior")
    plan->focal = FocalPrior::kPrior;
  else if (FLAGS_plan_focal == "known")
    plan->focal = FocalPrior::kKnown;
  else {
    *why = "--plan_focal: expected calibration|prior|known, found '" + FLAGS_plan_focal +
           "'";
    return false;
  }
  return true;
}


// The plan's table: printed as it is computed (a long sweep shows its lines one by one)
// and kept for --out.
class PlanTable {
 public:
  PlanTable& operator<<(const std::string& s) {
    text_ << s;
    std::cout << s << std::flush;
    return *this;
  }
  template <typename T>
  PlanTable& operator<<(const T& v) {
    std::ostringstream s;
    s << v;
    return *this << s.str();
  }
  std::string str() const { return text_.str(); }

 private:
  std::ostringstream text_;
};

int RunPlan() {
  if (FLAGS_draws < 1) return UsageError(kName, "--draws: expected >= 1");
  if (!(FLAGS_plan_height_sigma_m > 0.0))
    return UsageError(kName, "--plan_height_sigma_m: expected > 0");
  ObjectPlan plan;
  std::string why;
  if (!ParseEnums(&plan, &why)) return UsageError(kName, why);
  std::error_code ec;
  if (!FLAGS_out.empty() && std::filesystem::exists(FLAGS_out, ec))
    return UsageError(
        kName, "--out: expected a directory that does not exist yet, found " + FLAGS_out);
  std::string flag;
  std::vector<std::string> values = {""};
  if (!FLAGS_sweep.empty()) {
    const size_t colon = FLAGS_sweep.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == FLAGS_sweep.size())
      return UsageError(kName,
                        "--sweep: expected flag:v1,v2,..., found '" + FLAGS_sweep + "'");
    flag = FLAGS_sweep.substr(0, colon);
    gflags::CommandLineFlagInfo info;
    if (!gflags::GetCommandLineFlagInfo(flag.c_str(), &info) ||
        info.filename.find("apps/scenario_flags.cc") == std::string::npos)
      return UsageError(kName,
                        "--sweep: expected a scenario flag (boresight simulate --help), "
                        "found '" +
                            flag + "'");
    const std::string list = FLAGS_sweep.substr(colon + 1);
    const char sep = list.find(';') != std::string::npos ? ';' : ',';
    values.clear();
    std::stringstream in(list);
    for (std::string v; std::getline(in, v, sep);) values.push_back(v);
  }

  // The row (its scenario overrides, and the calibration before a geo-referencing row),
  // read as the experiment reads it.
  RowFlags row;
  std::string calibration_label;
  if (!FLAGS_row.empty()) {
    std::string rows_path = FLAGS_plan_rows;
    if (rows_path.empty()) {
      std::string flagfile;
      gflags::GetCommandLineOption("flagfile", &flagfile);
      if (!EndsWith(flagfile, ".flags"))
        return UsageError(kName,
                          "--row: expected --flagfile=....flags (its .rows file names "
                          "the rows) or --plan_rows=FILE");
      rows_path = flagfile.substr(0, flagfile.size() - 6) + ".rows";
    }
    std::vector<io::RowSpec> specs;
    if (!io::ReadRowsFile(rows_path, &specs, &why)) {
      std::cerr << why << "\n";
      return kExitBadData;
    }
    const io::RowSpec* spec = nullptr;
    for (const io::RowSpec& s : specs)
      if (s.name == FLAGS_row) spec = &s;
    if (spec == nullptr)
      return UsageError(kName, "--row: no row '" + FLAGS_row + "' in " + rows_path);
    if (!SplitRowFlags(*spec, rows_path, &row, &why)) {
      std::cerr << why << "\n";
      return kExitBadData;
    }
    if (!row.calibration_flagfile.empty()) {
      ScenarioOptions calibration;
      if (!CalibrationScenarioOf(row, &calibration, &why)) {
        std::cerr << why << "\n";
        return kExitBadData;
      }
      plan.calibration = calibration;
      calibration_label =
          "row " + FLAGS_row + " of " + rows_path + ": " +
          std::filesystem::path(row.calibration_flagfile).filename().string();
      for (const std::string& f : row.calibration) calibration_label += " " + f;
    }
  }

  PlanTable table;
  std::vector<io::PlanObjectLine> object_lines;
  bool georef = false;
  for (size_t v = 0; v < values.size(); ++v) {
    const std::string& value = values[v];
    const std::string prefix = flag.empty() ? "" : "--" + flag + "=" + value + ": ";
    ScenarioOptions scenario;
    {
      gflags::FlagSaver saver;
      if (!SetScenarioFlags(row.scenario, row.where, &why)) {
        std::cerr << why << "\n";
        return kExitBadData;
      }
      if (!flag.empty() &&
          gflags::SetCommandLineOption(flag.c_str(), value.c_str()).empty())
        return UsageError(kName, "--sweep: expected a valid value of --" + flag +
                                     ", found '" + value + "'");
      bool bad_data = false;
      if (!ScenarioFromFlags(&scenario, &why, &bad_data)) {
        if (bad_data) {
          std::cerr << why << "\n";
          return kExitBadData;
        }
        return UsageError(kName, prefix + why);
      }
    }
    const bool objects = scenario.object_grid_n > 0;
    if (v == 0) {
      georef = objects;
      if (georef && plan.NeedsCalibration() && !plan.calibration &&
          scenario.n_markers == 0)
        return UsageError(
            kName,
            "a geo-referencing scenario without markers needs the calibration "
            "before it: --row=NAME (a row whose --calibration.flagfile names it) "
            "or --plan_theta=known with --plan_focal=prior|known");
      if (georef && plan.NeedsCalibration() && !plan.calibration)
        calibration_label = "the same set's markers";
      if (georef) {
        table << "## Cramer-Rao bound of the objects' positions, m (1 sigma)\n\n"
              << ObjectModelText(plan, calibration_label) << "\n\n";
        if (!FLAGS_row.empty())
          table << "Row " << FLAGS_row << (row.scenario.empty() ? "" : ":");
        for (const std::string& f : row.scenario) table << " " << f;
        if (!FLAGS_row.empty()) table << "\n\n";
        table << "| " << (flag.empty() ? "scenario" : "--" + flag)
              << " | images | objects | theta prior sd, arcsec | focal prior sd | sd X | "
                 "sd Y "
                 "| sd Z | sd E | sd N | sd U |"
              << (FLAGS_target_sd_m > 0 ? " largest sd below target |" : "")
              << "\n|---|---|---|---|---|---|---|---|---|---|---|"
              << (FLAGS_target_sd_m > 0 ? "---|" : "") << "\n";
      } else {
        table
            << "## Cramer-Rao bound of the boresight angles, arcsec (1 sigma)\n\n"
            << "Model: the calibration's collinearity residuals and priors at the truth, "
            << "nuisance "
            << (FLAGS_plan_nuisance ? "unknown with its prior" : "known exactly")
            << "; every whitened residual N(0, 1), pixel rounding as a Gaussian of "
               "variance "
               "p^2/12; averaged as variances over "
            << FLAGS_draws << " geometries (seed " << FLAGS_seed << ").\n\n";
        table << "| " << (flag.empty() ? "scenario" : "--" + flag)
              << " | images | sightings | sd t1 | sd t2 | sd t3 |"
              << (FLAGS_target_t3_arcsec > 0 ? " t3 below target |" : "")
              << "\n|---|---|---|---|---|---|"
              << (FLAGS_target_t3_arcsec > 0 ? "---|" : "") << "\n";
      }
    } else if (objects != georef) {
      return UsageError(kName, prefix + "expected every value of the sweep to be a " +
                                   (georef ? "geo-referencing" : "calibration") +
                                   " scenario");
    }
    const std::string shown = flag.empty() ? "base" : value;
    if (georef) {
      io::PlanObjectLine line;
      line.value = shown;
      if (!ObjectBoundOf(scenario, plan, &line, &why)) {
        std::cerr << "boresight plan: " << prefix << why << "\n";
        return kExitBadData;
      }
      int multi = 0, single = 0;
      for (const io::PlannedObject& o : line.objects) {
        multi += o.method == "multi";
        single += o.method == "single";
      }
      std::string objects_cell = std::to_string(line.Bounded());
      if (multi > 0) objects_cell += " multi";
      if (single > 0) objects_cell += (multi > 0 ? "/" : " ") + std::string("single");
      if (line.Bounded() < static_cast<int>(line.objects.size()))
        objects_cell += " (of " + std::to_string(line.objects.size()) + ")";
      const Eigen::Vector3d lo = line.XyzMin(), hi = line.XyzMax(), elo = line.EnuMin(),
                            ehi = line.EnuMax();
      table << "| " << shown << " | " << line.images << " | " << objects_cell << " | "
            << (line.theta_sd_rad ? io::FormatTriple(*line.theta_sd_rad * kRadToArcsec)
                                  : std::string("known"))
            << " | "
            << (line.focal_sd_rel ? Fixed3(*line.focal_sd_rel) : std::string("known"));
      for (int i = 0; i < 3; ++i) table << " | " << RangeCell(lo[i], hi[i]);
      for (int i = 0; i < 3; ++i) table << " | " << RangeCell(elo[i], ehi[i]);
      table << " |";
      if (FLAGS_target_sd_m > 0)
        table << (hi.maxCoeff() < FLAGS_target_sd_m ? " yes |" : " no |");
      table << "\n";
      object_lines.push_back(std::move(line));
    } else {
      Bound b;
      if (!BoundOf(scenario, &b, &why)) {
        std::cerr << "boresight plan: " << prefix << why << "\n";
        return kExitBadData;
      }
      const Eigen::Vector3d sd = b.sd_rad * kRadToArcsec;
      table << "| " << shown << " | " << b.images << " | " << b.sightings << " | "
            << Fixed3(sd[0]) << " | " << Fixed3(sd[1]) << " | " << Fixed3(sd[2]) << " |";
      if (FLAGS_target_t3_arcsec > 0)
        table << (sd[2] < FLAGS_target_t3_arcsec ? " yes |" : " no |");
      table << "\n";
    }
  }

  std::string wrote;
  if (!FLAGS_out.empty()) {
    io::OutputDir dir;
    std::string error;
    bool ok = dir.Open(FLAGS_out, &error) &&
              io::WriteTextFile(dir.path() + "/plan.md", table.str(), &error);
    std::string plot_note;
    if (ok && georef) {
      const std::string title =
          "Cramer-Rao bound of the object sd" +
          (FLAGS_row.empty() ? std::string() : ", row " + FLAGS_row) + " (" +
          std::to_string(FLAGS_draws) + " draws)";
      ok = io::WriteTextFile(dir.path() + "/objects_bound.csv",
                             io::PlanObjectsCsv(object_lines), &error) &&
           io::WriteTextFile(dir.path() + "/object_sd.dat",
                             io::PlanObjectPlotData(object_lines), &error) &&
           io::WriteTextFile(
               dir.path() + "/object_sd.gp",
               io::PlanObjectPlotScript(title, flag.empty() ? "scenario" : "--" + flag,
                                        FLAGS_target_sd_m),
               &error);
      if (ok && io::GnuplotAvailable()) {
        plot_note = io::RunGnuplot(dir.path(), "object_sd.gp")
                        ? "object_sd.png"
                        : "object_sd.png failed (gnuplot error)";
      } else if (ok) {
        plot_note =
            "gnuplot not found: wrote object_sd.dat and object_sd.gp (gnuplot "
            "object_sd.gp -> object_sd.png)";
      }
    }
    if (!ok || !dir.Commit(&error)) {
      std::cerr << "boresight plan: " << error << "\n";
      return kExitBadData;
    }
    wrote = "wrote " + FLAGS_out +
            (georef ? "/{plan.md,objects_bound.csv,object_sd.dat,object_sd.gp}; plot: " +
                          plot_note
                    : "/plan.md");
  }
  if (!wrote.empty()) std::cout << "\n" << wrote << "\n";
  return kExitOk;
}

const Registrar kRegistrar({
    .name = kName,
    .summary =
        "Cramer-Rao bound of the boresight angles or of geo-referenced objects for a "
        "planned campaign (no Monte Carlo)",
    .usage =
        "boresight plan --flagfile=F [--row=NAME] [--sweep=flag:v1,v2,...] [--draws=20] "
        "[--out=DIR]",
    .flag_files = {"apps/cmd_plan.cc", "apps/scenario_flags.cc"},
    .common_flags = {"seed", "out"},
    .run = RunPlan,
});

}  // namespace
}  // namespace boresight::app
