// BM_Calibrate/<solver>: one calibration run (observability check, then the solver, as
// `boresight calibrate` does it) on one simulated Table 1 set (2 images at +-2.5 deg, 2
// markers 2.8 km apart) and, as BM_Calibrate/table2/<solver>, one Table 2 set (12
// images from +25 to -25 deg). N_L as in the paper's tables: iterated 12, fuzzy 60.
// The set is simulated once, outside the timing; Ceres computes its covariance.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "ba/calib/calibrate.h"
#include "ba/calib/sightings.h"
#include "ba/sim/paper_scenarios.h"
#include "ba/sim/scenario.h"
#include "ba/sim/simulator.h"

namespace boresight {
namespace {

// The paper's scenarios (ba/sim/paper_scenarios.h), as the tests use them.
ScenarioOptions Table1() { return PaperTable1(); }
ScenarioOptions Table2() { return PaperTable2(); }

struct Case {
  ImageSet set;
  CalibrationData data;  // points into set
};

std::unique_ptr<Case> SimulateCase(const ScenarioOptions& scenario, std::string* error) {
  auto c = std::make_unique<Case>();
  if (!Simulate(scenario, /*seed=*/1, /*run=*/0, &c->set, error) ||
      !BuildCalibrationData(c->set, &c->data, error))
    return nullptr;
  return c;
}

void BM_Calibrate(benchmark::State& state, ScenarioOptions scenario, SolverKind solver) {
  std::string error;
  const std::unique_ptr<Case> c = SimulateCase(scenario, &error);
  if (!c) {
    state.SkipWithError(error.c_str());
    return;
  }
  CalibrateOptions options;
  options.solvers = {solver};
  options.iterated.iterations = 12;
  options.fuzzy.passes = 60;
  options.hold_unobservable = true;
  for (auto _ : state) {
    CalibrationRun run;
    if (!RunCalibration(c->data, options, &run, &error)) {
      state.SkipWithError(error.c_str());
      return;
    }
    benchmark::DoNotOptimize(run.results.front().cameras.front().theta_rad.data());
  }
}

const bool kRegistered = [] {
  for (SolverKind s : {SolverKind::kLinear, SolverKind::kIterated, SolverKind::kFuzzy,
                       SolverKind::kCeres}) {
    const std::string name = SolverName(s);
    benchmark::RegisterBenchmark(("BM_Calibrate/" + name).c_str(), BM_Calibrate, Table1(),
                                 s)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_Calibrate/table2/" + name).c_str(), BM_Calibrate,
                                 Table2(), s)
        ->Unit(benchmark::kMicrosecond);
  }
  return true;
}();

}  // namespace
}  // namespace boresight
