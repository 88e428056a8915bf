// Entry point of boresight_bench: glog quiet (Ceres logs every solve at INFO otherwise,
// which would be timed too), then the usual Google Benchmark flags
// (--benchmark_filter, --benchmark_repetitions, ...).
#include <benchmark/benchmark.h>
#include <glog/logging.h>

int main(int argc, char** argv) {
  FLAGS_minloglevel = 2;  // ERROR and above only
  google::InitGoogleLogging(argv[0]);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
