// Random streams: reproducible from (seed, run, purpose), distinct across them, and with
// the moments of their distributions.
#include "ba/sim/random.h"

#include <gtest/gtest.h>

#include <cmath>

namespace boresight {
namespace {

TEST(RandomStreamTest, SameNameSameNumbers) {
  RandomStream a(42, 3, StreamPurpose::kImages), b(42, 3, StreamPurpose::kImages);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.Gaussian(), b.Gaussian());
}

TEST(RandomStreamTest, RunSeedAndPurposeEachChangeTheStream) {
  RandomStream base(42, 3, StreamPurpose::kImages);
  RandomStream run(42, 4, StreamPurpose::kImages);
  RandomStream seed(43, 3, StreamPurpose::kImages);
  RandomStream purpose(42, 3, StreamPurpose::kPoints);
  const double x = base.Uniform();
  EXPECT_NE(x, run.Uniform());
  EXPECT_NE(x, seed.Uniform());
  EXPECT_NE(x, purpose.Uniform());
}

TEST(RandomStreamTest, HighSeedBitsMatter) {
  RandomStream a(1, 0, StreamPurpose::kCamera),
      b(1 + (uint64_t{1} << 40), 0, StreamPurpose::kCamera);
  EXPECT_NE(a.Uniform(), b.Uniform());
}

TEST(RandomStreamTest, GaussianMoments) {
  // n = 200000: the mean has sd 1/sqrt(n) = 0.0022 and the variance sd sqrt(2/n) =
  // 0.0032; the tolerances are 5 of those.
  RandomStream rng(7, 0, StreamPurpose::kObservations);
  const int n = 200000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double g = rng.Gaussian();
    sum += g;
    sum2 += g * g;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.011);
  EXPECT_NEAR(sum2 / n, 1.0, 0.016);
}

TEST(RandomStreamTest, UniformRange) {
  RandomStream rng(9, 1, StreamPurpose::kPoints);
  double lo = 1.0, hi = -1.0;
  for (int i = 0; i < 10000; ++i) {
    const double u = rng.Uniform(-2.0, 3.0);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  EXPECT_GE(lo, -2.0);
  EXPECT_LT(hi, 3.0);
  EXPECT_LT(lo, -1.99);
  EXPECT_GT(hi, 2.99);
}

}  // namespace
}  // namespace boresight
