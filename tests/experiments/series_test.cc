// The series' consistency logic: the NEES interval of a mean of chi2(3) variables, and
// the flag "Ceres not within 10 % of the bound" with its sampling reason.
#include "ba/experiment/series.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "ba/stats/chi_square.h"

namespace boresight {
namespace {

TEST(SeriesTest, NeesIntervalIsChiSquareOfThreeNOverN) {
  double lo, hi;
  NeesInterval(100, 3, &lo, &hi);
  EXPECT_NEAR(lo, ChiSquareQuantile(0.025, 300) / 100, 1e-12);
  EXPECT_NEAR(hi, ChiSquareQuantile(0.975, 300) / 100, 1e-12);
  EXPECT_LT(lo, 3.0);
  EXPECT_GT(hi, 3.0);
  // Wilson-Hilferty check of the width: about 3 +- 1.96 sqrt(6 / n).
  EXPECT_NEAR(hi - lo, 2 * 1.96 * std::sqrt(6.0 / 100), 0.03);
}

std::vector<RunRecord> Records(int n, double sd_ceres, double sd_bound, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::vector<RunRecord> out(n);
  for (int k = 0; k < n; ++k) {
    RunRecord& r = out[k];
    r.run = k;
    r.ok = true;
    for (int i = 0; i < 3; ++i) {
      r.ceres_rad[i] = sd_ceres * normal(rng);
      r.fuzzy_rad[i] = r.iterated_rad[i] = r.ceres_rad[i];
    }
    r.ceres_var_rad2 = Eigen::Vector3d::Constant(sd_bound * sd_bound);
    r.crlb_var_rad2 = r.ceres_var_rad2;
    r.ceres_nees = r.ceres_rad.squaredNorm() / (sd_bound * sd_bound);
  }
  return out;
}

TEST(SeriesTest, EfficientConsistentSeriesIsNotFlagged) {
  const RowSummary s = SummariseRow(Records(1000, 1e-5, 1e-5, 1));
  EXPECT_EQ(s.n, 1000);
  EXPECT_FALSE(s.flagged) << s.reason;
  EXPECT_TRUE(s.nees_consistent) << s.nees_mean;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.efficiency_ceres[i], 1.0, 0.1);  // 2.2 sd of a 1000-run sd
}

TEST(SeriesTest, ScatterAboveTheBoundIsFlaggedBeyondSampling) {
  const RowSummary s = SummariseRow(Records(1000, 1.3e-5, 1e-5, 2));
  EXPECT_TRUE(s.flagged);
  EXPECT_NE(s.reason.find("outside the 95 % sampling interval"), std::string::npos) << s.reason;
  EXPECT_FALSE(s.nees_consistent);  // reported covariance too small for the scatter
  EXPECT_GT(s.nees_mean, s.nees_hi);
}

TEST(SeriesTest, FewRunsNameSamplingAsTheReason) {
  // 12 % above the bound with 20 runs: inside the sampling interval of 20 runs.
  std::vector<RunRecord> r = Records(20, 1e-5, 1e-5, 3);
  const RowSummary base = SummariseRow(r);
  const double scale = 1.12 * 1e-5 / base.ceres.sd_rad[0];
  for (RunRecord& x : r) x.ceres_rad[0] *= scale;
  const RowSummary s = SummariseRow(r);
  EXPECT_TRUE(s.flagged);
  EXPECT_FALSE(s.beyond_sampling);  // not resolved, rather than "no"
  EXPECT_NE(s.reason.find("within the 95 % sampling interval"), std::string::npos) << s.reason;
}

// The verdict judges the efficiency CRLB sd / MC sd as the table prints it, two
// decimals: 1.1003 is shown as 1.10 and within 1 +- 0.10, 1.106 is shown as 1.11 and
// beyond it; with 1000 runs the sampling interval of an efficiency is about [0.96, 1.05],
// so 1.11 is outside it (no) and the axes at exactly 1 are not named.
TEST(SeriesTest, TheVerdictJudgesTheEfficiencyAsPrinted) {
  const double bound = 1e-5;
  std::vector<RunRecord> r = Records(1000, bound, bound, 5);
  auto with_efficiency = [&](double e0) {
    const RowSummary base = SummariseRow(r);
    std::vector<RunRecord> scaled = r;
    for (int i = 0; i < 3; ++i) {
      const double target = bound / (i == 0 ? e0 : 1.0);  // MC sd = CRLB sd / efficiency
      for (RunRecord& x : scaled) x.ceres_rad[i] *= target / base.ceres.sd_rad[i];
    }
    return SummariseRow(scaled);
  };
  const RowSummary shown_110 = with_efficiency(1.1003);
  EXPECT_NEAR(shown_110.efficiency_ceres[0], 1.1003, 1e-9);
  EXPECT_FALSE(shown_110.flagged) << shown_110.reason;
  const RowSummary shown_111 = with_efficiency(1.106);
  EXPECT_TRUE(shown_111.flagged);
  EXPECT_TRUE(shown_111.beyond_sampling);
  EXPECT_EQ(shown_111.reason.find("t1 1.11: outside the 95 % sampling interval ["), 0u)
      << shown_111.reason;
  EXPECT_EQ(shown_111.reason.find("t2"), std::string::npos) << shown_111.reason;
  // The interval printed is that of the efficiency: 1 / the interval of sd / sigma.
  char interval[32];
  std::snprintf(interval, sizeof(interval), "[%.2f, %.2f]", 1.0 / shown_111.sd_ratio_hi,
                1.0 / shown_111.sd_ratio_lo);
  EXPECT_NE(shown_111.reason.find(interval), std::string::npos) << shown_111.reason;
}

TEST(SeriesTest, FailedRunsAreExcludedAndCounted) {
  std::vector<RunRecord> r = Records(50, 1e-5, 1e-5, 4);
  r[7].ok = false;
  r[7].failure = "ceres: test";
  const RowSummary s = SummariseRow(r);
  EXPECT_EQ(s.n, 49);
  EXPECT_EQ(s.failed, 1);
}

TEST(SeriesTest, ErrorSourceNamesRoundTrip) {
  for (const char* name : {"all", "only:star", "only:gps", "only:resolution", "only:markers",
                           "only:focal", "only:linearisation"}) {
    ErrorSource s;
    ASSERT_TRUE(ParseErrorSource(name, &s)) << name;
    EXPECT_EQ(ErrorSourceName(s), name);
  }
  ErrorSource s;
  EXPECT_FALSE(ParseErrorSource("only:cosmic", &s));
  ScenarioOptions o;
  ApplyErrorSource(ErrorSource::kStar, &o);
  EXPECT_TRUE(o.star_tracker_error);
  EXPECT_FALSE(o.gps_error || o.marker_error || o.rounding || o.focal_error);
  EXPECT_NEAR(o.sigma_px_floor, std::sqrt(1.0 / 12.0), 1e-15);  // weights unchanged
}

// The efficiency criterion on the base scenario of Table 1 (table1.flags as is:
// +-1200 m pointing error, so the rounding errors scatter): over 1000 runs Ceres' sd of
// every residual angle is within 10 % of the bound (mapped to residual angles) and the
// NEES of its covariance lies in its 95 % interval. The sd ratio of 1000 runs scatters by
// about 1 / sqrt(2 x 999) = 2.2 %, so 10 % is ~4.5 sigma of sampling (plus the rounding
// excess on t3, 0.96 here; docs/reproducing.md).
TEST(SeriesTest, CeresIsWithinTenPercentOfTheBoundOnTableOneBase) {
  SeriesRow row;
  row.name = "base";
  row.n_l = 1;  // the fuzzy and iterated columns are not judged here
  SeriesOptions options;
  options.runs = 1000;
  options.threads = 2;
  std::vector<RunRecord> records;
  std::string error;
  ASSERT_TRUE(RunSeries({row}, options, &records, &error)) << error;
  const RowSummary s = SummariseRow(records);
  ASSERT_EQ(s.n, 1000);
  ASSERT_TRUE(s.has_crlb);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(s.ceres.sd_rad[i] / s.crlb_sd_rad[i], 1.0, 0.10) << "t" << i + 1;
  EXPECT_FALSE(s.flagged) << s.reason;
  EXPECT_TRUE(s.nees_consistent) << s.nees_mean << " not in [" << s.nees_lo << ", "
                                 << s.nees_hi << "]";
}

}  // namespace
}  // namespace boresight
