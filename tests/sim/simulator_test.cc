// The simulator against its own written truth and against the reader's exposure chain:
// observations reproject from the truth within the rounding, noise-free observations are
// exact projections of the measured data, pitches and the scene geometry are as asked,
// and the same (seed, run) gives the same set bit for bit.
#include "ba/sim/paper_scenarios.h"
#include "ba/sim/simulator.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "ba/geometry/rotation.h"
#include "ba/model/camera_model.h"
#include "ba/model/exposure.h"

namespace boresight {
namespace {

ScenarioOptions Table1() { return PaperTable1(); }

ScenarioOptions Table2() { return PaperTable2(); }

ScenarioOptions Table3() {
  ScenarioOptions o;
  o.n_markers = 0;
  o.object_grid_n = 4;
  o.aim = AimMode::kObject;
  o.aim_object = 7;
  o.pitches_rad = {24.8 * kDegToRad, -25.1 * kDegToRad};
  return o;
}

ScenarioOptions AllErrorsOff(ScenarioOptions o) {
  o.boresight_error = o.focal_error = false;
  o.star_tracker_error = o.gps_error = o.marker_error = o.rounding = false;
  o.centroid_sigma_px = 0.0;
  o.outlier_fraction = 0.0;
  return o;
}

struct SimRun {
  ImageSet set;
  SimulationReport report;
};

SimRun Simulated(const ScenarioOptions& o, uint64_t seed = 1, int run = 0) {
  SimRun r;
  std::string error;
  EXPECT_TRUE(Simulate(o, seed, run, &r.set, &error, &r.report)) << error;
  return r;
}

// Projection of truth point j in image k from the WRITTEN truth (degrees, quaternions,
// arcsec), as a reader of truth/ would compute it.
bool ProjectFromWrittenTruth(const ImageSet& set, int k, int j, Eigen::Vector2d* px) {
  const Truth& truth = *set.truth;
  const Camera& camera = set.cameras[0];
  const Truth::CameraTruth& ct = truth.cameras[0];
  const Eigen::Vector3d theta =
      Eigen::Vector3d(ct.t1_arcsec, ct.t2_arcsec, ct.t3_arcsec) * kArcsecToRad;
  const Eigen::Matrix3d c_jk =
      truth.images[k].q_je.toRotationMatrix() * CorrectedCek(theta, camera.CekModel());
  const Truth::PointTruth& pt = truth.points[j];
  const Eigen::Vector3d p =
      EcefFromGeodetic({pt.lat_deg * kDegToRad, pt.lon_deg * kDegToRad, pt.h_m});
  return ProjectToPixel(camera, ct.focal_m,
                        c_jk.transpose() * (p - truth.images[k].position_m), px);
}

TEST(SimulatorTest, ObservationsReprojectFromTruthWithinRounding) {
  for (const ScenarioOptions& o : {Table1(), Table2(), Table3()}) {
    for (int run = 0; run < 3; ++run) {
      const SimRun r = Simulated(o, 11, run);
      ASSERT_FALSE(r.set.observations.empty());
      for (const Observation& obs : r.set.observations) {
        Eigen::Vector2d px;
        ASSERT_TRUE(ProjectFromWrittenTruth(r.set, obs.image, obs.point, &px));
        // Rounding to pixel centres: at most half a pixel per axis (+ float slack).
        EXPECT_LE(std::abs(obs.col_px - px.x()), 0.5 + 1e-9);
        EXPECT_LE(std::abs(obs.row_px - px.y()), 0.5 + 1e-9);
        EXPECT_EQ(obs.col_px, std::round(obs.col_px));
        EXPECT_NEAR(obs.sigma_px, std::sqrt(1.0 / 12.0), 1e-15);
      }
    }
  }
}

TEST(SimulatorTest, NoiseFreeObservationsAreExactProjectionsOfTheMeasuredData) {
  // With every measurement error off, the measured attitude (through the reader's chain
  // C_JI(t) C_IE), GPS position and catalogue give the observation exactly once the
  // true boresight angles and focal length are applied. 1e-6 px is ~5e-12 rad, far
  // above double rounding of 1e7 m coordinates (~1e-9 m over 7e5 m = 1.4e-15 rad).
  for (AttitudeFrame frame : {AttitudeFrame::kInertial, AttitudeFrame::kEarthFixed}) {
    ScenarioOptions o = AllErrorsOff(Table2());
    o.boresight_error = o.focal_error = true;
    o.attitude_frame = frame;
    o.object_grid_n = 4;
    const SimRun r = Simulated(o, 5, 2);
    std::vector<Exposure> exposures;
    std::string error;
    ASSERT_TRUE(ComputeExposures(r.set, &exposures, &error)) << error;
    const Camera& camera = r.set.cameras[0];
    const Eigen::Matrix3d c_ek =
        CorrectedCek(r.report.truth.theta_rad, camera.CekModel());
    ASSERT_EQ(r.set.observations.size(), 12u * 18u);
    for (const Observation& obs : r.set.observations) {
      const Point& point = r.set.points[obs.point];
      const Eigen::Vector3d p =
          point.has_position ? point.EcefM() : r.report.truth.point_position_j[obs.point];
      const Exposure& e = exposures[obs.image];
      Eigen::Vector2d px;
      ASSERT_TRUE(ProjectToPixel(camera, r.report.truth.focal_m,
                                 (e.c_je * c_ek).transpose() * (p - e.position_m), &px));
      EXPECT_NEAR(obs.col_px, px.x(), 1e-6);
      EXPECT_NEAR(obs.row_px, px.y(), 1e-6);
      EXPECT_EQ(obs.sigma_px, 1e-3);  // the floor: no rounding, no centroid noise
    }
  }
}

TEST(SimulatorTest, StarTrackerConventionAndStatistics) {
  // delta recovered from the written set: true C_JE = C_JE* Exp(delta). Over 100 runs of
  // 12 images (n = 1200 per axis) the sample sd of delta has relative sd 1/sqrt(2n) =
  // 2.0 %; we allow 4 of those (8 %), and the mean 4 sd / sqrt(n).
  const ScenarioOptions o = Table2();
  std::vector<double> sum(3, 0.0), sum2(3, 0.0);
  int n = 0;
  for (int run = 0; run < 100; ++run) {
    const SimRun r = Simulated(o, 3, run);
    std::vector<Exposure> exposures;
    std::string error;
    ASSERT_TRUE(ComputeExposures(r.set, &exposures, &error));
    for (size_t k = 0; k < exposures.size(); ++k) {
      const Eigen::Vector3d delta =
          LogRotation(exposures[k].c_je.transpose() * r.report.truth.image_c_je[k]);
      EXPECT_LT((delta - r.report.truth.star_tracker_error_rad[k]).norm(), 1e-12);
      for (int i = 0; i < 3; ++i) {
        sum[i] += delta[i];
        sum2[i] += delta[i] * delta[i];
      }
      ++n;
    }
  }
  for (int i = 0; i < 3; ++i) {
    const double sigma = o.sigma_st_rad[i];
    const double mean = sum[i] / n;
    const double sd = std::sqrt(sum2[i] / n - mean * mean);
    EXPECT_NEAR(mean, 0.0, 4.0 * sigma / std::sqrt(n)) << "axis " << i;
    EXPECT_NEAR(sd / sigma, 1.0, 0.08) << "axis " << i;
  }
}

TEST(SimulatorTest, PitchesAsRequestedAndAimPointAtTheCentre) {
  for (ScenarioOptions o : {Table1(), Table2(), Table3()}) {
    o = AllErrorsOff(o);
    o.pointing_error_m = 0.0;
    const SimRun r = Simulated(o);
    ASSERT_EQ(r.report.pitch_rad.size(), o.pitches_rad.size());
    for (size_t k = 0; k < o.pitches_rad.size(); ++k) {
      EXPECT_NEAR(r.report.pitch_rad[k] * kRadToDeg, o.pitches_rad[k] * kRadToDeg, 1e-6);
      // The microsecond rounding moves the time by at most 0.5 us.
      EXPECT_NEAR(r.report.time_offset_s[k], r.report.pitch_solved_offset_s[k],
                  0.5e-6 + 1e-9);
      const Eigen::Matrix3d c_jk = r.report.truth.image_c_je[k] * r.report.truth.c_ek;
      Eigen::Vector2d px;
      const Camera& cam = r.set.cameras[0];
      ASSERT_TRUE(ProjectToPixel(
          cam, r.report.truth.focal_m,
          c_jk.transpose() * (r.report.aim_point_j - r.report.truth.image_position_j[k]),
          &px));
      EXPECT_NEAR(px.x(), cam.cx_px, 1e-6);
      EXPECT_NEAR(px.y(), cam.cy_px, 1e-6);
    }
  }
  // With the pointing error: within sqrt(2) E of the centre on the ground, which is at
  // most that many nadir pixels.
  const ScenarioOptions o = Table2();
  for (int run = 0; run < 5; ++run) {
    const SimRun r = Simulated(o, 2, run);
    const Camera& cam = r.set.cameras[0];
    for (size_t k = 0; k < r.set.images.size(); ++k) {
      const Eigen::Matrix3d c_jk = r.report.truth.image_c_je[k] * r.report.truth.c_ek;
      Eigen::Vector2d px;
      ASSERT_TRUE(ProjectToPixel(
          cam, r.report.truth.focal_m,
          c_jk.transpose() * (r.report.aim_point_j - r.report.truth.image_position_j[k]),
          &px));
      EXPECT_LE((px - Eigen::Vector2d(cam.cx_px, cam.cy_px)).norm(),
                std::sqrt(2.0) * o.pointing_error_m / o.ground_resolution_m);
    }
  }
}

void ExpectSameSet(const ImageSet& a, const ImageSet& b) {
  ASSERT_EQ(a.cameras.size(), b.cameras.size());
  for (size_t i = 0; i < a.cameras.size(); ++i) {
    EXPECT_EQ(a.cameras[i].focal_m, b.cameras[i].focal_m);
    EXPECT_EQ(a.cameras[i].cols, b.cameras[i].cols);
    EXPECT_EQ(a.cameras[i].rows, b.cameras[i].rows);
    EXPECT_EQ(a.cameras[i].q_ek.coeffs(), b.cameras[i].q_ek.coeffs());
  }
  ASSERT_EQ(a.images.size(), b.images.size());
  for (size_t i = 0; i < a.images.size(); ++i) {
    EXPECT_EQ(a.images[i].t_utc, b.images[i].t_utc);
    EXPECT_EQ(a.images[i].position_m, b.images[i].position_m);
    EXPECT_EQ(a.images[i].q_attitude.coeffs(), b.images[i].q_attitude.coeffs());
    EXPECT_EQ(a.images[i].sigma_st_arcsec, b.images[i].sigma_st_arcsec);
  }
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].lat_deg, b.points[i].lat_deg);
    EXPECT_EQ(a.points[i].lon_deg, b.points[i].lon_deg);
    EXPECT_EQ(a.points[i].h_m, b.points[i].h_m);
  }
  ASSERT_EQ(a.observations.size(), b.observations.size());
  for (size_t i = 0; i < a.observations.size(); ++i) {
    EXPECT_EQ(a.observations[i].col_px, b.observations[i].col_px);
    EXPECT_EQ(a.observations[i].row_px, b.observations[i].row_px);
    EXPECT_EQ(a.observations[i].point_id, b.observations[i].point_id);
  }
  const Truth& ta = *a.truth;
  const Truth& tb = *b.truth;
  EXPECT_EQ(ta.cameras[0].t1_arcsec, tb.cameras[0].t1_arcsec);
  EXPECT_EQ(ta.cameras[0].t2_arcsec, tb.cameras[0].t2_arcsec);
  EXPECT_EQ(ta.cameras[0].t3_arcsec, tb.cameras[0].t3_arcsec);
  EXPECT_EQ(ta.cameras[0].focal_m, tb.cameras[0].focal_m);
  for (size_t i = 0; i < ta.images.size(); ++i) {
    EXPECT_EQ(ta.images[i].position_m, tb.images[i].position_m);
    EXPECT_EQ(ta.images[i].q_je.coeffs(), tb.images[i].q_je.coeffs());
  }
  for (size_t i = 0; i < ta.points.size(); ++i) {
    EXPECT_EQ(ta.points[i].lat_deg, tb.points[i].lat_deg);
    EXPECT_EQ(ta.points[i].h_m, tb.points[i].h_m);
  }
}

