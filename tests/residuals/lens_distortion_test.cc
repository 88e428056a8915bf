// BrownConrady (ba/geometry/lens_distortion.h): the forward map against FLIGHT-DATA.md's
// formulas written out, its pieces J_xd_x and J_xd_c against numerical differences,
// the exact pinhole case, Undistort round trips over a wide frame, and the refusals of
// a folding distortion (Undistort, IsInvertibleOver) naming the coefficients.
#include "ba/geometry/lens_distortion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

#include "tests/residuals/residual_test_util.h"

namespace boresight {
namespace testing {
namespace {

// The formulas as the spec writes them, with no shared code.
Eigen::Vector2d SpecDistort(const double* c, const Eigen::Vector2d& p) {
  const double x = p.x(), y = p.y(), r2 = x * x + y * y;
  const double radial = 1 + c[0] * r2 + c[1] * r2 * r2 + c[2] * r2 * r2 * r2;
  return {x * radial + 2 * c[3] * x * y + c[4] * (r2 + 2 * x * x),
          y * radial + c[3] * (r2 + 2 * y * y) + 2 * c[4] * x * y};
}

// 4th-order central difference of f at v along each coordinate, step h.
template <int N>
Eigen::Matrix<double, 2, N> Numeric(
    const std::function<Eigen::Vector2d(const Eigen::Matrix<double, N, 1>&)>& f,
    const Eigen::Matrix<double, N, 1>& v, double h) {
  Eigen::Matrix<double, 2, N> j;
  for (int i = 0; i < N; ++i) {
    Eigen::Matrix<double, N, 1> e = Eigen::Matrix<double, N, 1>::Zero();
    e[i] = h;
    j.col(i) = (8.0 * (f(v + e) - f(v - e)) - (f(v + 2 * e) - f(v - 2 * e))) / (12.0 * h);
  }
  return j;
}

// Wide-angle lenses for the 60 deg frame: a barrel (5 % at the corner) and a pincushion.
std::vector<BrownConrady> WideLenses() {
  return {{-0.12, -0.08, -0.025, 5e-4, -3e-4}, {0.09, 0.02, 0.01, -4e-4, 6e-4}};
}
// A narrow-field lens for our 12000 px camera (corner radius 0.038; 0.25 px of radial
// distortion at the corner); its large k3 would fold by r = 0.59, far outside its frame.
const BrownConrady kNarrowLens{-2e-2, 0.3, -4.0, 2e-5, -1e-5};

std::vector<BrownConrady> RealisticLenses() {
  std::vector<BrownConrady> lenses = WideLenses();
  lenses.push_back(kNarrowLens);
  return lenses;
}

// Distorted normalised points of a grid of `cols` x `rows` pixel centres (corners
// included) are undistorted and distorted again; the largest error in pixels.
double RoundTripOverFrame(const BrownConrady& d, const PinholeCamera& camera, int cols,
                          int rows) {
  const double f_px = camera.focal_m / camera.pixel_m;
  double worst_px = 0.0;
  for (int i = 0; i <= 40; ++i) {
    for (int j = 0; j <= 30; ++j) {
      const Eigen::Vector2d pixel((cols - 1) * i / 40.0, (rows - 1) * j / 30.0);
      const Eigen::Vector2d xd((pixel.x() - camera.cx_px) / f_px,
                               (pixel.y() - camera.cy_px) / f_px);
      Eigen::Vector2d x;
      std::string error;
      EXPECT_TRUE(Undistort(d, xd, &x, &error)) << error;
      if (!error.empty()) return INFINITY;
      const double error_px = f_px * (d.Distort(x) - xd).norm();
      EXPECT_LT(error_px, 1e-6) << d.Describe() << " pixel " << pixel.transpose();
      worst_px = std::max(worst_px, error_px);
    }
  }
  return worst_px;
}

TEST(DistortionTest, ForwardMapIsTheSpecsFormula) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-0.7, 0.7);
  for (const BrownConrady& d : RealisticLenses()) {
    const double c[5] = {d.k1, d.k2, d.k3, d.p1, d.p2};
    const BrownConrady copy = BrownConrady::FromArray(c);
    EXPECT_EQ(copy.Describe(), d.Describe());
    for (int n = 0; n < 500; ++n) {
      const Eigen::Vector2d x(u(rng), u(rng));
      EXPECT_LT((d.Distort(x) - SpecDistort(c, x)).norm(), 1e-15);
      EXPECT_EQ(x + d.Displacement(x), d.Distort(x));
    }
  }
}

TEST(DistortionTest, JacobianPiecesMatchNumericalDifferences) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-0.7, 0.7);
  double worst_x = 0.0, worst_c = 0.0;
  for (const BrownConrady& d : RealisticLenses()) {
    const Eigen::Matrix<double, 5, 1> c(d.k1, d.k2, d.k3, d.p1, d.p2);
    for (int n = 0; n < 300; ++n) {
      const Eigen::Vector2d x(u(rng), u(rng));
      Eigen::Matrix2d j_x;
      Matrix25 j_c;
      d.Distort(x, &j_x, &j_c);
      // J_xd_x: polynomial of degree 7, step 1e-4: truncation ~1e-16, rounding ~1e-12.
      const Eigen::Matrix2d n_x =
          Numeric<2>([&](const Eigen::Vector2d& p) { return d.Distort(p); }, x, 1e-4);
      // J_xd_c: linear in the coefficients, so any step is exact up to rounding.
      const Matrix25 n_c = Numeric<5>(
          [&](const Eigen::Matrix<double, 5, 1>& v) {
            return BrownConrady::FromArray(v.data()).Distort(x);
          },
          c, 1e-3);
      const double e_x = (j_x - n_x).norm() / j_x.norm();
      const double e_c = (j_c - n_c).norm() / j_c.norm();
      EXPECT_LT(e_x, 1e-10) << d.Describe() << " x " << x.transpose();
      EXPECT_LT(e_c, 1e-10) << d.Describe() << " x " << x.transpose();
      worst_x = std::max(worst_x, e_x);
      worst_c = std::max(worst_c, e_c);
    }
  }
  std::printf("[ measured ] J_xd_x vs numeric %.3g, J_xd_c vs numeric %.3g (relative)\n",
              worst_x, worst_c);
}

