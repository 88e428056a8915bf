// Chi-square CDF and quantile against closed forms and published table values.
#include "ba/stats/chi_square.h"

#include <gtest/gtest.h>

#include <cmath>

namespace boresight {
namespace {

TEST(ChiSquareTest, ClosedFormsForTwoAndOneDegrees) {
  // dof 2: F(x) = 1 - exp(-x/2); dof 1: F(x) = erf(sqrt(x/2)).
  for (double x : {0.01, 0.5, 2.0, 7.0, 30.0}) {
    EXPECT_NEAR(ChiSquareCdf(x, 2.0), 1.0 - std::exp(-x / 2.0), 1e-14) << x;
    EXPECT_NEAR(ChiSquareCdf(x, 1.0), std::erf(std::sqrt(x / 2.0)), 1e-14) << x;
  }
}

TEST(ChiSquareTest, QuantilesMatchTables) {
  // Abramowitz & Stegun table 26.8 / any chi-square table.
  EXPECT_NEAR(ChiSquareQuantile(0.95, 1.0), 3.841459, 1e-5);
  EXPECT_NEAR(ChiSquareQuantile(0.975, 3.0), 9.348404, 1e-5);
  EXPECT_NEAR(ChiSquareQuantile(0.025, 3.0), 0.215795, 1e-5);
  EXPECT_NEAR(ChiSquareQuantile(0.95, 100.0), 124.3421, 1e-3);
  EXPECT_NEAR(ChiSquareCdf(ChiSquareQuantile(0.3, 17.0), 17.0), 0.3, 1e-12);
}

}  // namespace
}  // namespace boresight
