// Files of the `experiment`, `merge` and `plan` commands: the rows file (a table's named
// variants), the paper's table (data/paper/tableN.csv), the per-run records runs.csv
// (radians, shortest round-trip decimals, so a merge of shards reads back exactly what
// was computed), and the reports: summary.csv, table.md, experiment.json, plot files.
#ifndef BORESIGHT_IO_EXPERIMENT_IO_H_
#define BORESIGHT_IO_EXPERIMENT_IO_H_

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ba/experiment/series.h"

namespace boresight::io {

// One line of a rows file: `NAME N_L [--flag=value ...]`, whitespace-separated, `#`
// comments and blank lines skipped. The flags override the flagfile's scenario flags.
struct RowSpec {
  std::string name;
  int n_l = 1;
  std::vector<std::string> flags;  // "--name=value" each
  int line = 0;
};
bool ReadRowsFile(const std::string& path, std::vector<RowSpec>* rows, std::string* error);

// The paper's values of one row. Calibration tables, arcsec (data/paper/table1.csv,
// table2.csv: columns row, n_l, sigma1..3_arcsec and, for Table 2, m1..3_arcsec).
// Geo-referencing tables, m (table3.csv, table4.csv: row, sx|sy|sz_min|max_m and, for
// Table 4, mx|my|mz_min|max_m): the range over the 16 objects; NaN where the paper's
// cell is unreadable.
struct PaperRow {
  std::optional<int> n_l;
  Eigen::Vector3d sd_arcsec = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> mean_arcsec;
  bool georef = false;  // a geo-referencing table: the fields below, not the ones above
  Eigen::Vector3d sd_min_m = Eigen::Vector3d::Constant(NAN);
  Eigen::Vector3d sd_max_m = Eigen::Vector3d::Constant(NAN);
  std::optional<Eigen::Vector3d> abs_mean_min_m, abs_mean_max_m;
};
bool ReadPaperTable(const std::string& path, std::map<std::string, PaperRow>* rows,
                    std::string* error);

// runs.csv: one line per (row, run); row names are written, read back to their index.
std::string RunsCsv(const std::vector<std::string>& row_names,
                    const std::vector<RunRecord>& records);
// Reads runs.csv and, when the same folder has objects.csv, the runs' object errors.
bool ReadRunsCsv(const std::string& path, const std::vector<std::string>& row_names,
                 std::vector<RunRecord>* records, std::string* error);

// objects.csv: one line per (row, run, georef solver, object) of the ok runs of
// geo-referencing rows: the object's ECEF error, m (empty: not located). Header only for
// a calibration table, so every experiment folder has the same files.
std::string ObjectsCsv(const std::vector<std::string>& row_names,
                       const std::vector<RunRecord>& records);
// Attaches the errors of `path` to *records (matched by row and run).
bool ReadObjectsCsv(const std::string& path, const std::vector<std::string>& row_names,
                    std::vector<RunRecord>* records, std::string* error);

// Everything a report shows, in report units at the boundary only.
struct ExperimentReport {
  std::string title;         // e.g. "table1"
  std::string error_source;  // "all" or "only:..."
  int runs = 0;
  uint64_t seed = 0;
  std::vector<std::string> row_names;
  std::vector<int> n_l;
  std::vector<std::string> row_flags;                // the overrides, space-joined
  std::vector<std::optional<PaperRow>> paper;        // per row
  std::optional<Eigen::Vector3d> paper_budget_sd_arcsec;  // the paper's budget figure
  std::vector<RowSummary> summaries;                  // per row
  std::vector<std::string> assumptions;               // DescribeScenario of the base
};

std::string SummaryCsv(const ExperimentReport& report);
// objects_summary.csv: per geo-referencing row, solver and object: n, mean and sd of the
// X, Y, Z errors, m.
std::string ObjectSummaryCsv(const ExperimentReport& report);
std::string MarkdownTable(const ExperimentReport& report);
// `flags`: (name, value) of every flag of the command; `extra`: more (key, JSON value).
std::string ExperimentJson(const ExperimentReport& report,
                           const std::vector<std::pair<std::string, std::string>>& flags,
                           const std::vector<std::pair<std::string, std::string>>& extra);
// t3_sd.dat and t3_sd.gp: sd of t3 per row for the paper, fuzzy, iterated, Ceres, CRLB.
std::string PlotData(const ExperimentReport& report);
std::string PlotScript(const ExperimentReport& report);

// "a / b / c" with 2-3 significant digits, the way the paper prints its tables.
std::string FormatTriple(const Eigen::Vector3d& v);
std::string FormatArcsec(double v);

// A JSON string literal of `text`.
std::string JsonString(const std::string& text);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_EXPERIMENT_IO_H_
