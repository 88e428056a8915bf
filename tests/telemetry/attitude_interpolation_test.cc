// Attitude interpolation: a truth turning at the orbital rate about one axis and pitching
// at ~0.5 deg/s with angular acceleration about another, sampled at 4 Hz, checked 20
// times per interval against the analytic rotation, rate and rate derivative; rate and
// rate derivative against central differences of At(); C1 across samples; exactness at
// the samples, for a constant rate and for a quadratic angle about a fixed axis on
// uneven spacing; 2 and 3 samples; bad input.
#include "ba/telemetry/attitude_interpolation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "ba/geometry/rotation.h"

namespace boresight {
namespace {

// A measured error for the XML report (--gtest_output=xml), in %g form.
std::string Sci(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

constexpr double kDeg = M_PI / 180.0;
constexpr double kArcsec = kDeg / 3600.0;

// C(t) = C0 Exp(n t z) Exp(alpha(t) x), alpha = w0 t + a t^2 / 2: the orbital frame's
// turn (n) and a pitch manoeuvre about x. Body rate B^T n z + alpha' x (B = Exp(alpha
// x)); its derivative -alpha' x cross (B^T n z) + alpha'' x.
struct ManoeuvreTruth {
  Eigen::Matrix3d c0 = ExpRotation(Eigen::Vector3d(0.4, -1.1, 2.0));
  double n_rad_s = 1.067e-3;     // 670 km orbit
  double w0_rad_s = 0.5 * kDeg;  // pitch rate at t = 0
  double a_rad_s2 = 0.01 * kDeg;

  double Alpha(double t) const { return w0_rad_s * t + 0.5 * a_rad_s2 * t * t; }
  double AlphaDot(double t) const { return w0_rad_s + a_rad_s2 * t; }
  Eigen::Matrix3d C(double t) const {
    return c0 * ExpRotation(n_rad_s * t * Eigen::Vector3d::UnitZ()) *
           ExpRotation(Alpha(t) * Eigen::Vector3d::UnitX());
  }
  Eigen::Vector3d Rate(double t) const {
    const Eigen::Matrix3d b = ExpRotation(Alpha(t) * Eigen::Vector3d::UnitX());
    return b.transpose() * (n_rad_s * Eigen::Vector3d::UnitZ()) +
           AlphaDot(t) * Eigen::Vector3d::UnitX();
  }
  Eigen::Vector3d RateDot(double t) const {
    const Eigen::Matrix3d b = ExpRotation(Alpha(t) * Eigen::Vector3d::UnitX());
    return -(AlphaDot(t) * Eigen::Vector3d::UnitX())
                .cross(b.transpose() * (n_rad_s * Eigen::Vector3d::UnitZ())) +
           a_rad_s2 * Eigen::Vector3d::UnitX();
  }
};

template <class Truth>
AttitudeInterpolator Sampled(const Truth& truth, const std::vector<double>& t) {
  std::vector<Eigen::Quaterniond> q;
  for (double ti : t) q.emplace_back(truth.C(ti));
  AttitudeInterpolator interpolator;
  std::string error;
  EXPECT_TRUE(AttitudeInterpolator::Create(t, q, &interpolator, &error)) << error;
  return interpolator;
}

std::vector<double> Uniform(double t0, double t1, double dt) {
  std::vector<double> t;
  for (int k = 0; t0 + k * dt <= t1 + 1e-9; ++k) t.push_back(t0 + k * dt);
  return t;
}

struct MaxErrors {
  double rotation_rad = 0.0, rate_rad_s = 0.0, rate_dot_rad_s2 = 0.0;
};

// `per_interval` points in every interval (ends included) against the analytic truth.
MaxErrors DenseErrors(const AttitudeInterpolator& interpolator,
                      const ManoeuvreTruth& truth, int per_interval) {
  MaxErrors e;
  const std::vector<double>& t = interpolator.times_s();
  for (size_t k = 0; k + 1 < t.size(); ++k) {
    for (int i = 0; i <= per_interval; ++i) {
      const double x = t[k] + (t[k + 1] - t[k]) * i / per_interval;
      const AttitudeState s = interpolator.At(x);
      e.rotation_rad = std::max(e.rotation_rad, RotationDistance(s.c, truth.C(x)));
      e.rate_rad_s = std::max(e.rate_rad_s, (s.rate_rad_s - truth.Rate(x)).norm());
      e.rate_dot_rad_s2 =
          std::max(e.rate_dot_rad_s2, (s.rate_dot_rad_s2 - truth.RateDot(x)).norm());
    }
  }
  return e;
}

// The truth's third time derivative of the rotation vector relative to a sample is
// dominated by the rate times its derivative, |omega| |omega_dot| (the alpha'^2 n and
// alpha'' n terms are 10 times smaller): over [-30, 30] s |omega| <= 0.8 deg/s = 1.4e-2
// rad/s, |omega_dot| <= a + alpha' n = 1.9e-4 rad/s^2: d3 = 2.7e-6 rad/s^3, taken twice
// for the remaining terms.
constexpr double kThirdDerivative = 2 * 1.4e-2 * 1.9e-4;

TEST(AttitudeInterpolationTest, ManoeuvreAt4HzIsWithinAHundredthOfAnArcsecond) {
  const ManoeuvreTruth truth;
  const double h = 0.25;
  const AttitudeInterpolator interpolator = Sampled(truth, Uniform(-30.0, 30.0, h));
  const MaxErrors e = DenseErrors(interpolator, truth, 20);
  RecordProperty("max_rotation_error_arcsec", Sci(e.rotation_rad / kArcsec));
  RecordProperty("max_rate_error_rad_s", Sci(e.rate_rad_s));
  RecordProperty("max_rate_dot_error_rad_s2", Sci(e.rate_dot_rad_s2));
  EXPECT_LT(e.rotation_rad, 0.01 * kArcsec);
  // Sample rates are second-order differences: error h^2/6 d3 inside, h^2/3 d3 at the
  // one-sided ends (2e-8 rad/s here); the cubic between them adds O(h^3), less.
  EXPECT_LT(e.rate_rad_s, h * h / 3 * kThirdDerivative);
  // rate_dot is the cubic's second derivative: first order, h d3 plus the sample rates'
  // error over h (6 h^2/3 d3 / h), 2.7e-6 rad/s^2 against a truth of 1.7e-4.
  EXPECT_LT(e.rate_dot_rad_s2, 3 * h * kThirdDerivative);
}

TEST(AttitudeInterpolationTest, UnevenSpacingKeepsTheAccuracyOfItsLongestInterval) {
  const ManoeuvreTruth truth;
  // Steps cycling through 0.1, 0.25, 0.4, 0.15 s: the longest is 0.4 s.
  std::vector<double> t = {-20.0};
  const double steps[] = {0.1, 0.25, 0.4, 0.15};
  for (int k = 0; t.back() < 20.0; ++k) t.push_back(t.back() + steps[k % 4]);
  const AttitudeInterpolator interpolator = Sampled(truth, t);
  const MaxErrors e = DenseErrors(interpolator, truth, 20);
  RecordProperty("max_rotation_error_arcsec", Sci(e.rotation_rad / kArcsec));
  EXPECT_LT(e.rotation_rad, 0.01 * kArcsec);
  // Uneven quadratics: rate error h_- h_+ / 6 d3, at most 0.4^2 / 3 d3 with the ends.
  EXPECT_LT(e.rate_rad_s, 0.4 * 0.4 / 3 * kThirdDerivative);
}

// C(t) = C0 Exp(theta(t) axis), theta quadratic: every relative rotation vector is
// (theta_j - theta_k) axis, exactly quadratic in time, so the sample rates (uneven, ends
// included) are exact and the Hermite cubic reproduces it (J_r^{-1} is 1 on the axis).
struct FixedAxisTruth {
  Eigen::Matrix3d c0 = ExpRotation(Eigen::Vector3d(-0.2, 0.9, 0.3));
  Eigen::Vector3d axis = Eigen::Vector3d(1.0, 2.0, -2.0).normalized();
  double w_rad_s = 0.02, a_rad_s2 = 0.004;  // 0.004 (a) may be 0: constant rate
  double Theta(double t) const { return w_rad_s * t + 0.5 * a_rad_s2 * t * t; }
  Eigen::Matrix3d C(double t) const { return c0 * ExpRotation(Theta(t) * axis); }
  Eigen::Vector3d Rate(double t) const { return (w_rad_s + a_rad_s2 * t) * axis; }
};

TEST(AttitudeInterpolationTest, QuadraticAngleAboutAFixedAxisIsExactOnUnevenSpacing) {
  for (double a : {0.0, 0.004}) {  // constant rate, then constant acceleration
    FixedAxisTruth truth;
    truth.a_rad_s2 = a;
    for (std::vector<double> t : {std::vector<double>{0.0, 0.3, 0.45, 1.2, 1.3, 2.0, 3.1},
                                  std::vector<double>{0.0, 0.7, 1.0}}) {
      const AttitudeInterpolator interpolator = Sampled(truth, t);
      for (double x = t.front(); x <= t.back(); x += 0.01) {
        const AttitudeState s = interpolator.At(x);
        // Exact but for rounding of products of a few rotations (1e-16 each) and of the
        // rate quadratics (1e-16 / 0.1 s).
        EXPECT_LT(RotationDistance(s.c, truth.C(x)), 1e-12) << "a " << a << " t " << x;
        EXPECT_LT((s.rate_rad_s - truth.Rate(x)).norm(), 1e-12)
            << "a " << a << " t " << x;
        EXPECT_LT((s.rate_dot_rad_s2 - a * truth.axis).norm(), 1e-12)
            << "a " << a << " t " << x;
      }
    }
  }
}

TEST(AttitudeInterpolationTest, ConstantBodyRateIsReproducedWithTwoSamples) {
  // C(t) = C0 Exp(omega t) has the constant body rate omega; 2 samples 0.9 rad apart.
  const Eigen::Matrix3d c0 = ExpRotation(Eigen::Vector3d(0.3, 0.2, -0.1));
  const Eigen::Vector3d omega(0.3, -0.5, 0.7);
  const double h = 0.9 / omega.norm();
  AttitudeInterpolator interpolator;
  std::string error;
  ASSERT_TRUE(AttitudeInterpolator::Create(
      {5.0, 5.0 + h},
      {Eigen::Quaterniond(c0), Eigen::Quaterniond(c0 * ExpRotation(omega * h))},
      &interpolator, &error))
      << error;
  for (int i = 0; i <= 20; ++i) {
    const double tau = h * i / 20;
    const AttitudeState s = interpolator.At(5.0 + tau);
    EXPECT_LT(RotationDistance(s.c, c0 * ExpRotation(omega * tau)), 1e-12) << "i " << i;
    EXPECT_LT((s.rate_rad_s - omega).norm(), 1e-12) << "i " << i;
    EXPECT_LT(s.rate_dot_rad_s2.norm(), 1e-12) << "i " << i;
  }
}

TEST(AttitudeInterpolationTest, TwoSamplesOfAGeneralMotionUseTheirMeanRate) {
  const ManoeuvreTruth truth;
  const AttitudeInterpolator interpolator = Sampled(truth, {1.0, 1.5});
  const Eigen::Vector3d mean_rate =
      LogRotation(truth.C(1.0).transpose() * truth.C(1.5)) / 0.5;
  EXPECT_LT((interpolator.SampleRate(0) - mean_rate).norm(), 1e-15);
  EXPECT_LT((interpolator.SampleRate(1) - mean_rate).norm(), 1e-15);
  EXPECT_LT(RotationDistance(interpolator.At(1.0).c, truth.C(1.0)), 1e-15);
  EXPECT_LT(RotationDistance(interpolator.At(1.5).c, truth.C(1.5)), 1e-15);
  // Half way, a constant-rate arc between the two: within the curvature of the truth,
  // h^2/8 |omega_dot| = 6e-6 rad.
  EXPECT_LT(RotationDistance(interpolator.At(1.25).c, truth.C(1.25)), 1e-5);
}

// A fast, tumbling stream (1 Hz, |phi| per interval up to 0.5 rad, so RightJacobian's
// closed forms and the 0.1 rad switch of its time derivative are both crossed).
struct TumbleTruth {
  Eigen::Matrix3d C(double t) const {
    return ExpRotation(Eigen::Vector3d(0.1, -0.2, 0.3) * t) *
           ExpRotation(Eigen::Vector3d(0.02 * t * t, 0.1 * std::sin(t), 0.05 * t));
  }
};

// Rate from C(t)^T C(t +- d): (Log(C^T C(t+d)) - Log(C^T C(t-d))) / 2d = rate + O(d^2);
// d = 1e-4 s: truncation d^2 |rate''| ~ 1e-8 * 1 = 1e-8 at the tumble's rates, rounding
// 1e-16 / d = 1e-12. rate_dot from central differences of rate: likewise 1e-8.
void ExpectDerivativesMatchDifferences(const AttitudeInterpolator& interpolator,
                                       double tolerance) {
  const std::vector<double>& t = interpolator.times_s();
  const double d = 1e-4;
  for (size_t k = 0; k + 1 < t.size(); ++k) {
    for (double f : {0.01, 0.3, 0.5, 0.77, 0.99}) {  // t +- d stays in the interval
      const double x = t[k] + f * (t[k + 1] - t[k]);
      const AttitudeState s = interpolator.At(x);
      const AttitudeState plus = interpolator.At(x + d), minus = interpolator.At(x - d);
      const Eigen::Vector3d rate = (LogRotation(s.c.transpose() * plus.c) -
                                    LogRotation(s.c.transpose() * minus.c)) /
                                   (2 * d);
      const Eigen::Vector3d rate_dot = (plus.rate_rad_s - minus.rate_rad_s) / (2 * d);
      EXPECT_LT((rate - s.rate_rad_s).norm(), tolerance) << "t " << x;
      EXPECT_LT((rate_dot - s.rate_dot_rad_s2).norm(), tolerance) << "t " << x;
    }
  }
}

TEST(AttitudeInterpolationTest, RateAndRateDotMatchCentralDifferences) {
  // The manoeuvre's rates are 1e-2 rad/s: the truncation above is 1e-14, rounding wins.
  ExpectDerivativesMatchDifferences(Sampled(ManoeuvreTruth(), Uniform(-5.0, 5.0, 0.25)),
                                    1e-10);
  const AttitudeInterpolator tumble = Sampled(TumbleTruth(), Uniform(0.0, 8.0, 1.0));
  double max_step = 0.0;
  for (int k = 0; k < 8; ++k) {
    max_step = std::max(max_step, RotationDistance(tumble.At(k).c, tumble.At(k + 1).c));
  }
  ASSERT_GT(max_step, 0.2);  // the closed-form branches are exercised
  ExpectDerivativesMatchDifferences(tumble, 1e-7);
}

TEST(AttitudeInterpolationTest, RateIsContinuousAcrossSamplesAndSamplesAreExact) {
  for (const AttitudeInterpolator& interpolator :
       {Sampled(ManoeuvreTruth(), Uniform(-2.0, 2.0, 0.25)),
        Sampled(TumbleTruth(), Uniform(0.0, 8.0, 1.0))}) {
    const std::vector<double>& t = interpolator.times_s();
    for (size_t k = 0; k < t.size(); ++k) {
      const AttitudeState on = interpolator.At(t[k]);
      EXPECT_LT((on.rate_rad_s - interpolator.SampleRate(k)).norm(), 1e-15);
      if (k == 0 || k + 1 == t.size()) continue;
      // From the left: the end of interval k-1 (its cubic at tau = h), where the rate is
      // J_r(phi_k) J_r(phi_k)^{-1} omega_k; from the right the start of interval k.
      const double left_t = std::nextafter(t[k], -1e300);
      const AttitudeState left = interpolator.At(left_t);
      // Rotation and rate agree to rounding plus their change over one ulp of t.
      EXPECT_LT(RotationDistance(left.c, on.c), 1e-14) << "k " << k;
      EXPECT_LT((left.rate_rad_s - on.rate_rad_s).norm(), 1e-14) << "k " << k;
    }
  }
  // Exact at the samples: the stored sample rotations come back, ends included.
  const ManoeuvreTruth truth;
  const AttitudeInterpolator interpolator = Sampled(truth, Uniform(-2.0, 2.0, 0.25));
  for (double x : interpolator.times_s()) {
    EXPECT_LT(RotationDistance(interpolator.At(x).c, truth.C(x)), 1e-15) << "t " << x;
  }
}

TEST(AttitudeInterpolationTest, QuaternionSignsDoNotMatter) {
  const ManoeuvreTruth truth;
  const std::vector<double> t = Uniform(0.0, 3.0, 0.25);
  std::vector<Eigen::Quaterniond> q, flipped;
  for (size_t k = 0; k < t.size(); ++k) {
    q.emplace_back(truth.C(t[k]));
    flipped.push_back(q.back());
    if (k % 3 == 1) flipped.back().coeffs() *= -1.0;
  }
  AttitudeInterpolator a, b;
  std::string error;
  ASSERT_TRUE(AttitudeInterpolator::Create(t, q, &a, &error)) << error;
  ASSERT_TRUE(AttitudeInterpolator::Create(t, flipped, &b, &error)) << error;
  for (double x = 0.0; x <= 3.0; x += 0.05) {
    EXPECT_LT(RotationDistance(a.At(x).c, b.At(x).c), 1e-15);
    EXPECT_LT((a.At(x).rate_rad_s - b.At(x).rate_rad_s).norm(), 1e-15);
  }
}

TEST(AttitudeInterpolationTest, CreateRefusesBadInput) {
  const Eigen::Quaterniond id = Eigen::Quaterniond::Identity();
  AttitudeInterpolator out;
  std::string error;
  EXPECT_FALSE(AttitudeInterpolator::Create({0.0}, {id}, &out, &error));
  EXPECT_NE(error.find("at least 2"), std::string::npos) << error;
  EXPECT_FALSE(AttitudeInterpolator::Create({}, {}, &out, &error));
  EXPECT_FALSE(AttitudeInterpolator::Create({0.0, 1.0}, {id}, &out, &error));
  EXPECT_NE(error.find("one quaternion per sample"), std::string::npos) << error;
  EXPECT_FALSE(AttitudeInterpolator::Create({0.0, 2.0, 1.0}, {id, id, id}, &out, &error));
  EXPECT_NE(error.find("strictly increasing"), std::string::npos) << error;
  EXPECT_FALSE(AttitudeInterpolator::Create({1.0, 1.0}, {id, id}, &out, &error));
  EXPECT_NE(error.find("strictly increasing"), std::string::npos) << error;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(AttitudeInterpolator::Create({0.0, nan}, {id, id}, &out, &error));
  EXPECT_FALSE(AttitudeInterpolator::Create(
      {0.0, 1.0}, {id, Eigen::Quaterniond(0, 0, 0, 0)}, &out, &error));
  EXPECT_NE(error.find("non-zero quaternion"), std::string::npos) << error;
  EXPECT_FALSE(AttitudeInterpolator::Create(
      {0.0, 1.0}, {id, Eigen::Quaterniond(nan, 0, 0, 0)}, &out, &error));
  // 100 deg between two samples: the direction of turn is no longer certain.
  const Eigen::Quaterniond far(Eigen::AngleAxisd(100 * kDeg, Eigen::Vector3d::UnitY()));
  EXPECT_FALSE(AttitudeInterpolator::Create({0.0, 1.0}, {id, far}, &out, &error));
  EXPECT_NE(error.find("deg apart"), std::string::npos) << error;
  EXPECT_TRUE(AttitudeInterpolator::Create({0.0, 1.0}, {id, id}, &out, &error)) << error;
}

}  // namespace
}  // namespace boresight
