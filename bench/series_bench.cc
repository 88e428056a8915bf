// BM_Series/threads:<n>: one 100-run Table 1 series (row 60A: N_L = 60, every error
// source; each run simulates, solves with the fuzzy observer, iterated least squares and
// Ceres with its covariance, and computes the Cramer-Rao bound) on 1 thread and on all
// hardware threads. Wall time is what counts here (UseRealTime).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>
#include <thread>
#include <vector>

#include "ba/experiment/series.h"

namespace boresight {
namespace {

void BM_Series(benchmark::State& state) {
  SeriesRow row;
  row.name = "60A";
  row.n_l = 60;
  row.scenario_key = "table1";
  SeriesOptions options;
  options.runs = 100;
  options.seed = 1;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    std::vector<RunRecord> records;
    std::string error;
    if (!RunSeries({row}, options, &records, &error)) {
      state.SkipWithError(error.c_str());
      return;
    }
    benchmark::DoNotOptimize(records.data());
  }
  state.counters["runs_per_s"] =
      benchmark::Counter(static_cast<double>(options.runs), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Series)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(static_cast<int>(std::max(2u, std::thread::hardware_concurrency())))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
}  // namespace boresight
