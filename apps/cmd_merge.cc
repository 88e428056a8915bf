// `boresight merge --inputs=DIR1,DIR2,... --out=DIR`: combines the shards of one
// experiment (boresight experiment --shard=K/N) into exactly the files the unsharded
// experiment writes. The shards must have identical config.flags, the same N, every K
// once, and every run of their shard; the configuration is read back from config.flags
// and the report is rebuilt by the experiment command's own code from the records.
#include <gflags/gflags.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "apps/command.h"
#include "apps/common_flags.h"
#include "ba/experiment/series.h"
#include "io/experiment_io.h"

DECLARE_string(shard);  // cmd_experiment.cc
DECLARE_int32(runs);    // cmd_experiment.cc

DEFINE_string(inputs, "", "comma list of shard directories written by experiment --shard");

namespace boresight::app {

// Defined in cmd_experiment.cc (the command files are the app's only translation units).
using RecordLoader = std::function<bool(const std::vector<std::string>& row_names,
                                        std::vector<RunRecord>* records, std::string* error,
                                        bool* bad_data)>;
int ExperimentMain(const std::string& command, const RecordLoader& loader);

namespace {

constexpr char kName[] = "merge";

bool ReadWhole(const std::string& path, std::string* text, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": expected a file of an experiment shard, found nothing readable";
    return false;
  }
  std::ostringstream s;
  s << in.rdbuf();
  *text = s.str();
  return true;
}

int RunMerge() {
  if (FLAGS_inputs.empty()) return UsageError(kName, "missing --inputs=DIR1,DIR2,...");
  std::vector<std::string> inputs;
  std::stringstream in(FLAGS_inputs);
  for (std::string d; std::getline(in, d, ',');)
    if (!d.empty()) inputs.push_back(d);
  std::string config, error;
  std::vector<std::pair<int, int>> shards;  // (K, N) per input
  for (size_t i = 0; i < inputs.size(); ++i) {
    std::string c, s;
    if (!ReadWhole(inputs[i] + "/config.flags", &c, &error) ||
        !ReadWhole(inputs[i] + "/shard.txt", &s, &error)) {
      std::cerr << error << "\n";
      return kExitBadData;
    }
    if (i == 0) config = c;
    if (c != config) {
      std::cerr << inputs[i] << "/config.flags: expected the configuration of "
                << inputs[0] << "/config.flags, found a different one (not shards of one "
                << "experiment)\n";
      return kExitBadData;
    }
    int k = 0, n = 0;
    if (std::sscanf(s.c_str(), "%d/%d", &k, &n) != 2 || n < 1 || k < 1 || k > n) {
      std::cerr << inputs[i] << "/shard.txt: expected K/N, found '" << s << "'\n";
      return kExitBadData;
    }
    shards.emplace_back(k, n);
  }
  const int n = shards.front().second;
  std::set<int> seen;
  for (size_t i = 0; i < shards.size(); ++i) {
    if (shards[i].second != n || !seen.insert(shards[i].first).second) {
      std::cerr << inputs[i] << "/shard.txt: expected a new shard K of N = " << n << ", found "
                << shards[i].first << "/" << shards[i].second << "\n";
      return kExitBadData;
    }
  }
  if (static_cast<int>(seen.size()) != n) {
    std::cerr << "boresight merge: expected all " << n << " shards, found " << seen.size()
              << "\n";
    return kExitBadData;
  }
  // The experiment's own flags, as the shards ran them; --out stays the merge's.
  const std::string out = FLAGS_out;
  if (!gflags::ReadFlagsFromString(config, "boresight", /*errors_are_fatal=*/false)) {
    std::cerr << inputs[0] << "/config.flags: expected flags of this boresight, found some "
              << "it does not know\n";
    return kExitBadData;
  }
  FLAGS_out = out;
  FLAGS_shard = "";
  auto loader = [&](const std::vector<std::string>& row_names, std::vector<RunRecord>* records,
                    std::string* err, bool* bad_data) {
    *bad_data = true;
    std::set<std::pair<int, int>> keys;
    for (size_t i = 0; i < inputs.size(); ++i) {
      std::vector<RunRecord> part;
      if (!io::ReadRunsCsv(inputs[i] + "/runs.csv", row_names, &part, err)) return false;
      for (const RunRecord& r : part) {
        if (r.run >= FLAGS_runs || r.run % n != shards[i].first - 1 ||
            !keys.emplace(r.row, r.run).second) {
          *err = inputs[i] + "/runs.csv: row " + row_names[r.row] + " run " +
                 std::to_string(r.run) + ": expected a run of shard " +
                 std::to_string(shards[i].first) + "/" + std::to_string(n) + " seen once";
          return false;
        }
        records->push_back(r);
      }
    }
    if (keys.size() != row_names.size() * static_cast<size_t>(FLAGS_runs)) {
      *err = "expected " + std::to_string(row_names.size() * FLAGS_runs) +
             " records (rows x runs), found " + std::to_string(keys.size());
      return false;
    }
    std::sort(records->begin(), records->end(), [](const RunRecord& a, const RunRecord& b) {
      return a.row != b.row ? a.row < b.row : a.run < b.run;
    });
    return true;
  };
  return ExperimentMain(kName, loader);
}

const Registrar kRegistrar({
    .name = kName,
    .summary = "combine experiment shards (--shard=K/N) into the unsharded result",
    .usage = "boresight merge --inputs=DIR1,DIR2,... --out=DIR",
    .flag_files = {"apps/cmd_merge.cc"},
    .common_flags = {"out"},
    .run = RunMerge,
});

}  // namespace
}  // namespace boresight::app
