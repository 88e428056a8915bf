// `boresight plan --flagfile=F [--row=NAME] [--sweep=flag:v1,v2,...] [--draws=20]
// [--out=DIR]`: Cramer-Rao bounds of a planned campaign without Monte Carlo
// (ba/experiment/planner.h: the boresight angles of a calibration scenario, or each
// object's position of a geo-referencing one, --row's --calibration.flagfile giving the
// calibration before it). This file parses the flags into PlanOptions and one
// ScenarioOptions per value of the sweep, calls the planner, and writes through
// io/plan_io.h: the table is printed line by line as the sweep runs; --out writes it and
// (geo-referencing) objects_bound.csv and object_sd.{dat,gp,png}, atomically.
#include <gflags/gflags.h>

#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "apps/campaign_flags.h"
#include "apps/command.h"
#include "apps/common_flags.h"
#include "apps/flag_ranges.h"
#include "apps/row_flags.h"
#include "apps/scenario_flags.h"
#include "ba/experiment/planner.h"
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
DEFINE_double(target_rate_sd, 0.0,
              "> 0, --theta_model with a drift: mark the lines whose bound on the rate "
              "(largest over t1, t2, t3) is below this, arcsec per day");
DEFINE_double(
    target_orbital_sd_arcsec, 0.0,
    "> 0, --theta_model with orbital terms: mark the lines whose bound on every "
    "orbital term (largest over the terms and angles) is below this, arcsec");
DECLARE_string(theta_model);  // apps/calibration_flags.cc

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

// --plan_theta and --plan_focal into *options.
bool ParsePriors(PlanOptions* options, std::string* why) {
  if (FLAGS_plan_theta == "calibration")
    options->theta = PlanTheta::kCalibration;
  else if (FLAGS_plan_theta == "known")
    options->theta = PlanTheta::kKnown;
  else {
    *why = "--plan_theta: expected calibration|known, found '" + FLAGS_plan_theta + "'";
    return false;
  }
  if (FLAGS_plan_focal == "calibration")
    options->focal = PlanFocal::kCalibration;
  else if (FLAGS_plan_focal == "prior")
    options->focal = PlanFocal::kPrior;
  else if (FLAGS_plan_focal == "known")
    options->focal = PlanFocal::kKnown;
  else {
    *why = "--plan_focal: expected calibration|prior|known, found '" + FLAGS_plan_focal +
           "'";
    return false;
  }
  return true;
}

// The scenario of one value of the sweep: the flagfile's scenario, the row's overrides,
// then the swept flag at `value`. gflags parses the values (a value means what it means
// on the command line); the flags are restored afterwards. kExitOk, or the exit code
// after the problem is printed (a bad row flag is bad data, a bad value bad usage).
int SweepScenario(const RowFlags& row, const std::string& flag, const std::string& value,
                  const std::string& prefix, ScenarioOptions* scenario,
                  CampaignOptions* campaign) {
  gflags::FlagSaver saver;
  std::string why;
  if (!SetScenarioFlags(row.scenario, row.where, &why)) {
    std::cerr << why << "\n";
    return kExitBadData;
  }
  if (!flag.empty() && gflags::SetCommandLineOption(flag.c_str(), value.c_str()).empty())
    return UsageError(kName, "--sweep: expected a valid value of --" + flag +
                                 ", found '" + value + "'");
  bool bad_data = false;
  if (!ScenarioFromFlags(scenario, &why, &bad_data)) {
    if (bad_data) {
      std::cerr << why << "\n";
      return kExitBadData;
    }
    return UsageError(kName, prefix + why);
  }
  if (!CampaignFromFlags(campaign, &why)) return UsageError(kName, prefix + why);
  return kExitOk;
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
  std::string str() const { return text_.str(); }

 private:
  std::ostringstream text_;
};

