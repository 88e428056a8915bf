// `boresight plan --flagfile=F [--sweep=flag:v1,v2,...] [--draws=20]`: the Cramer-Rao
// bound of the boresight angles without Monte Carlo (ba/stats/cramer_rao.h): the Fisher
// information of the calibration's own residuals and priors at the truth of the
// scenario. The truth includes the random pointing error and true angles, so the bound
// is averaged (as variances) over --draws geometries, streams (seed, 0..draws-1); no
// estimate is computed. A sweep prints one line per value of one scenario flag.
#include <gflags/gflags.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "apps/command.h"
#include "apps/common_flags.h"
#include "apps/scenario_flags.h"
#include "ba/calib/sightings.h"
#include "ba/model/units.h"
#include "ba/sim/simulator.h"
#include "ba/stats/cramer_rao.h"

DEFINE_string(sweep, "",
              "flag:v1,v2,... a scenario flag and its values (use ';' between values that "
              "contain commas, e.g. pitches_deg:2.5,-2.5;25,-25)");
DEFINE_int32(draws, 20, "geometries (pointing error, true angles) the bound is averaged over");
DEFINE_double(target_t3_arcsec, 0.0, "> 0: mark the lines whose bound on t3 is below this");
DEFINE_bool(plan_nuisance, true,
            "bound with the nuisance (attitude, GPS, markers, focal) unknown with its "
            "prior, as Ceres estimates it; false: nuisance known exactly");

namespace boresight::app {
namespace {

constexpr char kName[] = "plan";

struct Bound {
  Eigen::Vector3d sd_rad = Eigen::Vector3d::Zero();
  int images = 0, sightings = 0;
};

// False with *error (bad data) when a draw cannot be simulated or the information is
// singular (an unobservable layout).
bool BoundOf(const ScenarioOptions& scenario, Bound* bound, std::string* error) {
  CeresCalibrationOptions model;
  model.estimate_attitudes = model.estimate_positions = model.estimate_points =
      model.estimate_focal = FLAGS_plan_nuisance;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int k = 0; k < FLAGS_draws; ++k) {
    ImageSet set;
    SimulationReport report;
    CalibrationData data;
    std::vector<Eigen::Matrix3d> cov;
    if (!Simulate(scenario, FLAGS_seed, k, &set, error, &report) ||
        !BuildCalibrationData(set, &data, error) ||
        !CramerRaoTheta(data, model, TruthOfSimulation(data, report.truth), &cov, error) ||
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

int RunPlan() {
  if (FLAGS_draws < 1) return UsageError(kName, "--draws: expected >= 1");
  std::string flag;
  std::vector<std::string> values = {""};
  if (!FLAGS_sweep.empty()) {
    const size_t colon = FLAGS_sweep.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == FLAGS_sweep.size())
      return UsageError(kName, "--sweep: expected flag:v1,v2,..., found '" + FLAGS_sweep + "'");
    flag = FLAGS_sweep.substr(0, colon);
    gflags::CommandLineFlagInfo info;
    if (!gflags::GetCommandLineFlagInfo(flag.c_str(), &info) ||
        info.filename.find("apps/scenario_flags.cc") == std::string::npos)
      return UsageError(kName, "--sweep: expected a scenario flag (boresight simulate --help), "
                               "found '" + flag + "'");
    const std::string list = FLAGS_sweep.substr(colon + 1);
    const char sep = list.find(';') != std::string::npos ? ';' : ',';
    values.clear();
    std::stringstream in(list);
    for (std::string v; std::getline(in, v, sep);) values.push_back(v);
  }
  std::cout << "## Cramer-Rao bound of the boresight angles, arcsec (1 sigma)\n\n"
            << "Model: the calibration's collinearity residuals and priors at the truth, "
            << "nuisance " << (FLAGS_plan_nuisance ? "unknown with its prior" : "known exactly")
            << "; every whitened residual N(0, 1), pixel rounding as a Gaussian of variance "
               "p^2/12; averaged as variances over "
            << FLAGS_draws << " geometries (seed " << FLAGS_seed << ").\n\n";
  std::cout << "| " << (flag.empty() ? "scenario" : "--" + flag)
            << " | images | sightings | sd t1 | sd t2 | sd t3 |"
            << (FLAGS_target_t3_arcsec > 0 ? " t3 below target |" : "") << "\n|---|---|---|---|---|---|"
            << (FLAGS_target_t3_arcsec > 0 ? "---|" : "") << "\n";
  for (const std::string& value : values) {
    gflags::FlagSaver saver;
    if (!flag.empty() && gflags::SetCommandLineOption(flag.c_str(), value.c_str()).empty())
      return UsageError(kName, "--sweep: expected a valid value of --" + flag + ", found '" +
                                   value + "'");
    ScenarioOptions scenario;
    std::string why;
    bool bad_data = false;
    if (!ScenarioFromFlags(&scenario, &why, &bad_data)) {
      if (bad_data) {
        std::cerr << why << "\n";
        return kExitBadData;
      }
      return UsageError(kName, (flag.empty() ? "" : "--" + flag + "=" + value + ": ") + why);
    }
    Bound b;
    if (!BoundOf(scenario, &b, &why)) {
      std::cerr << "boresight plan: " << (flag.empty() ? "" : "--" + flag + "=" + value + ": ")
                << why << "\n";
      return kExitBadData;
    }
    char line[256];
    const Eigen::Vector3d sd = b.sd_rad * kRadToArcsec;
    std::snprintf(line, sizeof(line), "| %s | %d | %d | %.3g | %.3g | %.3g |",
                  flag.empty() ? "base" : value.c_str(), b.images, b.sightings, sd[0], sd[1],
                  sd[2]);
    std::cout << line;
    if (FLAGS_target_t3_arcsec > 0) std::cout << (sd[2] < FLAGS_target_t3_arcsec ? " yes |" : " no |");
    std::cout << "\n";
  }
  return kExitOk;
}

const Registrar kRegistrar({
    .name = kName,
    .summary = "Cramer-Rao bound of the boresight angles for a planned campaign (no Monte Carlo)",
    .usage = "boresight plan --flagfile=F [--sweep=flag:v1,v2,...] [--draws=20]",
    .flag_files = {"apps/cmd_plan.cc", "apps/scenario_flags.cc"},
    .common_flags = {"seed"},
    .run = RunPlan,
});

}  // namespace
}  // namespace boresight::app
