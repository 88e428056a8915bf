// The rows of an experiment (a paper table) as data, and the rules that turn them into a
// series and its report: the error budget applied to every row, each row's summary with
// the causes found by experiment, and the true places of a geo-referencing row's
// objects. apps/ reads the rows (SeriesRow: name, N_L, scenario, calibration before)
// from its rows file and flags once; nothing here reads a flag.
#ifndef BORESIGHT_BA_EXPERIMENT_EXPERIMENT_ROWS_H_
#define BORESIGHT_BA_EXPERIMENT_EXPERIMENT_ROWS_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ba/experiment/error_source.h"
#include "ba/experiment/series.h"

namespace boresight {

// Only `source`'s errors in every scenario of every row (ApplyErrorSource, the
// calibration before a geo-referencing row included), and the series' bound to match:
// that source's share of the bound, no bound for kLinearisation (no measurement error
// is left for it to describe).
void ApplyErrorBudget(ErrorSource source, std::vector<SeriesRow>* rows,
                      SeriesOptions* options);

// The records of each of `n_rows` rows, in the order of `records` (sorted by (row, run),
// as RunSeries and a merge of shards give them).
std::vector<std::vector<RunRecord>> RecordsByRow(const std::vector<RunRecord>& records,
                                                 size_t n_rows);

// SummariseRow of each row's records (RecordsByRow), a flagged row's reason completed
// with a known cause.
std::vector<RowSummary> SummariseRows(const std::vector<SeriesRow>& rows,
                                      const std::vector<std::vector<RunRecord>>& by_row);

// The true ECEF positions of a geo-referencing row's objects, in set order, and the
// target on the ellipsoid (ECEF) whose east/north axes place them: run 0 of the row's
// scenario (the grid is the same in every run). False with *error when it cannot be
// simulated.
bool ObjectTruthOf(const SeriesRow& row, uint64_t seed,
                   std::vector<Eigen::Vector3d>* objects_m, Eigen::Vector3d* origin_m,
                   std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_EXPERIMENT_EXPERIMENT_ROWS_H_
