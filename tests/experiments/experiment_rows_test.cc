// The rules on an experiment's rows (ba/experiment/experiment_rows.h): the error budget
// reaches every scenario of every row and sets the bound to match, records are grouped
// by row, and a flagged row of exactly aimed, rounded images names the known cause.
#include "ba/experiment/experiment_rows.h"

#include <gtest/gtest.h>

#include <random>

#include "ba/sim/paper_scenarios.h"

namespace boresight {
namespace {

TEST(ExperimentRowsTest, ErrorBudgetReachesTheCalibrationBeforeAndTheBound) {
  std::vector<SeriesRow> rows(2);
  rows[0].scenario = PaperTable1();
  rows[1].scenario = PaperTable3();
  rows[1].calibration = PaperTable1();
  SeriesOptions options;
  ApplyErrorBudget(ErrorSource::kStar, &rows, &options);
  for (const ScenarioOptions* s :
       {&rows[0].scenario, &rows[1].scenario, &*rows[1].calibration}) {
    EXPECT_TRUE(s->star_tracker_error);
    EXPECT_FALSE(s->gps_error);
    EXPECT_FALSE(s->marker_error);
    EXPECT_FALSE(s->rounding);
  }
  EXPECT_TRUE(options.crlb);
  EXPECT_EQ(options.bound_source, ErrorSource::kStar);

  ApplyErrorBudget(ErrorSource::kLinearisation, &rows, &options);
  EXPECT_FALSE(options.crlb);  // no measurement error left for a bound to describe

  std::vector<SeriesRow> all(1);
  all[0].scenario = PaperTable1();
  ApplyErrorBudget(ErrorSource::kAll, &all, &options);
  EXPECT_TRUE(all[0].scenario.gps_error);
  EXPECT_TRUE(all[0].scenario.rounding);
  EXPECT_TRUE(options.crlb);
}

// n runs of row `row` whose Ceres scatter is 1.3 times the bound: flagged.
std::vector<RunRecord> FlaggedRuns(int row, int n) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  std::vector<RunRecord> out(n);
  for (int k = 0; k < n; ++k) {
    out[k].row = row;
    out[k].run = k;
    out[k].ok = true;
    for (int i = 0; i < 3; ++i) out[k].ceres_rad[i] = 1.3e-5 * normal(rng);
    out[k].fuzzy_rad = out[k].iterated_rad = out[k].ceres_rad;
    out[k].crlb_var_rad2 = Eigen::Vector3d::Constant(1e-10);
  }
  return out;
}

TEST(ExperimentRowsTest, ExactAimingWithRoundingIsNamedAsTheKnownCause) {
  std::vector<SeriesRow> rows(2);
  rows[0].scenario = PaperTable1();
  rows[0].scenario.pointing_error_m = 0.0;  // the paper's rows: exact aiming
  rows[1].scenario = PaperTable1();         // +-1200 m pointing error: no known cause
  std::vector<RunRecord> records = FlaggedRuns(0, 400);
  for (const RunRecord& r : FlaggedRuns(1, 400)) records.push_back(r);
  const auto by_row = RecordsByRow(records, rows.size());
  ASSERT_EQ(by_row.size(), 2u);
  EXPECT_EQ(by_row[1].size(), 400u);
  const std::vector<RowSummary> s = SummariseRows(rows, by_row);
  ASSERT_EQ(s.size(), 2u);
  ASSERT_TRUE(s[0].flagged);
  ASSERT_TRUE(s[1].flagged);
  EXPECT_NE(s[0].reason.find("known: exact aiming"), std::string::npos) << s[0].reason;
  EXPECT_EQ(s[1].reason.find("known:"), std::string::npos) << s[1].reason;
  // A geo-referencing row is judged by the calibration before it.
  rows[1].calibration = rows[0].scenario;
  EXPECT_NE(SummariseRows(rows, by_row)[1].reason.find("known: exact aiming"),
            std::string::npos);
}

TEST(ExperimentRowsTest, ObjectTruthIsTheGridOfRunZero) {
  SeriesRow row;
  row.scenario = PaperTable3();
  std::vector<Eigen::Vector3d> objects;
  Eigen::Vector3d origin;
  std::string why;
  ASSERT_TRUE(ObjectTruthOf(row, 1, &objects, &origin, &why)) << why;
  ASSERT_EQ(objects.size(), 16u);  // the 4 x 4 grid
  // 2 km wide about the target, on the ellipsoid: within 1.5 km of it.
  for (const Eigen::Vector3d& p : objects) EXPECT_LT((p - origin).norm(), 1500.0);
}

}  // namespace
}  // namespace boresight