TEST(SimulatorTest, DeterministicPerSeedAndRun) {
  ScenarioOptions o = Table3();
  o.centroid_sigma_px = 0.3;
  o.outlier_fraction = 0.1;
  const SimRun a = Simulated(o, 77, 4), b = Simulated(o, 77, 4);
  ExpectSameSet(a.set, b.set);
  EXPECT_EQ(a.report.truth.outlier_observations, b.report.truth.outlier_observations);
  const SimRun c = Simulated(o, 77, 5), d = Simulated(o, 78, 4);
  EXPECT_NE(a.report.truth.theta_rad, c.report.truth.theta_rad);
  EXPECT_NE(a.report.truth.theta_rad, d.report.truth.theta_rad);
  EXPECT_NE(a.set.images[0].position_m, c.set.images[0].position_m);
}

TEST(SimulatorTest, CameraTruthSharedAcrossScenariosOfOneSeedAndRun) {
  // Table 1 (calibration) and Table 3 (geo-referencing) sets of the same run describe
  // the same camera, so a series can calibrate on one and geo-reference the other.
  const SimRun a = Simulated(Table1(), 9, 3), b = Simulated(Table3(), 9, 3);
  EXPECT_EQ(a.report.truth.theta_rad, b.report.truth.theta_rad);
  EXPECT_EQ(a.report.truth.focal_m, b.report.truth.focal_m);
}

