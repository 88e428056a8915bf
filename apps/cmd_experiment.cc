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
#include "apps/scenario_flags.h"
#include "ba/experiment/series.h"
#include "ba/model/units.h"
#include "ba/sim/simulator.h"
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
constexpr char kVersion[] = "boresight 0.1.0";

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool IsScenarioFlag(const std::string& name) {
  gflags::CommandLineFlagInfo info;
  return gflags::GetCommandLineFlagInfo(name.c_str(), &info) &&
         EndsWith(info.filename, "apps/scenario_flags.cc");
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

// The paper's error budget for Table 1 conditions (MODEL.md section 4); NaN where the
// paper gives no figure for that axis.
std::optional<Eigen::Vector3d> PaperBudget(ErrorSource source) {
  switch (source) {
    case ErrorSource::kStar: return Eigen::Vector3d(0.3, 0.2, 2.8);
    case ErrorSource::kResolution: return Eigen::Vector3d(NAN, NAN, 85.0);
    case ErrorSource::kMarkers: return Eigen::Vector3d(NAN, NAN, 28.0);
    case ErrorSource::kLinearisation: return Eigen::Vector3d(0.9, 0.7, 159.0);
    default: return std::nullopt;
  }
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
  if (FLAGS_runs < 1) return UsageError(command, "--runs: expected >= 1");
  if (FLAGS_threads < 0) return UsageError(command, "--threads: expected >= 0");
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
  std::vector<SeriesRow> rows;
  io::ExperimentReport report;
  for (const io::RowSpec& spec : specs) {
    SeriesRow row;
    row.name = spec.name;
    row.n_l = spec.n_l;
    std::string joined;
    // The calibration before a geo-referencing row: its flagfile and overrides.
    std::string calibration_flagfile;
    std::vector<std::string> calibration_flags, scenario_flags;
    for (const std::string& flag : spec.flags) {
      joined += (joined.empty() ? "" : " ") + flag;
      const std::string kPrefix = "--calibration.";
      if (flag.rfind(kPrefix, 0) != 0) {
        scenario_flags.push_back(flag);
      } else if (flag.rfind(kPrefix + "flagfile=", 0) == 0) {
        calibration_flagfile = flag.substr(kPrefix.size() + 9);
      } else {
        calibration_flags.push_back("--" + flag.substr(kPrefix.size()));
      }
    }
    if (!calibration_flags.empty() && calibration_flagfile.empty()) {
      std::cerr << rows_path << ":" << spec.line << ": expected --calibration.flagfile=FILE "
                << "with the --calibration.* overrides, found none\n";
      return kExitBadData;
    }
    // Sets each flag of `flags` (scenario flags only); false after naming the problem.
    auto set_flags = [&](const std::vector<std::string>& flags) {
      for (const std::string& flag : flags) {
        const size_t eq = flag.find('=');
        const std::string name = flag.substr(2, eq - 2), value = flag.substr(eq + 1);
        if (!IsScenarioFlag(name)) {
          std::cerr << rows_path << ":" << spec.line << ": expected a scenario flag (boresight "
                    << "simulate --help), found '--" << name << "'\n";
          return false;
        }
        if (gflags::SetCommandLineOption(name.c_str(), value.c_str()).empty()) {
          std::cerr << rows_path << ":" << spec.line << ": expected a valid value of --" << name
                    << ", found '" << value << "'\n";
          return false;
        }
      }
      return true;
    };
    if (!calibration_flagfile.empty()) {
      gflags::FlagSaver saver;  // the calibration's flags apply to it only
      const std::filesystem::path file =
          std::filesystem::path(calibration_flagfile).is_absolute()
              ? std::filesystem::path(calibration_flagfile)
              : std::filesystem::path(rows_path).parent_path() / calibration_flagfile;
      std::string flagfile_error;
      if (!ApplyFlagfile(command, file.string(), rows_path + ":" + std::to_string(spec.line),
                         &flagfile_error)) {
        std::cerr << flagfile_error << "\n";
        return kExitBadData;
      }
      if (!set_flags(calibration_flags)) return kExitBadData;
      ScenarioOptions calibration;
      if (!ScenarioFromFlags(&calibration, &why, &bad_data)) {
        std::cerr << rows_path << ":" << spec.line << ": calibration: " << why << "\n";
        return kExitBadData;
      }
      ApplyErrorSource(source, &calibration);
      row.calibration = calibration;
    }
    {
      gflags::FlagSaver saver;  // the overrides apply to this row only
      for (const std::string& flag : scenario_flags) {
        const size_t eq = flag.find('=');
        const std::string name = flag.substr(2, eq - 2), value = flag.substr(eq + 1);
        if (!IsScenarioFlag(name)) {
          std::cerr << rows_path << ":" << spec.line << ": expected a scenario flag (boresight "
                    << "simulate --help), found '--" << name << "'\n";
          return kExitBadData;
        }
        if (gflags::SetCommandLineOption(name.c_str(), value.c_str()).empty()) {
          std::cerr << rows_path << ":" << spec.line << ": expected a valid value of --" << name
                    << ", found '" << value << "'\n";
          return kExitBadData;
        }
      }
      if (!ScenarioFromFlags(&row.scenario, &why, &bad_data)) {
        std::cerr << rows_path << ":" << spec.line << ": " << why << "\n";
        return kExitBadData;
      }
    }
    ApplyErrorSource(source, &row.scenario);
    row.scenario_key = joined;
    rows.push_back(row);
    report.row_names.push_back(row.name);
    report.n_l.push_back(row.n_l);
    report.row_flags.push_back(joined);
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
  if (table1) report.paper_budget_sd_arcsec = PaperBudget(source);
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
  options.crlb = source != ErrorSource::kLinearisation;
  options.bound_source = source;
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
  std::vector<std::vector<RunRecord>> by_row(rows.size());
  for (const RunRecord& r : records) by_row[r.row].push_back(r);
  for (size_t k = 0; k < rows.size(); ++k) {
    RowSummary summary = SummariseRow(by_row[k]);
    const ScenarioOptions& o = rows[k].calibration ? *rows[k].calibration : rows[k].scenario;
    // A cause found by experiment (docs/reproducing.md): with exact aiming the markers
    // sit symmetrically about the image centre and their rounding errors are correlated.
    if (summary.flagged && o.rounding && o.pointing_error_m == 0.0)
      summary.reason += "; known: exact aiming makes the markers' rounding errors correlated, "
                        "not the independent p^2/12 the bound assumes";
    report.summaries.push_back(summary);
  }

  // The objects' error ellipses of geo-referencing rows, placed at the objects' true
  // positions, which run 0 of the row's scenario gives (the grid is the same in every run).
  std::vector<io::ObjectEllipses> ellipses;
  for (size_t k = 0; k < rows.size(); ++k) {
    if (!rows[k].calibration) continue;
    ImageSet set;
    SimulationReport sim;
    if (!Simulate(rows[k].scenario, FLAGS_seed, 0, &set, &why, &sim)) {
      std::cerr << "boresight " << command << ": row " << rows[k].name << ": " << why << "\n";
      return kExitBadData;
    }
    std::vector<Eigen::Vector3d> objects;
    for (size_t p = 0; p < set.points.size(); ++p)
      if (set.points[p].role == PointRole::kObject)
        objects.push_back(sim.truth.point_position_j[p]);
    io::AddObjectEllipses(rows[k].name, by_row[k], objects, sim.track.origin_j, &ellipses);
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
