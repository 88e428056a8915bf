// The dense Schur step of the joint adjustment against the machine's arithmetic limit
// (issue "performance at campaign scale"; docs/performance.md):
// - BM_AdjustSchurStep/grid:N/step:S: `RunAdjustment` on scripts/scale.sh's campaign
//   (100 images from +25 to -25 deg, 20 markers 300 m apart, an N x N object grid over
//   6 km, every point in every image), once per benchmark iteration, with Ceres'
//   DENSE_SCHUR (step 0), the batched Schur step on one thread (1) or on two (2).
//   Counters: the linear solver's seconds per Levenberg-Marquardt iteration (for the
//   batched step: forming S, factorising it, back-substituting), the flops of the
//   Schur step by formula, and their rate. Each point k seen in n_k images updates the
//   reduced system by a rank-3 product on the m_k = c + 6 n_k columns it touches (c: the
//   camera's theta and focal columns; 6: an image's star-tracker and GPS corrections),
//   one triangle of it: 3 m_k^2 flops (a multiply-add is 2). The cheaper terms (each
//   point's 3x3 inverse, F^T F, the 604-column Cholesky) are left out, so the rate is a
//   lower bound of what the step does per second.
// - BM_BlockedProduct/m:604/k:K: an Eigen product C -= A A^T of A (m x k), m the reduced
//   system's columns and k = 3 x a batch of points, the shape a batched Schur step
//   would run: 2 m^2 k flops, one thread as adjust's solve.
// Their ratio, in one run, is how far the step is from the product's rate.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "ba/georef/adjust.h"
#include "ba/model/units.h"
#include "ba/sim/scenario.h"
#include "ba/sim/simulator.h"

namespace boresight {
namespace {

ScenarioOptions ScaleCampaign(int grid) {
  ScenarioOptions o;
  o.pitches_rad.clear();
  for (int k = 0; k < 100; ++k)
    o.pitches_rad.push_back((25.0 - 50.0 * k / 99.0) * kDegToRad);
  o.n_markers = 20;
  o.marker_separation_m = 300.0;
  o.object_grid_n = grid;
  o.object_grid_side_m = 6000.0;
  return o;
}

// 3 m_k^2 summed over the points the adjustment estimates (control and object).
double SchurFlopsPerIteration(const ImageSet& set, int reduced_columns) {
  const int images = static_cast<int>(set.images.size());
  const int camera_columns = reduced_columns - 6 * images;
  std::vector<std::vector<bool>> seen(set.points.size(),
                                      std::vector<bool>(images, false));
  for (const Observation& o : set.observations) seen[o.point][o.image] = true;
  double flops = 0.0;
  for (size_t k = 0; k < set.points.size(); ++k) {
    if (set.points[k].role == PointRole::kCheck) continue;
    int n = 0;
    for (bool s : seen[k]) n += s;
    if (n == 0) continue;
    const double m = camera_columns + 6.0 * n;
    flops += 3.0 * m * m;
  }
  return flops;
}

void BM_AdjustSchurStep(benchmark::State& state) {
  ImageSet set;
  SimulationReport report;
  std::string error;
  if (!Simulate(ScaleCampaign(static_cast<int>(state.range(0))), 1, 0, &set, &error,
                &report)) {
    state.SkipWithError(error.c_str());
    return;
  }
  AdjustOptions options;
  options.solver.batched_schur = state.range(1) > 0;
  options.solver.schur_threads = state.range(1) > 1 ? 2 : 1;
  AdjustResult result;
  for (auto _ : state) {
    if (!RunAdjustment(set, options, &result, &error)) {
      state.SkipWithError(error.c_str());
      return;
    }
  }
  const double iterations = std::max(1, result.calibration.iterations);
  const double seconds = result.timings.linear_solver_seconds / iterations;
  const double flops = SchurFlopsPerIteration(set, result.reduced_columns);
  state.counters["observations"] = static_cast<double>(set.observations.size());
  state.counters["reduced_columns"] = result.reduced_columns;
  state.counters["linear_s_per_iter"] = seconds;
  state.counters["schur_gflop_per_iter"] = flops * 1e-9;
  state.counters["schur_gflops"] = flops * 1e-9 / seconds;
}
BENCHMARK(BM_AdjustSchurStep)
    ->ArgNames({"grid", "step"})
    ->ArgsProduct({{10, 34}, {0, 1, 2}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

void BM_BlockedProduct(benchmark::State& state) {
  const Eigen::Index m = state.range(0), k = state.range(1);
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(m, k);
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(m, m);
  for (auto _ : state) {
    c.noalias() -= a * a.transpose();
    benchmark::DoNotOptimize(c.data());
    benchmark::ClobberMemory();
  }
  state.counters["gflops"] = benchmark::Counter(
      2.0 * m * m * k * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_BlockedProduct)->ArgNames({"m", "k"})->Args({604, 3})->Args({604, 192});

}  // namespace
}  // namespace boresight
