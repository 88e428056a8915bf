// The tool's stderr log: glog's lines of our own code, but not those of the Ceres library
// (its "Terminating: ...", "Linear solver failure ..." warnings precede and obscure the
// one-line refusal the command prints itself) unless -v or --minloglevel=0 asks for
// detail. Installed once by apps/main.cc after InitGoogleLogging.
#ifndef BORESIGHT_APPS_LOG_FILTER_H_
#define BORESIGHT_APPS_LOG_FILTER_H_

#include <string_view>

namespace boresight::app {

// Whether a message logged from `full_filename` (glog's __FILE__ of the LOG line) is the
// Ceres library's own: a path with a "ceres" folder ("./internal/ceres/...",
// "/usr/include/ceres/...").
bool IsCeresSource(std::string_view full_filename);

// Routes glog's output through a filter to stderr: glog itself keeps only FATAL (printed
// as it dies) and writes no log files; everything else reaches stderr through a sink
// that drops Ceres' messages unless FLAGS_v > 0 or FLAGS_minloglevel <= 0. With
// --logtostderr or --alsologtostderr given explicitly, glog prints everything as asked.
void InstallStderrLogFilter();

}  // namespace boresight::app

#endif  // BORESIGHT_APPS_LOG_FILTER_H_
