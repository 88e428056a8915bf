// Fit failures said out loud: which warnings are failures (the solvers' own wording),
// their order and advice under Warnings, the sigma0 sentence's thresholds, and the
// WARNING / warning prefix of the stderr line.
#include "io/fit_warnings.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ba/estimation/fit_statistics.h"

namespace boresight::io {
namespace {

TEST(FitWarningsTest, FailuresComeFirstWithAdviceOnceAndTheRestInOrder) {
  FitStatistics fit;
  fit.degrees_of_freedom = 40;
  fit.sigma0 = 3.0;
  fit.chi2_p_value = 1e-12;
  const std::string verdict = ChiSquareVerdict(fit);
  ASSERT_FALSE(verdict.empty());
  const std::vector<std::string> warnings = {
      "2 image(s) without marker observations (I3, I4)", "ceres: " + verdict,
      "no eop.csv: UT1-UTC and polar motion taken as zero",
      "rejected 3 of 40 observations with |residual| / sigma_px > 5 (2 solves); "
      "residuals.csv marks them outlier = 1",
      "ceres: did not converge (NO_CONVERGENCE)"};
  const std::vector<std::string> ordered = FitFailuresFirst(warnings);
  ASSERT_EQ(ordered.size(), 5u);
  EXPECT_EQ(ordered[0].rfind("ceres: " + verdict + "; check the stated sigmas", 0), 0u)
      << ordered[0];
  EXPECT_NE(ordered[1].find("outlier = 1; check those markers"), std::string::npos);
  EXPECT_NE(ordered[2].find("(NO_CONVERGENCE); try a larger --max_iterations"),
            std::string::npos);
  EXPECT_EQ(ordered[3], warnings[0]);
  EXPECT_EQ(ordered[4], warnings[2]);
  EXPECT_EQ(FitFailuresFirst(ordered), ordered);  // advice is added once
  EXPECT_EQ(StderrWarningLine("calibrate", ordered[0]),
            "boresight calibrate: WARNING: " + ordered[0]);
  EXPECT_EQ(StderrWarningLine("calibrate", warnings[0]),
            "boresight calibrate: warning: " + warnings[0]);
}

TEST(FitWarningsTest, Sigma0FarFromOneIsSaidOnlyWhenTheTestIsSilent) {
  // 3 degrees of freedom: sigma0 = 2.5 has p = 0.03 (two-sided), not rejected at 1 %.
  EXPECT_EQ(Sigma0Warning(2.5, 3, 0.03),
            "sigma0 = 2.5 with only 3 degrees of freedom: the chi-square test cannot "
            "reject it (p = 0.03), but the stated sigmas may be off by that factor: "
            "check them (boresight validate --diagnose)");
  EXPECT_TRUE(IsFitFailure(Sigma0Warning(2.5, 3, 0.03)));
  EXPECT_NE(Sigma0Warning(0.4, 3, 0.2), "");
  EXPECT_EQ(Sigma0Warning(2.0, 3, 0.2), "");  // at the threshold: within
  EXPECT_EQ(Sigma0Warning(0.5, 3, 0.2), "");
  EXPECT_EQ(Sigma0Warning(2.5, 30, 1e-9), "");  // rejected: ChiSquareVerdict says it
  EXPECT_EQ(Sigma0Warning(std::nullopt, 0, std::nullopt), "");
}

}  // namespace
}  // namespace boresight::io