TEST(DistortionTest, ZeroCoefficientsAreExactlyThePinhole) {
  const BrownConrady none;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int n = 0; n < 10000; ++n) {
    const Eigen::Vector2d x(u(rng), u(rng));
    Eigen::Matrix2d j;
    Matrix25 j_c;
    ASSERT_EQ(none.Distort(x, &j, &j_c), x);
    ASSERT_EQ(j, Eigen::Matrix2d::Identity());
    Eigen::Vector2d back;
    std::string error;
    ASSERT_TRUE(Undistort(none, x, &back, &error)) << error;
    ASSERT_EQ(back, x);
  }
}

// 41 x 31 grids over the wide frame (f = 4433 px) and over our camera's (f = 2.2e5 px),
// corners included: below 1e-6 px.
TEST(DistortionTest, UndistortRoundTripsOverTheWholeFrame) {
  double worst_wide = 0.0;
  for (const BrownConrady& d : WideLenses())
    worst_wide = std::max(worst_wide,
                          RoundTripOverFrame(d, WideFieldCamera(), kWideCols, kWideRows));
  const double worst_narrow =
      RoundTripOverFrame(kNarrowLens, OurCamera(), kSensorPx, kSensorPx);
  std::printf(
      "[ measured ] Undistort round trip: wide frame max %.3g px, narrow %.3g px\n",
      worst_wide, worst_narrow);
}

