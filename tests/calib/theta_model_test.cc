// A boresight that changes over time, end to end on simulated campaigns with a fixed
// seed: the model's names and parsing; noise-free recovery of every term (the issue's
// 1e-4 arcsec, 1e-6 arcsec/day for the rate); the argument of latitude the estimator
// computes from the measured positions against the simulator's true orbit; terms the
// data cannot determine refused by name; and the likelihood-ratio test's false-alarm
// rate on campaigns whose theta is constant.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ba/calib/calibrate.h"
#include "ba/model/units.h"
#include "ba/sim/campaign.h"
#include "ba/sim/paper_scenarios.h"
#include "ba/stats/chi_square.h"

namespace boresight {
namespace {

TEST(ThetaModelTest, ParsesItsFourFormsAndNamesItsTerms) {
  ThetaModel m;
  std::string why;
  ASSERT_TRUE(ParseThetaModel("drift+orbital:2", &m, &why));
  EXPECT_TRUE(m.drift);
  EXPECT_EQ(m.harmonics, 2);
  EXPECT_EQ(m.TermNames(),
            (std::vector<std::string>{"rate_per_day", "cos1", "sin1", "cos2", "sin2"}));
  EXPECT_EQ(ThetaModelName(m), "drift+orbital:2");
  const std::vector<double> b = m.Basis(3.5, 0.25);
  ASSERT_EQ(b.size(), 5u);
  EXPECT_EQ(b[0], 3.5);
  EXPECT_DOUBLE_EQ(b[3], std::cos(0.5));
  EXPECT_DOUBLE_EQ(b[4], std::sin(0.5));
  for (const char* text : {"constant", "drift", "orbital:1", "drift+orbital:4"}) {
    ASSERT_TRUE(ParseThetaModel(text, &m, &why)) << text;
    EXPECT_EQ(ThetaModelName(m), text);
  }
  for (const char* bad :
       {"", "orbital", "orbital:0", "orbital:5", "drift+", "Drift", "orbital:12"}) {
    EXPECT_FALSE(ParseThetaModel(bad, &m, &why)) << bad;
    EXPECT_NE(why.find("expected constant, drift, orbital:K or drift+orbital:K"),
              std::string::npos);
  }
  ASSERT_TRUE(ParseThetaModel("drift+orbital:2", &m, &why));
  std::vector<std::string> chain;
  for (const ThetaModel& n : NestedThetaModels(m)) chain.push_back(ThetaModelName(n));
  EXPECT_EQ(chain, (std::vector<std::string>{"constant", "drift", "drift+orbital:1",
                                             "drift+orbital:2"}));
}

// Table 2's pass repeated 8 times over 60 days at four sites, ascending and descending.
CampaignOptions EightPasses() {
  CampaignOptions c;
  c.passes = 8;
  c.span_days = 60.0;
  for (auto [lat, lon] :
       {std::pair{50.0, 30.0}, {20.0, 10.0}, {-30.0, 140.0}, {60.0, -100.0}})
    c.sites.push_back(Geodetic{lat * kDegToRad, lon * kDegToRad, 0.0});
  return c;
}

ScenarioOptions WithModel(ScenarioOptions s) {
  std::string why;
  EXPECT_TRUE(ParseThetaModel("drift+orbital:1", &s.theta_model_true, &why));
  s.theta_terms_true_rad = {Eigen::Vector3d(0.05, -0.03, 0.2) * kArcsecToRad,
                            Eigen::Vector3d(1.5, -2.0, 3.0) * kArcsecToRad,
                            Eigen::Vector3d(-1.0, 0.5, 2.0) * kArcsecToRad};
  return s;
}

ScenarioOptions NoiseFree(ScenarioOptions s) {
  s.star_tracker_error = s.gps_error = s.marker_error = s.rounding = false;
  s.focal_error = false;
  return s;
}

bool Calibrate(const ImageSet& set, const std::string& model, CalibrationData* data,
               CalibrationRun* run, std::string* error) {
  CalibrateOptions o;
  std::string why;
  EXPECT_TRUE(ParseThetaModel(model, &o.ceres.theta_model, &why));
  return BuildCalibrationData(set, data, error) && RunCalibration(*data, o, run, error);
}

TEST(ThetaModelTest, ANoiseFreeCampaignGivesEveryTermBack) {
  ImageSet set;
  std::string error;
  CampaignReport report;
  ASSERT_TRUE(SimulateCampaign(WithModel(NoiseFree(PaperTable2())), EightPasses(), 1, 0,
                               &set, &error, &report))
      << error;
  ASSERT_EQ(set.images.size(), 96u);
  CalibrationData data;
  CalibrationRun run;
  ASSERT_TRUE(Calibrate(set, "drift+orbital:1", &data, &run, &error)) << error;
  const CameraCalibration& cal = run.results.front().cameras.front();
  ASSERT_EQ(cal.theta_terms_rad.size(), 3u);
  // theta0 is the camera's draw at the first exposure (the simulator's theta epoch).
  EXPECT_LT((cal.theta_rad - report.truth.theta_rad).cwiseAbs().maxCoeff() * kRadToArcsec,
            1e-4);
  const ScenarioOptions s = WithModel(PaperTable2());
  EXPECT_LT((cal.theta_terms_rad[0] - s.theta_terms_true_rad[0]).cwiseAbs().maxCoeff() *
                kRadToArcsec,
            1e-6);  // arcsec per day
  for (int j = 1; j < 3; ++j)
    EXPECT_LT((cal.theta_terms_rad[j] - s.theta_terms_true_rad[j]).cwiseAbs().maxCoeff() *
                  kRadToArcsec,
              1e-4)
        << "term " << j;
  ASSERT_TRUE(run.theta_model_choice.has_value());
  EXPECT_EQ(ThetaModelName(run.theta_model_choice->supported), "drift+orbital:1");
}

TEST(ThetaModelTest, TheArgumentOfLatitudeFromMeasuredPositionsIsTheOrbits) {
  // images.csv poses have no velocity: the plane comes from the neighbouring exposure.
  // Noise-free GPS: the chord lies in the circular orbit's plane, so u agrees with the
  // simulator's to rounding of the written positions (1e-9 rad is 2e-4 arcsec).
  ImageSet set;
  std::string error;
  CampaignReport report;
  ASSERT_TRUE(SimulateCampaign(NoiseFree(PaperTable2()), EightPasses(), 1, 0, &set,
                               &error, &report))
      << error;
  std::vector<Exposure> exposures;
  std::vector<OrbitPhase> phases;
  ASSERT_TRUE(ComputeExposures(set, &exposures, &error)) << error;
  ASSERT_TRUE(ComputeOrbitPhases(set, exposures, &phases, &error)) << error;
  ASSERT_EQ(phases.size(), report.truth.image_u_rad.size());
  double worst = 0.0, days_worst = 0.0;
  for (size_t i = 0; i < phases.size(); ++i) {
    ASSERT_TRUE(phases[i].has_u);
    worst = std::max(worst, std::fabs(std::remainder(
                                phases[i].u_rad - report.truth.image_u_rad[i], 2 * kPi)));
    days_worst =
        std::max(days_worst, std::fabs(phases[i].days - report.truth.image_days[i]));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(days_worst, 1e-12);
}

TEST(ThetaModelTest, TermsTheDataCannotDetermineAreRefusedByName) {
  // One site, never flying the other way: u stays within 6 deg, so cos1, sin1 and
  // theta0 are nearly one term.
  CampaignOptions one_site;
  one_site.passes = 4;
  one_site.span_days = 30.0;
  one_site.alternate_direction = false;
  ImageSet set;
  std::string error;
  ASSERT_TRUE(SimulateCampaign(PaperTable2(), one_site, 1, 0, &set, &error)) << error;
  CalibrationData data;
  CalibrationRun run;
  EXPECT_FALSE(Calibrate(set, "orbital:1", &data, &run, &error));
  EXPECT_NE(error.find("term 'sin1' (t3) is not determined by the data"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("arguments of latitude 126.62 to 132.33 deg"), std::string::npos)
      << error;
  // A rate from a single pass (a few minutes): refused as well.
  ImageSet pass;
  ASSERT_TRUE(SimulateCampaign(PaperTable2(), CampaignOptions{}, 1, 0, &pass, &error))
      << error;
  EXPECT_FALSE(Calibrate(pass, "drift", &data, &run, &error));
  EXPECT_NE(error.find("term 'rate_per_day'"), std::string::npos) << error;
  // An orbital model on a pass of one image: no neighbour, no plane, no u.
  ScenarioOptions single = PaperTable2();
  single.pitches_rad = {2.5 * kDegToRad};
  ImageSet lone;
  ASSERT_TRUE(SimulateCampaign(single, CampaignOptions{}, 1, 0, &lone, &error)) << error;
  EXPECT_FALSE(Calibrate(lone, "orbital:1", &data, &run, &error));
  EXPECT_NE(error.find("needs its argument of latitude"), std::string::npos) << error;
}

TEST(ThetaModelTest, TheDriftTestFalseAlarmRateIsItsLevel) {
  // Campaigns with a constant theta: the constant-vs-drift step's LR is chi2(3) under H0
  // (a linear-Gaussian problem to first order), so "drift" is picked with probability
  // alpha. 300 campaigns at alpha 0.1: 30 expected, binomial sd 5.2; 3.5 sd either side.
  CampaignOptions c;
  c.passes = 4;
  c.span_days = 20.0;
  ScenarioOptions s = PaperTable1();
  s.pitches_rad = {5 * kDegToRad, 0.0, -5 * kDegToRad};
  constexpr int kRuns = 300;
  constexpr double kAlpha = 0.1;
  int picked = 0, lr_dof = 0;
  double lr_sum = 0.0;
  for (int run = 0; run < kRuns; ++run) {
    ImageSet set;
    std::string error;
    ASSERT_TRUE(SimulateCampaign(s, c, 7, run, &set, &error)) << error;
    CalibrateOptions o;
    o.ceres.theta_model.drift = true;
    o.model_alpha = kAlpha;
    o.hold_unobservable = true;  // t3 of two markers: held where the data cannot tell it
    CalibrationData data;
    CalibrationRun r;
    ASSERT_TRUE(BuildCalibrationData(set, &data, &error)) << error;
    ASSERT_TRUE(RunCalibration(data, o, &r, &error)) << "run " << run << ": " << error;
    ASSERT_EQ(r.theta_model_choice->fits.size(), 2u);
    const ThetaModelFit& step = r.theta_model_choice->fits[1];
    lr_sum += step.lr;
    if (step.p_value < kAlpha) ++picked;
    if (run == 0) lr_dof = step.lr_dof;
    ASSERT_EQ(step.lr_dof, lr_dof) << "run " << run;
  }
  RecordProperty("picked", picked);
  const double mean = kRuns * kAlpha, sd = std::sqrt(kRuns * kAlpha * (1 - kAlpha));
  EXPECT_NEAR(picked, mean, 3.5 * sd) << picked << " of " << kRuns;
  // The statistic's mean is its degrees of freedom (3 less the angles held), its
  // variance twice that: the mean of 300 within 3.5 of its sd sqrt(2 k / 300).
  ASSERT_GT(lr_dof, 0);
  EXPECT_NEAR(lr_sum / kRuns, lr_dof, 3.5 * std::sqrt(2.0 * lr_dof / kRuns))
      << "k = " << lr_dof << ", picked " << picked;
}

}  // namespace
}  // namespace boresight