TEST(SimulatorTest, AnotherErrorPassKeepsTheCameraAndRedrawsTheErrors) {
  // Calibrating on pass 0 and geo-referencing a Table 1-geometry set of pass 1: same
  // camera, but no image repeats the calibration images' star-tracker or GPS draws
  // (with the same draws the calibration would cancel them).
  ScenarioOptions second = Table1();
  second.error_pass = 1;
  const SimRun a = Simulated(Table1(), 9, 3), b = Simulated(second, 9, 3);
  EXPECT_EQ(a.report.truth.theta_rad, b.report.truth.theta_rad);
  EXPECT_EQ(a.report.truth.focal_m, b.report.truth.focal_m);
  ASSERT_EQ(a.report.truth.star_tracker_error_rad.size(),
            b.report.truth.star_tracker_error_rad.size());
  for (size_t i = 0; i < a.report.truth.star_tracker_error_rad.size(); ++i) {
    EXPECT_NE(a.report.truth.star_tracker_error_rad[i], b.report.truth.star_tracker_error_rad[i]);
    EXPECT_NE(a.report.truth.gps_error_m[i], b.report.truth.gps_error_m[i]);
    EXPECT_NE(a.report.truth.pointing_error_en_m[i], b.report.truth.pointing_error_en_m[i]);
  }
}

