// theta_model.csv and theta_model_covariance.csv as georef reads them back
// (io/theta_model_read.h): what calibrate writes (io/theta_model_io.h) reads back to
// the same model, terms, t0 and covariance; each kind of bad file is refused with
// "path:line: expected ..., found ..."; a missing covariance file is a warning.
#include "io/theta_model_read.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "ba/calib/camera_record.h"
#include "ba/geometry/utc_time.h"
#include "ba/model/units.h"
#include "io/theta_model_io.h"
#include "tests/io/test_dirs.h"

namespace boresight::io::testing {
namespace {

ImageSet OneCamera() {
  ImageSet set;
  Camera c;
  c.id = "CAM1";
  set.cameras.push_back(c);
  return set;
}

// A drift+orbital:1 calibration of CAM1 and the exposures it came from (a 9-day span).
struct Written {
  ImageSet set = OneCamera();
  CalibrationResult result;
  ThetaModel model;
  std::vector<Exposure> exposures;
  std::vector<OrbitPhase> phases;
};

Written MakeWritten() {
  Written w;
  w.model.drift = true;
  w.model.harmonics = 1;
  CameraCalibration cal;
  cal.camera = 0;
  cal.theta_rad = Eigen::Vector3d(-120.25, 300.5, 12.0) * kArcsecToRad;
  cal.theta_terms_rad = {Eigen::Vector3d(0.02, -0.01, 0.05) * kArcsecToRad,
                         Eigen::Vector3d(1.0, -0.8, 2.0) * kArcsecToRad,
                         Eigen::Vector3d(-0.5, 0.6, -1.5) * kArcsecToRad};
  Eigen::MatrixXd a(12, 12);
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) a(i, j) = std::cos(0.7 * i + 1.3 * j + 0.1 * i * j);
  cal.theta_model_covariance_rad2 =
      Eigen::MatrixXd((a * a.transpose() + Eigen::MatrixXd::Identity(12, 12)) *
                      kArcsecToRad * kArcsecToRad);
  w.result.cameras.push_back(cal);
  UtcTime t0;
  std::string error;
  EXPECT_TRUE(ParseIsoUtc("2026-06-21T09:59:24.25Z", &t0, &error)) << error;
  for (double days : {0.0, 4.5, 9.0}) {
    Exposure e;
    e.epoch = AddSeconds(t0, days * kSecondsPerDay);
    w.exposures.push_back(e);
    OrbitPhase p;
    p.days = days;
    p.has_u = true;
    p.u_rad = 0.3 * days;
    w.phases.push_back(p);
  }
  RecordThetaModel(w.model, w.exposures,
                   &w.result);  // its t0 and span, as the solvers do
  for (int i = 0; i < 3; ++i) {
    Image im;
    im.id = "I" + std::to_string(i);
    im.camera = 0;
    w.set.images.push_back(im);
  }
  return w;
}

std::vector<CameraCalibrationInput> Inputs(const Written& w) {
  std::vector<CameraCalibrationInput> in(1);
  in[0].theta_rad = w.result.cameras[0].theta_rad;
  in[0].focal_m = 1.0;
  return in;
}

TEST(ThetaModelReadTest, WhatCalibrateWritesReadsBack) {
  const ScratchDir dir("theta_read");
  const Written w = MakeWritten();
  std::string error;
  ASSERT_TRUE(WriteThetaModelFiles(w.set, w.phases, w.result, dir.path(), &error))
      << error;
  std::vector<CameraCalibrationInput> in = Inputs(w);
  std::vector<std::string> warnings;
  ASSERT_TRUE(ReadThetaModelInputs(dir.path() + "/theta_model.csv", w.set, &in, &warnings,
                                   &error))
      << error;
  EXPECT_TRUE(warnings.empty());
  ASSERT_TRUE(in[0].theta_model.has_value());
  const ThetaModelInput& m = *in[0].theta_model;
  EXPECT_EQ(ThetaModelName(m.model), "drift+orbital:1");
  ASSERT_EQ(m.terms_rad.size(), 3u);
  // The writer prints the shortest round-trip decimal of arcsec: the value within an ulp
  // of the conversion.
  for (size_t j = 0; j < 3; ++j)
    EXPECT_LT((m.terms_rad[j] - w.result.cameras[0].theta_terms_rad[j]).norm(),
              1e-15 * kArcsecToRad)
        << j;
  EXPECT_NEAR(SecondsBetween(w.exposures[0].epoch, m.t0), 0.0, 1e-6);
  EXPECT_NEAR(m.span_days, 9.0, 1e-9);
  ASSERT_TRUE(m.covariance_rad2.has_value());
  const Eigen::MatrixXd& expected = *w.result.cameras[0].theta_model_covariance_rad2;
  EXPECT_LT((*m.covariance_rad2 - expected).norm(), 1e-14 * expected.norm());
}

// Writes the files, then replaces `file` by `content`; returns the read's error.
std::string ReadWith(const std::string& file, const std::string& content,
                     std::vector<std::string>* warnings = nullptr) {
  const ScratchDir dir("theta_read_bad");
  const Written w = MakeWritten();
  std::string error;
  EXPECT_TRUE(WriteThetaModelFiles(w.set, w.phases, w.result, dir.path(), &error))
      << error;
  if (!file.empty()) WriteWholeFile(dir.path() + "/" + file, content);
  std::vector<CameraCalibrationInput> in = Inputs(w);
  std::vector<std::string> local;
  if (ReadThetaModelInputs(dir.path() + "/theta_model.csv", w.set, &in,
                           warnings != nullptr ? warnings : &local, &error))
    return "";
  return error.substr(error.find("theta_model"));  // without the scratch path
}

const char kHeader[] =
    "camera_id,term,t1_arcsec,t2_arcsec,t3_arcsec,extra_t0_utc,extra_t_last_utc\n";
const char kEpochs[] = ",2026-06-21T09:59:24.25Z,2026-06-30T09:59:24.25Z\n";

TEST(ThetaModelReadTest, ATheta0OfAnotherCalibrationIsRefused) {
  const std::string csv = std::string(kHeader) + "CAM1,theta0,-120.25,300.5,13" +
                          kEpochs + "CAM1,rate_per_day,0,0,0" + kEpochs;
  EXPECT_EQ(
      ReadWith("theta_model.csv", csv),
      "theta_model.csv:2: expected theta0 of camera 'CAM1' equal to calibration.csv's "
      "theta (-120.25, 300.5, 12 arcsec), found -120.25, 300.5, 13 (files of two "
      "calibrations?)");
}

TEST(ThetaModelReadTest, TermsOutOfOrderAreRefused) {
  const std::string csv = std::string(kHeader) + "CAM1,theta0,-120.25,300.5,12" +
                          kEpochs + "CAM1,sin1,0,0,0" + kEpochs + "CAM1,cos1,0,0,0" +
                          kEpochs;
  EXPECT_EQ(
      ReadWith("theta_model.csv", csv),
      "theta_model.csv:2: expected the terms of a theta model in order (theta0, then "
      "rate_per_day and/or cos1, sin1, ... up to cos4, sin4), found theta0, sin1, "
      "cos1 for camera 'CAM1'");
}

TEST(ThetaModelReadTest, AFileWithoutTheEpochsIsRefused) {
  const std::string csv =
      "camera_id,term,t1_arcsec,t2_arcsec,t3_arcsec\nCAM1,theta0,-120.25,300.5,12\n";
  const std::string error = ReadWith("theta_model.csv", csv);
  EXPECT_NE(error.find("theta_model.csv:1: expected"), std::string::npos) << error;
  EXPECT_NE(error.find("extra_t0_utc"), std::string::npos) << error;
}

TEST(ThetaModelReadTest, ACameraWithoutRowsIsRefused) {
  const std::string csv = std::string(kHeader) + "CAM2,theta0,1,2,3" + kEpochs +
                          "CAM2,rate_per_day,0,0,0" + kEpochs;
  EXPECT_EQ(ReadWith("theta_model.csv", csv),
            "theta_model.csv: expected the terms of camera 'CAM1', found no row for it");
}

TEST(ThetaModelReadTest, AnIncompleteCovarianceIsRefused) {
  const std::string csv =
      "camera_id,term_a,axis_a,term_b,axis_b,covariance\nCAM1,theta0,t1,theta0,t1,1\n";
  EXPECT_EQ(
      ReadWith("theta_model_covariance.csv", csv),
      "theta_model_covariance.csv: expected the 144 entries of camera 'CAM1', found 1");
  const std::string bad_axis =
      "camera_id,term_a,axis_a,term_b,axis_b,covariance\nCAM1,theta0,t4,theta0,t1,1\n";
  EXPECT_EQ(
      ReadWith("theta_model_covariance.csv", bad_axis),
      "theta_model_covariance.csv:2: column axis_a: expected t1, t2 or t3, found 't4'");
}

TEST(ThetaModelReadTest, WithoutTheCovarianceTheModelIsAppliedAndSaid) {
  const ScratchDir dir("theta_read_nocov");
  const Written w = MakeWritten();
  std::string error;
  ASSERT_TRUE(WriteThetaModelFiles(w.set, w.phases, w.result, dir.path(), &error))
      << error;
  std::filesystem::remove(dir.path() + "/theta_model_covariance.csv");
  std::vector<CameraCalibrationInput> in = Inputs(w);
  std::vector<std::string> warnings;
  ASSERT_TRUE(ReadThetaModelInputs(dir.path() + "/theta_model.csv", w.set, &in, &warnings,
                                   &error))
      << error;
  ASSERT_TRUE(in[0].theta_model.has_value());
  EXPECT_FALSE(in[0].theta_model->covariance_rad2.has_value());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("applied without its uncertainty"), std::string::npos)
      << warnings[0];
}

}  // namespace
}  // namespace boresight::io::testing
