// The exposures of tests/data/good_telemetry interpolated from its streams (ba/model/
// telemetry_exposure.h) against the closed forms its script wrote them from
// (make_good_telemetry.py): within each window the attitude turns about E axis 1 at a
// constant rate, C(t) = C_image Exp(-omega (t - t_image) e1), and the orbit is circular,
// R(t) = r (cos phi, 0, sin phi), phi = omega (t - t_nadir). CAM1's clock is 12 ms late.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "ba/calib/spec_entries.h"
#include "ba/calib/star_tracker_correlation.h"
#include "ba/geometry/rotation.h"
#include "ba/model/exposure.h"
#include "ba/model/units.h"
#include "io/image_set_io.h"
#include "tests/io/test_dirs.h"

namespace boresight::io::testing {
namespace {

constexpr double kRadiusM = 7048137.0;
constexpr double kSpeedMps = 7500.0;
constexpr double kOmega = kSpeedMps / kRadiusM;

ImageSet Read(const std::string& name) {
  ImageSet set;
  std::string error;
  EXPECT_TRUE(ReadImageSet(DataDir() + "/" + name, &set, &error)) << error;
  return set;
}

TEST(TelemetryExposureTest, PosesRatesAndSigmasFollowTheStreamsClosedForms) {
  const ImageSet streams = Read("good_telemetry");
  const ImageSet good = Read("good");  // the same exposures with images.csv poses
  std::vector<Exposure> e;
  std::string error;
  ASSERT_TRUE(ComputeExposures(streams, &e, &error)) << error;
  ASSERT_EQ(e.size(), good.images.size());
  UtcTime nadir;
  ASSERT_TRUE(ParseIsoUtc("2026-06-21T10:15:10.25Z", &nadir, &error));
  for (size_t i = 0; i < e.size(); ++i) {
    const Image& image = good.images[i];
    SCOPED_TRACE(image.id);
    const double offset = streams.cameras[image.camera].time_offset_s;  // 0.012 or 0
    const Eigen::Matrix3d c_expected =
        image.q_attitude.toRotationMatrix() *
        ExpRotation(Eigen::Vector3d(-kOmega * offset, 0.0, 0.0));
    // A constant rate is reproduced to rounding (1e-12 rad ~ 2e-7 arcsec).
    EXPECT_LT(RotationDistance(e[i].c_je, c_expected), 1e-11);
    EXPECT_LT((e[i].rate_rad_s - Eigen::Vector3d(-kOmega, 0.0, 0.0)).norm(), 1e-12);
    EXPECT_LT(e[i].rate_dot_rad_s2.norm(), 1e-12);
    const double phi = kOmega * SecondsBetween(nadir, AddSeconds(image.time, offset));
    const Eigen::Vector3d r(kRadiusM * std::cos(phi), 0.0, kRadiusM * std::sin(phi));
    const Eigen::Vector3d v(-kSpeedMps * std::sin(phi), 0.0, kSpeedMps * std::cos(phi));
    // Cubic Hermite at 1 Hz on this orbit: r omega^4 h^4 / 384 ~ 1e-8 m.
    EXPECT_LT((e[i].position_m - r).norm(), 1e-6);
    EXPECT_LT((e[i].velocity_mps - v).norm(), 1e-5);
    EXPECT_LT((e[i].acceleration_mps2 + kOmega * kOmega * r).norm(), 1e-4);
    // Sigmas: white 0.4, 0.4, 4 arcsec per sample plus Gauss-Markov 1, 1, 5 arcsec; an
    // exposure on a sample (CAM2) takes that sample's, one 12 ms after it (CAM1) a
    // weighted mean's, a little less white noise.
    const Eigen::Vector3d on_sample(std::hypot(0.4, 1.0), std::hypot(0.4, 1.0),
                                    std::hypot(4.0, 5.0));
    const Eigen::Vector3d sigma_arcsec = e[i].sigma_st_rad * kRadToArcsec;
    // The ephemeris is sampled on whole seconds with velocities (cubic Hermite): at the
    // fraction s of its interval the position weights are h00 = 2s^3 - 3s^2 + 1 and
    // h01 = 1 - h00 (the velocities are taken as exact).
    const double t = SecondsBetween(streams.telemetry->ephemeris.samples.front().time,
                                    AddSeconds(image.time, offset));
    const double s = t - std::floor(t);
    const double h00 = 2 * s * s * s - 3 * s * s + 1;
    EXPECT_NEAR(e[i].sigma_pos_m, 2.0 * std::hypot(h00, 1.0 - h00), 1e-9);
    if (offset == 0.0) {
      EXPECT_LT((sigma_arcsec - on_sample).norm(), 1e-6);
      ASSERT_EQ(e[i].attitude_weights.size(), 1u);
      EXPECT_LT((e[i].attitude_weights[0].weight - Eigen::Matrix3d::Identity()).norm(), 1e-6);
    } else {
      for (int a = 0; a < 3; ++a) {
        EXPECT_LT(sigma_arcsec[a], on_sample[a]);
        EXPECT_GT(sigma_arcsec[a], 0.9 * on_sample[a]);
      }
      EXPECT_GE(e[i].attitude_weights.size(), 2u);
    }
  }
}

TEST(TelemetryExposureTest, AnExposureOutsideAStreamOrInAGapIsRefusedByName) {
  const ImageSet streams = Read("good_telemetry");
  struct Case {
    double shift_s;
    double max_gap_s;
    std::string message;
  };
  const Case cases[] = {
      {3.0, 0.0,
       "images.csv: image 'I1' at 2026-06-21T10:15:06.262000Z (t_utc "
       "2026-06-21T10:15:06.250000Z + time_offset_s 0.012 s): expected an epoch between "
       "samples at most 1.25 s apart (--max_gap_s), found it in a gap of 3 s of "
       "attitude.csv (2026-06-21T10:15:05.250000Z to 2026-06-21T10:15:08.250000Z)"},
      {-10.0, 0.0,
       "images.csv: image 'I1' at 2026-06-21T10:14:53.262000Z (t_utc "
       "2026-06-21T10:14:53.250000Z + time_offset_s 0.012 s): expected an epoch within "
       "attitude.csv (2026-06-21T10:15:01.250000Z to 2026-06-21T10:15:26.250000Z), found "
       "one before its first sample (no extrapolation)"},
  };
  for (const Case& c : cases) {
    ImageSet set = streams;
    set.telemetry->max_gap_s = c.max_gap_s;
    set.images[0].time = AddSeconds(set.images[0].time, c.shift_s);
    set.images[0].t_utc = FormatIsoUtc(set.images[0].time);
    std::vector<Exposure> e;
    std::string error;
    EXPECT_FALSE(ComputeExposures(set, &e, &error));
    EXPECT_EQ(error, c.message);
  }
  // --max_gap_s 4 s lets the 3 s gap through: the epoch is then interpolated.
  ImageSet set = streams;
  set.telemetry->max_gap_s = 4.0;
  set.images[0].time = AddSeconds(set.images[0].time, 3.0);
  std::vector<Exposure> e;
  std::string error;
  EXPECT_TRUE(ComputeExposures(set, &e, &error)) << error;
}

TEST(TelemetryExposureTest, AClockOffsetWithImagesCsvPosesIsRefused) {
  ImageSet set = Read("good");
  set.cameras[1].sigma_time_offset_s = 0.002;
  std::vector<Exposure> e;
  std::string error;
  EXPECT_FALSE(ComputeExposures(set, &e, &error));
  EXPECT_EQ(error,
            "camera.csv: camera 'CAM2': expected no time_offset_s or sigma_time_offset_s "
            "without telemetry streams (attitude.csv, ephemeris.csv), found a clock offset "
            "with images.csv poses");
}

}  // namespace
}  // namespace boresight::io::testing

