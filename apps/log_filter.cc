// A glog sink writing to stderr what glog would have written there itself, the same
// line format (LogSink::ToString), minus the Ceres library's messages by default. The
// filter is by source file because Ceres logs through the same glog as we do: its
// severity alone cannot tell "Terminating: ..." from our own warnings with counts.
#include "apps/log_filter.h"

#include <gflags/gflags.h>
#include <glog/logging.h>

#include <cstdio>
#include <string>

namespace boresight::app {
namespace {

class StderrFilterSink : public google::LogSink {
 public:
  void send(google::LogSeverity severity, const char* full_filename,
            const char* base_filename, int line, const google::LogMessageTime& time,
            const char* message, size_t message_len) override {
    // FATAL: glog prints it to stderr itself (stderrthreshold) before it aborts.
    if (severity >= google::GLOG_FATAL) return;
    const bool detail = FLAGS_v > 0 || FLAGS_minloglevel <= 0;
    if (!detail && IsCeresSource(full_filename)) return;
    const std::string text =
        ToString(severity, base_filename, line, time, message, message_len) + "\n";
    // One write per line, so that lines of concurrent threads do not interleave.
    std::fwrite(text.data(), 1, text.size(), stderr);
    std::fflush(stderr);
  }
};

}  // namespace

bool IsCeresSource(std::string_view full_filename) {
  return full_filename.find("/ceres/") != std::string_view::npos ||
         full_filename.rfind("ceres/", 0) == 0;
}

void InstallStderrLogFilter() {
  if (FLAGS_logtostderr || FLAGS_alsologtostderr) return;  // asked for glog's own output
  FLAGS_stderrthreshold = google::GLOG_FATAL;
  // No log files: stderr (through the sink) is the tool's only log.
  for (const google::LogSeverity s :
       {google::GLOG_INFO, google::GLOG_WARNING, google::GLOG_ERROR, google::GLOG_FATAL})
    google::SetLogDestination(s, "");
  static StderrFilterSink sink;  // lives as long as glog may call it
  google::AddLogSink(&sink);
}

}  // namespace boresight::app