TEST(SimulatorTest, SwitchingASourceOffLeavesTheOthersDrawsAlone) {
  ScenarioOptions o = Table1();
  o.gps_error = false;
  const SimRun a = Simulated(Table1(), 4, 1), b = Simulated(o, 4, 1);
  EXPECT_EQ(a.set.images[0].q_attitude.coeffs(), b.set.images[0].q_attitude.coeffs());
  EXPECT_EQ(b.set.images[0].position_m, b.set.truth->images[0].position_m);
  EXPECT_NE(a.set.images[0].position_m, a.set.truth->images[0].position_m);
}

TEST(SimulatorTest, Table1Geometry) {
  const SimRun r = Simulated(Table1());
  ASSERT_EQ(r.set.images.size(), 2u);
  for (const Eigen::Vector3d& s : r.report.truth.image_position_j)
    EXPECT_NEAR(GeodeticFromEcef(s).h_m, 670e3, 1e3);
  ASSERT_EQ(r.set.points.size(), 2u);
  EXPECT_EQ(r.set.points[0].id, "M1");
  EXPECT_EQ(r.set.points[1].id, "M2");
  const Eigen::Vector3d d =
      r.report.truth.point_position_j[1] - r.report.truth.point_position_j[0];
  EXPECT_NEAR(d.norm(), 2800.0, 0.5);
  EXPECT_GT(d.normalized().dot(r.report.track.along_j), std::cos(1e-6));
  EXPECT_EQ(r.set.observations.size(), 4u);  // both markers in both images
  EXPECT_EQ(r.report.n_observed, 4);
  EXPECT_EQ(r.report.n_off_sensor + r.report.n_behind, 0);
  // Forward look first: the +2.5 deg image comes before the -2.5 deg one, ~ 2 x 30 km
  // of ground track apart at ~7 km/s.
  EXPECT_LT(r.report.time_offset_s[0], 0.0);
  EXPECT_GT(r.report.time_offset_s[1], 0.0);
  EXPECT_NEAR(r.report.time_offset_s[1] - r.report.time_offset_s[0], 8.0, 2.0);
  // The catalogue differs from the truth by the 1 m marker error.
  for (size_t j = 0; j < 2; ++j) {
    const double e =
        (r.set.points[j].EcefM() - r.report.truth.point_position_j[j]).norm();
    EXPECT_GT(e, 0.0);
    EXPECT_LT(e, 6.0);
    EXPECT_EQ(*r.set.points[j].sigma_e_m, 1.0);
  }
  EXPECT_NEAR(r.set.cameras[0].focal_m, 7e-6 * 670e3 / 3.0, 1e-15);
  EXPECT_EQ(r.set.cameras[0].sigma_focal_rel, 0.0025);
  EXPECT_EQ(r.set.images[0].sigma_st_arcsec, Eigen::Vector3d(0.4, 0.4, 4.0));
}