namespace boresight::io::testing {
namespace {

// The joint star-tracker prior of good_telemetry: its windows share no samples, so two
// exposures are correlated by the Gauss-Markov part alone, 1, 1, 5 arcsec with tau 300 s:
// gm^2 exp(-dt / 300) between exposures dt apart; the diagonal is each exposure's sigma.
TEST(StarTrackerCorrelationTest, GaussMarkovAcrossExposuresWhiteWithinOne) {
  const ImageSet set = Read("good_telemetry");
  std::vector<Exposure> e;
  std::string error;
  ASSERT_TRUE(ComputeExposures(set, &e, &error)) << error;
  const std::vector<int> images = {0, 1, 2, 3};
  const Eigen::MatrixXd cov = StarTrackerCovariance(set, e, images);
  const Eigen::Vector3d gm = Eigen::Vector3d(1.0, 1.0, 5.0) * kArcsecToRad;
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      const Eigen::Matrix3d block = cov.block<3, 3>(3 * a, 3 * b);
      if (a == b) {
        EXPECT_LT((block.diagonal().cwiseSqrt() - e[a].sigma_st_rad).norm(), 1e-15);
        continue;
      }
      const double dt = std::abs(SecondsBetween(e[a].epoch, e[b].epoch));
      const Eigen::Matrix3d expected =
          std::exp(-dt / 300.0) * Eigen::Matrix3d(gm.array().square().matrix().asDiagonal());
      EXPECT_LT((block - expected).norm(), 1e-12 * expected.norm()) << a << " " << b;
    }
  }
  // In a problem the four independent priors become one group of 12 residuals.
  ProblemSpec spec;
  AddCameraAndImageEntries(set, e, {}, false, InteriorSelection{}, true, true, &spec);
  CorrelateStarTrackerErrors(set, e, &spec);
  ASSERT_EQ(spec.attitude_groups.size(), 1u);
  EXPECT_EQ(spec.attitude_groups[0].images, images);
  for (const ImageSpec& im : spec.images) EXPECT_FALSE(im.attitude_sigma_rad.has_value());
  EXPECT_LT((spec.attitude_groups[0].covariance - cov).norm(), 1e-30);
}

}  // namespace
}  // namespace boresight::io::testing
