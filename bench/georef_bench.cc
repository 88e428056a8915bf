// BM_SingleImage/<method>: one object located from one image (the paper's Table 4
// geometry: one image at +2.5 deg of a 4 x 4 object grid, true calibration), by
// closed_form (line / ellipsoid intersection), fuzzy (eqs. 4-5, 50,000 passes, from the
// sub-satellite point as RunGeoref starts it) and ceres (collinearity + height prior,
// started at the closed form as RunGeoref does, so its time includes the closed form).
// Covariances are off: every method shares that step in RunGeoref.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "ba/geometry/wgs84.h"
#include "ba/georef/georef.h"
#include "ba/georef/line_of_sight.h"
#include "ba/georef/locate.h"
#include "ba/sim/scenario.h"
#include "ba/sim/simulator.h"

namespace boresight {
namespace {

struct Case {
  ImageSet set;
  SimulationReport report;
  GeorefContext context;  // points into set
  LineOfSight line;       // of observation 0
  Eigen::Vector3d rough;  // the sub-satellite point of the image, h = 0
};

std::unique_ptr<Case> SimulateCase(std::string* error) {
  ScenarioOptions o;
  o.n_markers = 0;
  o.object_grid_n = 4;
  o.aim = AimMode::kObject;
  o.aim_object = 7;
  o.pitches_rad = {2.5 * kDegToRad};
  auto c = std::make_unique<Case>();
  if (!Simulate(o, /*seed=*/1, /*run=*/0, &c->set, error, &c->report)) return nullptr;
  std::vector<CameraCalibrationInput> cal(c->set.cameras.size());
  for (CameraCalibrationInput& k : cal) {
    k.theta_rad = c->report.truth.theta_rad;
    k.focal_m = c->report.truth.focal_m;
  }
  if (!MakeGeorefContext(c->set, cal, &c->context, error)) return nullptr;
  if (!MakeLineOfSight(c->set, c->context.exposures, c->context.calibration, 0, &c->line,
                       error))
    return nullptr;
  Geodetic nadir = GeodeticFromEcef(c->context.exposures[0].position_m);
  nadir.h_m = 0.0;
  c->rough = EcefFromGeodetic(nadir);
  return c;
}

void BM_SingleImage(benchmark::State& state, SingleSolver method) {
  std::string error;
  const std::unique_ptr<Case> c = SimulateCase(&error);
  if (!c) {
    state.SkipWithError(error.c_str());
    return;
  }
  FuzzySingleOptions fuzzy;
  fuzzy.passes = 50000;
  LocateOptions locate;
  locate.compute_covariance = false;
  for (auto _ : state) {
    Eigen::Vector3d x;
    bool ok = IntersectSurface(c->line, 0.0, &x, &error);
    if (ok && method == SingleSolver::kFuzzy) {
      FuzzySingleResult r;
      ok = FuzzySingleImage(c->line, 0.0, c->rough, fuzzy, &r, &error);
      x = r.point_m;
    } else if (ok && method == SingleSolver::kCeres) {
      PointSolution s;
      ok =
          LocatePoint(c->context, {0}, HeightConstraint{0.0, 1.0}, x, locate, &s, &error);
      x = s.position_m;
    }
    if (!ok) {
      state.SkipWithError(error.c_str());
      return;
    }
    benchmark::DoNotOptimize(x.data());
  }
}

const bool kRegistered = [] {
  for (SingleSolver m :
       {SingleSolver::kFuzzy, SingleSolver::kCeres, SingleSolver::kClosedForm})
    benchmark::RegisterBenchmark(
        (std::string("BM_SingleImage/") + SingleSolverName(m)).c_str(), BM_SingleImage, m)
        ->Unit(benchmark::kMicrosecond);
  return true;
}();

}  // namespace
}  // namespace boresight