TEST(SimulatorTest, GridNumberingIsColumnByColumn) {
  const SimRun r = Simulated(Table3());
  ASSERT_EQ(r.set.points.size(), 16u);
  const TrackFrame& f = r.report.track;
  const double step = 2000.0 / 3.0;
  for (int c = 0; c < 4; ++c) {
    for (int row = 0; row < 4; ++row) {
      const int index = c * 4 + row;  // O(index + 1)
      // (snprintf, not "O" + to_string: GCC 12 gives a false -Wrestrict on the latter)
      char id[8];
      std::snprintf(id, sizeof(id), "O%d", index + 1);
      EXPECT_EQ(r.set.points[index].id, id);
      EXPECT_EQ(r.set.points[index].role, PointRole::kObject);
      EXPECT_FALSE(r.set.points[index].has_position);
      const Eigen::Vector3d d = r.report.truth.point_position_j[index] - f.origin_j;
      EXPECT_NEAR(d.dot(f.along_j), -1000.0 + c * step, 0.5);
      EXPECT_NEAR(d.dot(f.cross_j), -1000.0 + row * step, 0.5);
    }
  }
  // Object 7 is column 2, row 3, and it is the aim point.
  const Eigen::Vector3d o7 = r.report.truth.point_position_j[6] - f.origin_j;
  EXPECT_NEAR(o7.dot(f.along_j), -1000.0 + step, 0.5);
  EXPECT_NEAR(o7.dot(f.cross_j), -1000.0 + 2 * step, 0.5);
  EXPECT_EQ(r.report.aim_point_j, r.report.truth.point_position_j[6]);
}

TEST(SimulatorTest, ObjectsAtAHeight) {
  ScenarioOptions o = Table3();
  o.object_h_m = 40.0;
  o.object_sigma_u_m = 5.0;
  const SimRun r = Simulated(o);
  for (size_t j = 0; j < r.set.points.size(); ++j) {
    EXPECT_NEAR(r.set.truth->points[j].h_m, 40.0, 1e-6);
    EXPECT_EQ(*r.set.points[j].sigma_u_m, 5.0);
  }
}

TEST(SimulatorTest, SensorHoldsEveryPointAtEveryPitch) {
  ScenarioOptions with_grid = Table2();
  with_grid.object_grid_n = 4;
  ScenarioOptions outliers = Table1();
  outliers.outlier_fraction = 0.5;
  outliers.outlier_px = 5.0;
  for (const ScenarioOptions& o : {Table1(), Table2(), with_grid, Table3()}) {
    for (int run = 0; run < 10; ++run) {
      const SimRun r = Simulated(o, 21, run);
      EXPECT_EQ(r.report.n_off_sensor, 0);
      EXPECT_EQ(r.report.n_behind, 0);
      EXPECT_EQ(r.report.n_observed, r.report.n_pairs);
      EXPECT_TRUE(r.report.sensor_auto);
    }
  }
  const SimRun r = Simulated(Table2());
  // The along-track extent dominates: columns (k1 along track) exceed rows.
  EXPECT_GT(r.set.cameras[0].cols, r.set.cameras[0].rows);
  EXPECT_EQ(r.set.cameras[0].cx_px, 0.5 * (r.set.cameras[0].cols - 1));
}

