// `boresight campaign --flagfile=F --theta_model=M --runs=N --out=DIR`: a Monte-Carlo
// series of a calibration campaign with a time-varying boresight (ba/experiment/
// theta_model_series.h): the scenario and campaign flags of `simulate`, the estimated
// --theta_model of `calibrate` and its nuisance switches. Writes table.md (each term's
// Monte-Carlo sd against its reported sd and its Cramer-Rao bound, the NEES, the
// model-choice counts with --model_choice) and runs.csv; a NEES outside its 99 %
// interval is said on stderr.
#include <gflags/gflags.h>

#include <iostream>
#include <string>
#include <thread>

#include "apps/calibration_flags.h"
#include "apps/campaign_flags.h"
#include "apps/command.h"
#include "apps/common_flags.h"
#include "apps/scenario_flags.h"
#include "ba/experiment/theta_model_series.h"
#include "io/output_dir.h"
#include "io/text_file.h"
#include "io/theta_model_series_io.h"

DECLARE_int32(runs);
DECLARE_string(theta_model);
DECLARE_double(model_alpha);
DEFINE_bool(
    model_choice, false,
    "campaign: also make the nested models' likelihood-ratio test in every run and "
    "count the model it picks");

namespace boresight::app {
namespace {

constexpr char kName[] = "campaign";

int RunCampaign() {
  if (FLAGS_out.empty()) return UsageError(kName, "--out=DIR is required");
  ThetaModelSeriesOptions o;
  std::string why;
  bool bad_data = false;
  if (!ScenarioFromFlags(&o.scenario, &why, &bad_data)) {
    if (!bad_data) return UsageError(kName, why);
    std::cerr << why << "\n";
    return kExitBadData;
  }
  if (!CampaignFromFlags(&o.campaign, &why)) return UsageError(kName, why);
  if (!ParseThetaModel(FLAGS_theta_model, &o.ceres.theta_model, &why))
    return UsageError(kName, "--theta_model: " + why);
  if (o.ceres.theta_model.IsConstant())
    return UsageError(kName,
                      "--theta_model: expected the model to estimate (drift, "
                      "orbital:K or drift+orbital:K), found constant");
  NuisanceFromFlags(&o.ceres);
  o.runs = FLAGS_runs;
  o.seed = FLAGS_seed;
  o.threads = FLAGS_threads > 0
                  ? FLAGS_threads
                  : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  o.model_choice = FLAGS_model_choice;
  o.alpha = FLAGS_model_alpha;
  if (!o.IsValid(&why)) return UsageError(kName, why);
  std::vector<ThetaModelRun> runs;
  if (!RunThetaModelSeries(o, &runs, &why)) {
    std::cerr << "boresight campaign: " << why << "\n";
    return kExitBadData;
  }
  const ThetaModelSeriesSummary s = SummariseThetaModelSeries(o, runs);
  const std::string table = io::ThetaModelSeriesTable(o, s);
  io::OutputDir dir;
  std::string error;
  if (!dir.Open(FLAGS_out, &error) ||
      !io::WriteTextFile(dir.path() + "/table.md", table, &error) ||
      !io::WriteThetaModelRunsCsv(s, runs, dir.path() + "/runs.csv", &error) ||
      !dir.Commit(&error)) {
    std::cerr << "boresight campaign: " << error << "\n";
    return kExitBadData;
  }
  if (!(s.nees_mean >= s.nees_lo99 && s.nees_mean <= s.nees_hi99))
    std::cerr << "boresight campaign: warning: the mean NEES " << s.nees_mean
              << " is outside its 99 % interval [" << s.nees_lo99 << ", " << s.nees_hi99
              << "]: the reported covariance does not describe the scatter\n";
  std::cout << table;
  std::cout << "wrote " << FLAGS_out << "/{table.md,runs.csv}\n";
  return kExitOk;
}

const Registrar kRegistrar({
    .name = kName,
    .summary = "Monte-Carlo series of a campaign with a time-varying boresight (terms "
               "against their bound, NEES, model choice)",
    .usage = "boresight campaign --flagfile=F --theta_model=M --campaign_passes=N "
             "--campaign_days=D --runs=R --out=DIR",
    .flag_files = {"apps/cmd_campaign.cc", "apps/scenario_flags.cc",
                   "apps/campaign_flags.cc"},
    .common_flags = {"out", "seed", "threads", "runs", "theta_model", "model_alpha",
                     "estimate_points", "estimate_attitudes", "estimate_positions",
                     "estimate_focal", "correlate_star_tracker", "max_iterations"},
    .run = RunCampaign,
});

}  // namespace
}  // namespace boresight::app