int RunPlan() {
  // --draws and --plan_height_sigma_m are within their ranges (apps/flag_ranges.cc).
  PlanOptions options;
  options.draws = FLAGS_draws;
  options.seed = FLAGS_seed;
  options.nuisance = FLAGS_plan_nuisance;
  options.height_sigma_m = FLAGS_plan_height_sigma_m;
  std::string why;
  if (!ParsePriors(&options, &why)) return UsageError(kName, why);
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
        (info.filename.find("apps/scenario_flags.cc") == std::string::npos &&
         info.filename.find("apps/campaign_flags.cc") == std::string::npos))
      return UsageError(
          kName,
          "--sweep: expected a scenario or campaign flag (boresight simulate "
          "--help), found '" +
              flag + "'");
    const std::string list = FLAGS_sweep.substr(colon + 1);
    const char sep = list.find(';') != std::string::npos ? ';' : ',';
    values.clear();
    std::stringstream in(list);
    for (std::string v; std::getline(in, v, sep);) values.push_back(v);
    // Every value before the first line is printed: each parses as the flag's type and
    // lies within its range (apps/flag_ranges.h), as on the command line.
    gflags::FlagSaver saver;
    for (const std::string& v : values) {
      if (gflags::SetCommandLineOption(flag.c_str(), v.c_str()).empty())
        return UsageError(kName, "--sweep: expected a valid value of --" + flag +
                                     ", found '" + v + "'");
      if (const std::string bad = CheckFlagValue(flag, v); !bad.empty())
        return UsageError(kName, "--sweep: " + bad);
    }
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
      if (!CalibrationScenarioOf(kName, row, &calibration, &why)) {
        std::cerr << why << "\n";
        return kExitBadData;
      }
      options.calibration = calibration;
      calibration_label =
          "row " + FLAGS_row + " of " + rows_path + ": " +
          std::filesystem::path(row.calibration_flagfile).filename().string();
      for (const std::string& f : row.calibration) calibration_label += " " + f;
    }
  }

  ThetaModel theta_model;
  if (!ParseThetaModel(FLAGS_theta_model, &theta_model, &why))
    return UsageError(kName, "--theta_model: " + why);
  PlanTable table;
  std::vector<io::PlanObjectLine> object_lines;
  bool georef = false;
  bool interior_columns = false;  // the table has the interior orientation's bound
  const std::string column = flag.empty() ? "scenario" : "--" + flag;
  for (size_t v = 0; v < values.size(); ++v) {
    const std::string& value = values[v];
    const std::string prefix = flag.empty() ? "" : "--" + flag + "=" + value + ": ";
    ScenarioOptions scenario;
    CampaignOptions campaign;
    if (const int rc = SweepScenario(row, flag, value, prefix, &scenario, &campaign);
        rc != kExitOk)
      return rc;
    const std::string shown_value = !flag.empty()       ? value
                                    : FLAGS_row.empty() ? "base"
                                                        : FLAGS_row;
    if (!theta_model.IsConstant()) {
      // A campaign with a time-varying boresight: the bound of each term.
      if (IsGeorefScenario(scenario))
        return UsageError(kName,
                          "--theta_model: expected a calibration scenario (markers), "
                          "found a geo-referencing one");
      if (v == 0)
        table << io::PlanThetaModelHeader(options, theta_model, column,
                                          FLAGS_target_rate_sd,
                                          FLAGS_target_orbital_sd_arcsec);
      ThetaModelBound bound;
      if (!BoundThetaModel(scenario, campaign, theta_model, options, &bound, &why)) {
        std::cerr << "boresight plan: " << prefix << why << "\n";
        return kExitBadData;
      }
      table << io::PlanThetaModelLine(shown_value, bound, FLAGS_target_rate_sd,
                                      FLAGS_target_orbital_sd_arcsec);
      continue;
    }
    const bool objects = IsGeorefScenario(scenario);
    const bool interior = !scenario.sigma_interior.isZero(0.0);
    if (v == 0) {
      georef = objects;
      interior_columns = interior;
      if (georef && !options.HasCalibrationFor(scenario))
        return UsageError(
            kName,
            "a geo-referencing scenario without markers needs the calibration "
            "before it: --row=NAME (a row whose --calibration.flagfile names it) "
            "or --plan_theta=known with --plan_focal=prior|known");
      if (georef && options.NeedsCalibration() && !options.calibration)
        calibration_label = "the same set's markers";
      table << (georef ? io::PlanObjectsHeader(options, calibration_label, FLAGS_row,
                                               row.scenario, column, FLAGS_target_sd_m)
                       : io::PlanThetaHeader(options, column, FLAGS_target_t3_arcsec,
                                             interior_columns));
    } else if (objects != georef) {
      return UsageError(kName, prefix + "expected every value of the sweep to be a " +
                                   (georef ? "geo-referencing" : "calibration") +
                                   " scenario");
    }
    // Without a sweep the one line is the row planned, or the base scenario.
    const std::string shown = !flag.empty() ? value : FLAGS_row.empty() ? "base" : FLAGS_row;
    if (georef) {
      io::PlanObjectLine line;
      line.value = shown;
      if (!BoundObjects(scenario, options, &line.bound, &why)) {
        std::cerr << "boresight plan: " << prefix << why << "\n";
        return kExitBadData;
      }
      table << io::PlanObjectsLine(line, FLAGS_target_sd_m);
      object_lines.push_back(std::move(line));
    } else {
      if (interior != interior_columns)
        return UsageError(kName, prefix + "expected every value of the sweep to " +
                                     (interior_columns ? "estimate" : "hold") +
                                     " the interior orientation, as the first does");
      ThetaBound bound;
      if (!BoundTheta(scenario, options, &bound, &why)) {
        std::cerr << "boresight plan: " << prefix << why << "\n";
        return kExitBadData;
      }
      table << io::PlanThetaLine(shown, bound, FLAGS_target_t3_arcsec);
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
      // The table the plot is of, by its flagfile's name (table3.flags: table3).
      std::string flagfile;
      gflags::GetCommandLineOption("flagfile", &flagfile);
      const std::string table = std::filesystem::path(flagfile).stem().string();
      const std::string title =
          (table.empty() ? std::string() : table + ": ") +
          "Cramer-Rao bound of the object sd" +
          (FLAGS_row.empty() ? std::string() : ", row " + FLAGS_row) + " (" +
          std::to_string(FLAGS_draws) + " draws)";
      ok = io::WriteTextFile(dir.path() + "/objects_bound.csv",
                             io::PlanObjectsCsv(object_lines), &error) &&
           io::WriteTextFile(dir.path() + "/object_sd.dat",
                             io::PlanObjectPlotData(object_lines), &error) &&
           io::WriteTextFile(
               dir.path() + "/object_sd.gp",
               io::PlanObjectPlotScript(title, column, FLAGS_target_sd_m),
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
    .flag_files = {"apps/cmd_plan.cc", "apps/scenario_flags.cc",
                   "apps/campaign_flags.cc"},
    .common_flags = {"seed", "out", "theta_model"},
    .run = RunPlan,
});

}  // namespace
}  // namespace boresight::app
