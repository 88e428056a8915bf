// `boresight experiment --flagfile=data/experiments/tableN.flags --out=DIR [--runs=100]
// [--threads=0] [--shard=K/N] [--error_source=all|only:...]`: the Monte-Carlo series of a
// paper table (ba/experiment/series.h), one row per line of the rows file
// (data/experiments/tableN.rows: NAME N_L [--scenario_flag=value ...]) beside the
// paper's values. Writes table.md (also printed), summary.csv, runs.csv, objects.csv,
// objects_summary.csv, experiment.json, config.flags, shard.txt, t3_sd.{dat,gp[,png]}
// and, with geo-referencing rows, the objects' error ellipses ellipses.{dat,gp} (+ one
// ellipses_<row>_<solver>.png each) into --out, atomically.
//
// Geo-referencing rows (Tables 3-4) name the calibration before them in the rows file:
// --calibration.flagfile=FILE (relative to the rows file's folder) is the calibration
// scenario, --calibration.NAME=value overrides one of its scenario flags; the row's
// other flags override the flagfile's scenario, which is what is geo-referenced.
//
// This file parses the flags and the rows file into data (SeriesRow per row, read by
// apps/row_flags.h; SeriesOptions), hands them to ba/experiment (experiment_rows.h: the
// error budget, the summaries, the objects' truth; series.h: the runs) and writes
// through io/.
#include <gflags/gflags.h>
#include <glog/logging.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "apps/calibration_flags.h"
#include "apps/command.h"
#include "apps/common_flags.h"
#include "apps/row_flags.h"
#include "apps/scenario_flags.h"
#include "ba/experiment/error_source.h"
#include "ba/experiment/experiment_rows.h"
#include "ba/experiment/series.h"
#include "ba/model/units.h"
#include "ba/sim/scenario.h"
#include "boresight/version.h"
#include "io/ellipse_plot.h"
#include "io/experiment_io.h"
#include "io/gnuplot_runner.h"
#include "io/output_dir.h"
#include "io/text_file.h"

DEFINE_string(rows, "",
              "rows file (NAME N_L [--scenario_flag=value ...] per line); empty = the "
              "--flagfile with .flags replaced by .rows");
DEFINE_string(paper, "",
              "the paper's table (CSV: row, sigma1..3_arcsec[, m1..3_arcsec]); empty = "
              "../paper/<name>.csv beside the flagfile's folder; 'none' = no paper column");
DEFINE_int32(runs, 100, "runs per row (>= 1); run k uses the random streams (seed, k)");
DEFINE_string(shard, "",
              "K/N: compute only runs k with k mod N = K-1 (combine with boresight merge)");
DEFINE_string(error_source, "all",
              "all | only:star | only:gps | only:resolution | only:markers | only:focal | "
              "only:linearisation (the paper's error budget, one source at a time)");
DEFINE_string(only_rows, "", "comma list of row names to run (empty = every row)");
DEFINE_int32(georef_fuzzy_passes, 0,
             "single-image geo-referencing rows: also locate with the paper's eqs. (4)-(5) and "
             "the fuzzy observer, this many passes (the paper: 50000); 0 = Ceres only");
DEFINE_string(progress, "auto",
              "progress line on stderr: auto (when stderr is a terminal) | never");


