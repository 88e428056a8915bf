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

#include "ba/stats/series.h"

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

// The paper's values of one row, arcsec (data/paper/table1.csv, table2.csv: columns
// row, n_l, sigma1..3_arcsec and, for Table 2, m1..3_arcsec).
struct PaperRow {
  std::optional<int> n_l;
  Eigen::Vector3d sd_arcsec = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> mean_arcsec;
};
bool ReadPaperTable(const std::string& path, std::map<std::string, PaperRow>* rows,
                    std::string* error);

// runs.csv: one line per (row, run); row names are written, read back to their index.
std::string RunsCsv(const std::vector<std::string>& row_names,
                    const std::vector<RunRecord>& records);
bool ReadRunsCsv(const std::string& path, const std::vector<std::string>& row_names,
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