TEST(SimulatorTest, TinySensorCountsPointsOffSensor) {
  ScenarioOptions o = Table1();
  o.sensor_cols = o.sensor_rows = 101;
  o.pointing_error_m = 0.0;
  const SimRun r = Simulated(o);
  EXPECT_EQ(r.report.n_off_sensor, 4);
  EXPECT_TRUE(r.set.observations.empty());
}

TEST(SimulatorTest, FixedSpacing) {
  ScenarioOptions o = Table2();
  o.spacing_s = 7.0;
  const SimRun r = Simulated(o);
  for (size_t k = 1; k < r.set.images.size(); ++k)
    EXPECT_NEAR(r.report.time_offset_s[k] - r.report.time_offset_s[k - 1], 7.0, 1.1e-6);
  // 77 s of flight: the end pitches are then what the spacing gives, near +-25 deg.
  EXPECT_GT(r.report.pitch_rad.front(), r.report.pitch_rad.back());
  EXPECT_NEAR(r.report.pitch_rad.front() * kRadToDeg, 25.0, 6.0);
}

TEST(SimulatorTest, OutliersAreCountedAndMarked) {
  ScenarioOptions o = Table2();
  o.object_grid_n = 4;
  o.outlier_fraction = 0.2;
  const SimRun r = Simulated(o);
  EXPECT_GT(r.report.n_outliers, 0);
  EXPECT_EQ(r.report.truth.outlier_observations.size(),
            static_cast<size_t>(r.report.n_outliers));
  for (int i : r.report.truth.outlier_observations) {
    const Observation& obs = r.set.observations[i];
    Eigen::Vector2d px;
    ASSERT_TRUE(ProjectFromWrittenTruth(r.set, obs.image, obs.point, &px));
    EXPECT_GT((Eigen::Vector2d(obs.col_px, obs.row_px) - px).norm(), 20.0 - 1.0);
  }
}

TEST(SimulatorTest, InvalidOptionsRejectedWithTheField) {
  std::string why;
  ImageSet set;
  ScenarioOptions o;
  o.pitches_rad = {70.0 * kDegToRad};
  EXPECT_FALSE(Simulate(o, 1, 0, &set, &why));
  EXPECT_NE(why.find("pitches_deg"), std::string::npos) << why;
  o = ScenarioOptions{};
  o.aim = AimMode::kObject;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("aim"), std::string::npos) << why;
  o = ScenarioOptions{};
  o.epoch_utc = "yesterday";
  EXPECT_FALSE(o.IsValid(&why));
  o = ScenarioOptions{};
  o.sigma_gps_m = 0.0;
  EXPECT_FALSE(o.IsValid(&why));
  o = ScenarioOptions{};
  o.sensor_cols = 100;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_TRUE(ScenarioOptions{}.IsValid(&why));
  Eigen::Vector3d sigma;
  EXPECT_TRUE(StarTrackerPreset("bokz", &sigma));
  EXPECT_NEAR(sigma.z() * kRadToArcsec, 30.0, 1e-12);
  EXPECT_FALSE(StarTrackerPreset("cheap", &sigma));
}

TEST(SimulatorTest, EopTableUsedAndCopied) {
  ScenarioOptions o = AllErrorsOff(Table1());
  o.eop = EopTable(
      {{61211.0, "2026-06-20", 0.05, 0.1, 0.3}, {61213.0, "2026-06-22", 0.05, 0.1, 0.3}});
  const SimRun r = Simulated(o);
  EXPECT_FALSE(r.set.eop.empty());
  std::vector<Exposure> exposures;
  std::string error;
  ASSERT_TRUE(ComputeExposures(r.set, &exposures, &error)) << error;
  for (size_t k = 0; k < exposures.size(); ++k)
    EXPECT_LT(RotationDistance(exposures[k].c_je, r.report.truth.image_c_je[k]), 1e-14);
  o.eop = EopTable(
      {{61000.0, "2025-11-21", 0.0, 0.0, 0.0}, {61001.0, "2025-11-22", 0.0, 0.0, 0.0}});
  ImageSet set;
  EXPECT_FALSE(Simulate(o, 1, 0, &set, &error));
  EXPECT_NE(error.find("eop"), std::string::npos) << error;
}

}  // namespace
}  // namespace boresight