namespace boresight::app {

// Records of a finished series, for `merge`: given the row names, fills the records.
using RecordLoader = std::function<bool(const std::vector<std::string>& row_names,
                                        std::vector<RunRecord>* records, std::string* error,
                                        bool* bad_data)>;
// The experiment command's body; with a loader (merge) no run is computed.
int ExperimentMain(const std::string& command, const RecordLoader& loader);

namespace {

constexpr char kName[] = "experiment";
// experiment.json's "version": project(VERSION) of the build, as `boresight --version`.
constexpr char kVersion[] = "boresight " BORESIGHT_VERSION;

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string Absolute(const std::string& path) {
  std::error_code ec;
  const auto p = std::filesystem::absolute(path, ec);
  return ec ? path : p.lexically_normal().string();
}

// Every flag of the experiment that affects its numbers, as a flagfile: `merge` reads
// it back, and shards of one experiment must have identical ones.
std::string ConfigFlags(const std::string& rows, const std::string& paper) {
  std::vector<gflags::CommandLineFlagInfo> all;
  gflags::GetAllFlags(&all);
  std::ostringstream out;
  out << "# Configuration of a boresight experiment (read back by boresight merge).\n";
  for (const auto& f : all)
    if (EndsWith(f.filename, "apps/scenario_flags.cc"))
      out << "--" << f.name << "=" << f.current_value << "\n";
  out << "--rows=" << rows << "\n--paper=" << paper << "\n--runs=" << FLAGS_runs
      << "\n--seed=" << FLAGS_seed << "\n--error_source=" << FLAGS_error_source
      << "\n--only_rows=" << FLAGS_only_rows
      << "\n--georef_fuzzy_passes=" << FLAGS_georef_fuzzy_passes << "\n";
  // The solver options of calibrate that an experiment honours.
  for (const char* name : {"fuzzy_gain", "fuzzy_order", "fuzzy_s0_arcmin", "fuzzy_r_rad",
                           "fuzzy_lambda", "fuzzy_eps", "estimate_points", "estimate_attitudes",
                           "estimate_positions", "estimate_focal", "max_iterations"}) {
    std::string value;
    gflags::GetCommandLineOption(name, &value);
    out << "--" << name << "=" << value << "\n";
  }
  // Written only when off, so that the files of the experiments before it stay as they
  // were (merge reads a missing line as the default).
  if (!FLAGS_correlate_star_tracker) out << "--correlate_star_tracker=false\n";
  return out.str();
}

std::vector<std::pair<std::string, std::string>> AllFlagValues() {
  std::vector<gflags::CommandLineFlagInfo> all;
  gflags::GetAllFlags(&all);
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& f : all)
    if (f.filename.find("apps/") != std::string::npos || f.name == "flagfile")
      out.emplace_back(f.name, f.current_value);
  return out;
}

bool ParseShard(const std::string& text, int* k, int* n) {
  *k = 1;
  *n = 1;
  if (text.empty()) return true;
  char tail = 0;
  return std::sscanf(text.c_str(), "%d/%d%c", k, n, &tail) == 2 && *n >= 1 && *k >= 1 &&
         *k <= *n;
}

class Progress {
 public:
  explicit Progress(bool enabled) : enabled_(enabled), start_(Clock::now()) {}
  ~Progress() {
    if (shown_) std::cerr << "\n";
  }
  void operator()(int done, int total) {
    if (!enabled_) return;
    const double t = std::chrono::duration<double>(Clock::now() - start_).count();
    if (t < 2.0 && !shown_) return;  // short series stay quiet
    const double rate = done / std::max(t, 1e-9);
    const double left = rate > 0 ? (total - done) / rate : 0.0;
    std::fprintf(stderr, "\rexperiment: %d/%d runs, %.1f runs/s, %.0f s left   ", done, total,
                 rate, left);
    std::fflush(stderr);
    shown_ = true;
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  bool shown_ = false;
  Clock::time_point start_;
};

std::string FlagfileValue() {
  std::string value;
  gflags::GetCommandLineOption("flagfile", &value);
  return value;
}

// The calibrate flags an experiment honours; the others (N_L comes from the rows file)
// must stay at their defaults.
bool SolverOptionsFromFlags(SeriesOptions* o, std::string* why) {
  for (const char* name : {"solver", "iterations", "fuzzy_passes", "hold", "hold_unobservable",
                           "trace", "model", "robust", "robust_scale_px", "max_condition",
                           "max_sd_arcsec"}) {
    gflags::CommandLineFlagInfo info;
    if (gflags::GetCommandLineFlagInfo(name, &info) && !info.is_default) {
      *why = std::string("--") + name +
             " does not apply to an experiment (N_L comes from the rows file; every solver "
             "runs)";
      return false;
    }
  }
  if (!FuzzyOptionsFromFlags(&o->fuzzy, why)) return false;
  NuisanceFromFlags(&o->ceres);
  return true;
}


}  // namespace

int ExperimentMain(const std::string& command, const RecordLoader& loader) {
  if (FLAGS_out.empty()) return UsageError(command, "missing --out=DIR");
  std::error_code ec;
  if (std::filesystem::exists(FLAGS_out, ec))
    return UsageError(command, "--out: expected a directory that does not exist yet, found " +
                                   FLAGS_out);
  const std::string flagfile = FlagfileValue();
  std::string rows_path = FLAGS_rows;
  if (rows_path.empty()) {
    if (!EndsWith(flagfile, ".flags"))
      return UsageError(command, "expected --flagfile=....flags (its .rows file names the "
                                 "rows) or --rows=FILE");
    rows_path = flagfile.substr(0, flagfile.size() - 6) + ".rows";
  }
  std::string paper_path = FLAGS_paper;
  if (paper_path.empty() && EndsWith(flagfile, ".flags")) {
    const std::filesystem::path f(flagfile);
    paper_path = (f.parent_path() / ".." / "paper" / f.stem()).string() + ".csv";
    if (!std::filesystem::exists(paper_path, ec)) paper_path = "none";
  }
  if (paper_path.empty()) paper_path = "none";
  ErrorSource source;
  if (!ParseErrorSource(FLAGS_error_source, &source))
    return UsageError(command, "--error_source: expected all or only:star|gps|resolution|"
                               "markers|focal|linearisation, found '" + FLAGS_error_source + "'");
  int shard_k, shard_n;
  if (!ParseShard(FLAGS_shard, &shard_k, &shard_n))
    return UsageError(command, "--shard: expected K/N with 1 <= K <= N, found '" + FLAGS_shard + "'");
  // --runs and --threads are within their ranges (apps/flag_ranges.cc).
  if (FLAGS_progress != "auto" && FLAGS_progress != "never")
    return UsageError(command, "--progress: expected auto|never, found '" + FLAGS_progress + "'");

  std::vector<io::RowSpec> specs;
  std::string error;
  if (!io::ReadRowsFile(rows_path, &specs, &error)) {
    std::cerr << error << "\n";
    return kExitBadData;
  }
  if (!FLAGS_only_rows.empty()) {
    std::set<std::string> wanted;
    std::stringstream in(FLAGS_only_rows);
    for (std::string name; std::getline(in, name, ',');) wanted.insert(name);
    std::vector<io::RowSpec> kept;
    for (const io::RowSpec& r : specs)
      if (wanted.erase(r.name)) kept.push_back(r);
    if (!wanted.empty())
      return UsageError(command, "--only_rows: no row '" + *wanted.begin() + "' in " + rows_path);
    specs = kept;
  }
  // Every run's record of every row is held until the summaries are written (about half
  // a kB each, more with objects): a series that could not fit is refused before it
  // starts. A shard holds only its runs; merge holds them all.
  {
    constexpr long long kMaxRecords = 1000000;
    const long long runs = loader ? FLAGS_runs
                           : FLAGS_runs >= shard_k
                               ? (FLAGS_runs - shard_k) / shard_n + 1
                               : 0;
    const long long records = runs * static_cast<long long>(specs.size());
    if (records > kMaxRecords)
      return UsageError(command, "--runs: expected at most " + std::to_string(kMaxRecords) +
                                     " runs in all (each one's record is kept in memory), "
                                     "found " + std::to_string(runs) + " x " +
                                     std::to_string(specs.size()) + " rows = " +
                                     std::to_string(records) +
                                     " (use --shard=K/N or fewer --runs)");
  }
  ScenarioOptions base;
  std::string why;
  bool bad_data = false;
  if (!ScenarioFromFlags(&base, &why, &bad_data)) {
    if (bad_data) {
      std::cerr << why << "\n";
      return kExitBadData;
    }
    return UsageError(command, why);
  }
  // The rows as data, read once; the error budget applies to them below (ba/experiment).
  std::vector<SeriesRow> rows;
  if (!SeriesRowsFromFlags(command, specs, rows_path, &rows, &error)) {
    std::cerr << error << "\n";
    return kExitBadData;
  }
  io::ExperimentReport report;
  for (const SeriesRow& row : rows) {
    report.row_names.push_back(row.name);
    report.n_l.push_back(row.n_l);
    report.row_flags.push_back(row.scenario_key);  // the row's flags as written
  }
  std::map<std::string, io::PaperRow> paper;
  if (paper_path != "none" && !io::ReadPaperTable(paper_path, &paper, &error)) {
    std::cerr << error << "\n";
    return kExitBadData;
  }
  for (const std::string& name : report.row_names) {
    auto it = paper.find(name);
    report.paper.push_back(it == paper.end() ? std::nullopt
                                             : std::optional<io::PaperRow>(it->second));
  }
  const bool table1 = EndsWith(paper_path, "table1.csv");
  if (table1) report.paper_budget_sd_arcsec = PaperBudgetSdArcsec(source);
  report.title = std::filesystem::path(rows_path).stem().string();
  if (shard_n > 1)
    report.title += " (shard " + std::to_string(shard_k) + "/" + std::to_string(shard_n) +
                    ": partial)";
  report.error_source = ErrorSourceName(source);
  report.runs = FLAGS_runs;
  report.seed = FLAGS_seed;
  report.assumptions = DescribeScenario(base);

  SeriesOptions options;
  options.runs = FLAGS_runs;
  options.seed = FLAGS_seed;
  options.threads = FLAGS_threads > 0
                        ? FLAGS_threads
                        : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  options.shard_index = shard_k - 1;
  options.shard_count = shard_n;
  ApplyErrorBudget(source, &rows, &options);
  options.georef_fuzzy_passes = FLAGS_georef_fuzzy_passes;
  if (!SolverOptionsFromFlags(&options, &why)) return UsageError(command, why);
  if (!options.IsValid(&why)) return UsageError(command, "invalid options: " + why);

  std::vector<RunRecord> records;
  const auto start = std::chrono::steady_clock::now();
  if (loader) {
    if (!loader(report.row_names, &records, &error, &bad_data)) {
      std::cerr << "boresight " << command << ": " << error << "\n";
      return bad_data ? kExitBadData : kExitUsage;
    }
  } else {
    Progress progress(FLAGS_progress == "auto" && isatty(fileno(stderr)));
    options.progress = [&progress](int done, int total) { progress(done, total); };
    if (!RunSeries(rows, options, &records, &error)) {
      std::cerr << "boresight " << command << ": " << error << "\n";
      return kExitBadData;
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::vector<std::vector<RunRecord>> by_row = RecordsByRow(records, rows.size());
  report.summaries = SummariseRows(rows, by_row);

  // The objects' error ellipses of geo-referencing rows, placed at the objects' true
  // positions.
  std::vector<io::ObjectEllipses> ellipses;
  for (size_t k = 0; k < rows.size(); ++k) {
    if (!rows[k].calibration) continue;
    std::vector<Eigen::Vector3d> objects;
    Eigen::Vector3d origin;
    if (!ObjectTruthOf(rows[k], FLAGS_seed, &objects, &origin, &why)) {
      std::cerr << "boresight " << command << ": row " << rows[k].name << ": " << why << "\n";
      return kExitBadData;
    }
    io::AddObjectEllipses(rows[k].name, by_row[k], objects, origin, &ellipses);
  }

  const std::string table = io::MarkdownTable(report);
  const bool gnuplot = io::GnuplotAvailable();
  io::OutputDir dir;
  char shard_text[32];
  std::snprintf(shard_text, sizeof(shard_text), "%d/%d\n", shard_k, shard_n);
  // No wall time in the files (stderr has it): the same flags and seed give the same bytes.
  const std::vector<std::pair<std::string, std::string>> extra = {
      {"version", io::JsonString(kVersion)},
      {"shard", io::JsonString(std::to_string(shard_k) + "/" + std::to_string(shard_n))},
      {"threads", std::to_string(options.threads)},
      {"merged", loader ? "true" : "false"},
  };
  if (!dir.Open(FLAGS_out, &error) ||
      !io::WriteTextFile(dir.path() + "/table.md", table, &error) ||
      !io::WriteTextFile(dir.path() + "/summary.csv", io::SummaryCsv(report), &error) ||
      !io::WriteTextFile(dir.path() + "/runs.csv", io::RunsCsv(report.row_names, records),
                         &error) ||
      !io::WriteTextFile(dir.path() + "/objects.csv", io::ObjectsCsv(report.row_names, records),
                         &error) ||
      !io::WriteTextFile(dir.path() + "/objects_summary.csv", io::ObjectSummaryCsv(report),
                         &error) ||
      !io::WriteTextFile(dir.path() + "/experiment.json",
                         io::ExperimentJson(report, AllFlagValues(), extra), &error) ||
      !io::WriteTextFile(dir.path() + "/config.flags",
                         ConfigFlags(Absolute(rows_path),
                                     paper_path == "none" ? paper_path : Absolute(paper_path)),
                         &error) ||
      !io::WriteTextFile(dir.path() + "/shard.txt", shard_text, &error) ||
      !io::WriteTextFile(dir.path() + "/t3_sd.dat", io::PlotData(report), &error) ||
      !io::WriteTextFile(dir.path() + "/t3_sd.gp", io::PlotScript(report), &error) ||
      (!ellipses.empty() &&
       (!io::WriteTextFile(dir.path() + "/ellipses.dat", io::EllipseData(ellipses), &error) ||
        !io::WriteTextFile(dir.path() + "/ellipses.gp",
                           io::EllipseScript(ellipses, report.title), &error)))) {
    std::cerr << "boresight " << command << ": " << error << "\n";
    return kExitBadData;
  }
  std::string plot_note;
  if (gnuplot) {
    plot_note = io::RunGnuplot(dir.path(), "t3_sd.gp") ? "t3_sd.png"
                                                        : "t3_sd.png failed (gnuplot error)";
  } else {
    plot_note = "gnuplot not found: wrote t3_sd.dat and t3_sd.gp (gnuplot t3_sd.gp -> t3_sd.png)";
  }
  if (!ellipses.empty()) {
    plot_note += gnuplot ? (io::RunGnuplot(dir.path(), "ellipses.gp")
                                ? "; ellipses_<row>_<solver>.png"
                                : "; ellipses_*.png failed (gnuplot error)")
                         : "; wrote ellipses.dat and ellipses.gp (gnuplot ellipses.gp)";
  }
  if (!dir.Commit(&error)) {
    std::cerr << "boresight " << command << ": " << error << "\n";
    return kExitBadData;
  }
  std::cout << table << "\n";
  std::cout.flush();
  std::cout << "wrote " << FLAGS_out
            << "/{table.md,summary.csv,runs.csv,objects.csv,objects_summary.csv,experiment.json,"
               "config.flags,shard.txt,"
               "t3_sd.dat,t3_sd.gp"
            << (ellipses.empty() ? "" : ",ellipses.dat,ellipses.gp") << "}; plot: "
            << plot_note << "\n";
  std::fprintf(stderr, "boresight %s: %zu records in %.2f s (%d threads)\n", command.c_str(),
               records.size(), seconds, options.threads);
  return kExitOk;
}

namespace {

int RunExperiment() { return ExperimentMain(kName, nullptr); }

const Registrar kRegistrar({
    .name = kName,
    .summary = "Monte-Carlo series of a paper table: fuzzy, iterated LS, Ceres, CRLB per row",
    .usage = "boresight experiment --flagfile=data/experiments/tableN.flags --out=DIR "
             "[--runs=100] [--threads=0] [--shard=K/N] [--error_source=all|only:SOURCE]",
    .flag_files = {"apps/cmd_experiment.cc", "apps/scenario_flags.cc", "apps/calibration_flags.cc",
                   "apps/robust_flags.cc"},
    .common_flags = {"out", "seed", "threads"},
    .run = RunExperiment,
});

}  // namespace
}  // namespace boresight::app
