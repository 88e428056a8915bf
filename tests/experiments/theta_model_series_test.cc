// The campaign series (ba/experiment/theta_model_series.h) on a small campaign with a
// fixed seed: the same runs for one thread and two; the Cramer-Rao bound at the truth
// against the covariance the solver reports at its estimate (two evaluations of the
// same information at points 0.2" apart: equal to 1 %); the summary's statistics against
// a direct computation from the runs; and a truth model smaller than the estimated one
// (its missing terms' truth is zero).
#include "ba/experiment/theta_model_series.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ba/experiment/planner.h"
#include "ba/model/units.h"
#include "ba/sim/paper_scenarios.h"

namespace boresight {
namespace {

ThetaModelSeriesOptions SmallCampaign() {
  ThetaModelSeriesOptions o;
  o.scenario = PaperTable2();
  o.scenario.pitches_rad = {10 * kDegToRad, 0.0, -10 * kDegToRad};
  o.scenario.marker_grid_n = 3;
  o.scenario.marker_grid_side_m = 6000.0;
  std::string why;
  EXPECT_TRUE(ParseThetaModel("drift", &o.scenario.theta_model_true, &why));
  o.scenario.theta_terms_true_rad = {Eigen::Vector3d(0.02, -0.01, 0.05) * kArcsecToRad};
  o.campaign.passes = 4;
  o.campaign.span_days = 30.0;
  EXPECT_TRUE(ParseThetaModel("drift", &o.ceres.theta_model, &why));
  o.runs = 6;
  o.seed = 3;
  return o;
}

TEST(ThetaModelSeriesTest, TheRunsDoNotDependOnTheThreadCount) {
  ThetaModelSeriesOptions o = SmallCampaign();
  std::vector<ThetaModelRun> one, two;
  std::string error;
  ASSERT_TRUE(RunThetaModelSeries(o, &one, &error)) << error;
  o.threads = 2;
  ASSERT_TRUE(RunThetaModelSeries(o, &two, &error)) << error;
  ASSERT_EQ(one.size(), two.size());
  for (size_t k = 0; k < one.size(); ++k) {
    EXPECT_EQ(one[k].run, static_cast<int>(k));
    EXPECT_EQ(one[k].error, two[k].error) << k;
    EXPECT_EQ(one[k].reported, two[k].reported) << k;
    EXPECT_EQ(one[k].nees, two[k].nees) << k;
  }
}

TEST(ThetaModelSeriesTest, TheBoundAtTheTruthIsTheReportedCovarianceAndTheSummaryAddsUp) {
  const ThetaModelSeriesOptions o = SmallCampaign();
  std::vector<ThetaModelRun> runs;
  std::string error;
  ASSERT_TRUE(RunThetaModelSeries(o, &runs, &error)) << error;
  for (const ThetaModelRun& r : runs) {
    ASSERT_EQ(r.error.size(), 6);
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(std::sqrt(r.reported(i, i)) / std::sqrt(r.bound(i, i)), 1.0, 0.01)
          << "run " << r.run << " component " << i;
  }
  const ThetaModelSeriesSummary s = SummariseThetaModelSeries(o, runs);
  EXPECT_EQ(s.terms, (std::vector<std::string>{"theta0", "rate_per_day"}));
  EXPECT_EQ(s.dof, 6);
  for (int i = 0; i < 6; ++i) {
    double mean = 0.0, var = 0.0, rep = 0.0;
    for (const ThetaModelRun& r : runs) {
      mean += r.error[i] / runs.size();
      rep += r.reported(i, i) / runs.size();
    }
    for (const ThetaModelRun& r : runs)
      var += std::pow(r.error[i] - mean, 2) / (runs.size() - 1);
    EXPECT_NEAR(s.mean_error[i], mean, 1e-15);
    EXPECT_NEAR(s.mc_sd[i], std::sqrt(var), 1e-15);
    EXPECT_NEAR(s.reported_sd[i], std::sqrt(rep), 1e-15);
  }
  EXPECT_LT(s.nees_lo99, 6.0);
  EXPECT_GT(s.nees_hi99, 6.0);
}

TEST(ThetaModelSeriesTest, ATermTheTruthLacksHasZeroTruth) {
  // A constant truth estimated with a drift: the rate's error is the estimate itself,
  // within 4 of its reported sds (a 6e-5 chance per component if the truth is zero; a
  // truth taken as the drawn rate would be off by 0.02"/day, about 10 sds).
  ThetaModelSeriesOptions o = SmallCampaign();
  o.scenario.theta_model_true = ThetaModel{};
  o.scenario.theta_terms_true_rad.clear();
  o.runs = 2;
  o.model_choice = true;
  std::vector<ThetaModelRun> runs;
  std::string error;
  ASSERT_TRUE(RunThetaModelSeries(o, &runs, &error)) << error;
  for (const ThetaModelRun& r : runs) {
    for (int i = 3; i < 6; ++i)
      EXPECT_LT(std::fabs(r.error[i]), 4.0 * std::sqrt(r.reported(i, i)))
          << "component " << i;
    EXPECT_TRUE(r.picked == "constant" || r.picked == "drift") << r.picked;
  }
  o.ceres.theta_model = ThetaModel{};
  EXPECT_FALSE(RunThetaModelSeries(o, &runs, &error));
  EXPECT_NE(error.find("must not be constant"), std::string::npos) << error;
}

}  // namespace
}  // namespace boresight

namespace boresight {
namespace {

TEST(ThetaModelPlanTest, ThePlanOfOneDrawIsTheSeriesBoundOfThatRunAndFallsWithPasses) {
  const ThetaModelSeriesOptions o = SmallCampaign();
  std::vector<ThetaModelRun> runs;
  std::string error;
  ThetaModelSeriesOptions one = o;
  one.runs = 1;
  ASSERT_TRUE(RunThetaModelSeries(one, &runs, &error)) << error;
  PlanOptions plan;
  plan.draws = 1;
  plan.seed = o.seed;
  ThetaModelBound bound;
  ASSERT_TRUE(
      BoundThetaModel(o.scenario, o.campaign, o.ceres.theta_model, plan, &bound, &error))
      << error;
  ASSERT_EQ(bound.sd.size(), 6);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(bound.sd[i], std::sqrt(runs[0].bound(i, i)), 1e-12 * bound.sd[i]) << i;
  // Twice the passes over the same days: every term's bound smaller.
  ThetaModelSeriesOptions more = o;
  more.campaign.passes = 8;
  ThetaModelBound denser;
  ASSERT_TRUE(BoundThetaModel(more.scenario, more.campaign, more.ceres.theta_model, plan,
                              &denser, &error))
      << error;
  for (int i = 0; i < 6; ++i) EXPECT_LT(denser.sd[i], bound.sd[i]) << i;
}

}  // namespace
}  // namespace boresight