TEST(DistortionTest, UndistortRefusesBeyondAFoldNamingTheCoefficients) {
  // r (1 - 0.5 r^2) has its maximum xd = 0.544 at r = 0.816: beyond it there is no x,
  // and Newton reaches the fold (det J_xd_x = (1 - 0.5 r^2)(1 - 1.5 r^2) <= 0).
  const BrownConrady folding{-0.5, 0.0, 0.0, 0.0, 0.0};
  Eigen::Vector2d x;
  std::string error;
  EXPECT_FALSE(Undistort(folding, Eigen::Vector2d(0.45, 0.4), &x, &error));
  EXPECT_NE(error.find("k1=-0.5, k2=0, k3=0, p1=0, p2=0"), std::string::npos) << error;
  EXPECT_NE(error.find("xd = (0.45, 0.4)"), std::string::npos) << error;
  // Inside the fold it converges.
  EXPECT_TRUE(Undistort(folding, Eigen::Vector2d(0.3, 0.2), &x, &error)) << error;
  EXPECT_LT((folding.Distort(x) - Eigen::Vector2d(0.3, 0.2)).norm(), 1e-14);
}

TEST(DistortionTest, UndistortRefusesWhatDoesNotConverge) {
  const BrownConrady lens = RealisticLenses()[0];
  Eigen::Vector2d x(7, 7);
  std::string error;
  UndistortOptions one_step;
  one_step.max_iterations = 1;
  EXPECT_FALSE(Undistort(lens, Eigen::Vector2d(0.4, 0.3), &x, &error, one_step));
  EXPECT_NE(error.find("did not converge"), std::string::npos) << error;
  EXPECT_NE(error.find(lens.Describe()), std::string::npos) << error;
  EXPECT_EQ(x, Eigen::Vector2d(7, 7));  // untouched
  EXPECT_FALSE(Undistort(lens, Eigen::Vector2d(NAN, 0.3), &x, &error));
  EXPECT_NE(error.find("did not converge"), std::string::npos) << error;
}

TEST(DistortionTest, IsInvertibleOverFindsTheFoldRadius) {
  for (const BrownConrady& d : WideLenses()) {
    std::string why;
    EXPECT_TRUE(IsInvertibleOver(d, 1.2 * WideCornerRadius(), &why)) << why;
  }
  std::string narrow_why;
  EXPECT_TRUE(IsInvertibleOver(kNarrowLens, 0.05, &narrow_why)) << narrow_why;
  EXPECT_FALSE(IsInvertibleOver(kNarrowLens, 0.7, &narrow_why));
  // k1 = -0.5: d(r R)/dr = 1 - 1.5 r^2 vanishes at r = sqrt(2/3) = 0.8165 (det J_xd_x
  // = (1 - 0.5 r^2)(1 - 1.5 r^2) with it), in every direction.
  const BrownConrady folding{-0.5, 0.0, 0.0, 0.0, 0.0};
  std::string why;
  EXPECT_TRUE(IsInvertibleOver(folding, 0.8, &why)) << why;
  EXPECT_FALSE(IsInvertibleOver(folding, 0.9, &why));
  EXPECT_NE(why.find("k1=-0.5, k2=0, k3=0, p1=0, p2=0"), std::string::npos) << why;
  EXPECT_NE(why.find("folds at normalised radius 0.81649658"), std::string::npos) << why;
  EXPECT_NE(why.find("corner radius 0.9"), std::string::npos) << why;
  // A decentering-only fold is direction dependent; the nearest one is reported.
  const BrownConrady tilted{0.0, 0.0, 0.0, 0.0, 0.5};
  EXPECT_FALSE(IsInvertibleOver(tilted, 1.0, &why));
  EXPECT_NE(why.find("p2=0.5"), std::string::npos) << why;
  EXPECT_FALSE(IsInvertibleOver(folding, 0.0, &why));
  EXPECT_FALSE(IsInvertibleOver(folding, NAN, &why));
}

}  // namespace
}  // namespace testing
}  // namespace boresight
