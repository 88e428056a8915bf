// An experiment's rows (see experiment_rows.h).
#include "ba/experiment/experiment_rows.h"

#include "ba/sim/simulator.h"

namespace boresight {

void ApplyErrorBudget(ErrorSource source, std::vector<SeriesRow>* rows,
                      SeriesOptions* options) {
  for (SeriesRow& row : *rows) {
    if (row.calibration) ApplyErrorSource(source, &*row.calibration);
    ApplyErrorSource(source, &row.scenario);
  }
  options->crlb = source != ErrorSource::kLinearisation;
  options->bound_source = source;
}

std::vector<std::vector<RunRecord>> RecordsByRow(const std::vector<RunRecord>& records,
                                                 size_t n_rows) {
  std::vector<std::vector<RunRecord>> by_row(n_rows);
  for (const RunRecord& r : records) by_row[r.row].push_back(r);
  return by_row;
}

std::vector<RowSummary> SummariseRows(const std::vector<SeriesRow>& rows,
                                      const std::vector<std::vector<RunRecord>>& by_row) {
  std::vector<RowSummary> summaries;
  for (size_t k = 0; k < rows.size(); ++k) {
    RowSummary summary = SummariseRow(by_row[k]);
    const ScenarioOptions& o =
        rows[k].calibration ? *rows[k].calibration : rows[k].scenario;
    // A cause found by experiment (docs/reproducing.md): with exact aiming the markers
    // sit symmetrically about the image centre and their rounding errors are correlated.
    if (summary.flagged && o.rounding && o.pointing_error_m == 0.0)
      summary.reason +=
          "; known: exact aiming makes the markers' rounding errors correlated, "
          "not the independent p^2/12 the bound assumes";
    summaries.push_back(summary);
  }
  return summaries;
}

bool ObjectTruthOf(const SeriesRow& row, uint64_t seed,
                   std::vector<Eigen::Vector3d>* objects_m, Eigen::Vector3d* origin_m,
                   std::string* error) {
  objects_m->clear();
  ImageSet set;
  SimulationReport sim;
  if (!Simulate(row.scenario, seed, 0, &set, error, &sim)) return false;
  for (size_t p = 0; p < set.points.size(); ++p)
    if (set.points[p].role == PointRole::kObject)
      objects_m->push_back(sim.truth.point_position_j[p]);
  *origin_m = sim.track.origin_j;
  return true;
}

}  // namespace boresight
