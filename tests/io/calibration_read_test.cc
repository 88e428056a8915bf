// calibration.csv as georef reads it (issue 12 class 4): every row in docs/format.md's
// ranges, one row per camera and solver, and a record checked against the set's camera
// (refused when it cannot be this camera's, warned when it is doubtful).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/calibration_io.h"
#include "io/georef_io.h"
#include "io/image_set_io.h"
#include "tests/io/test_dirs.h"

namespace boresight::io {
namespace {
using testing::ScratchDir;

const char kHeader[] =
    "camera_id,solver,t1_arcsec,t2_arcsec,t3_arcsec,sd1_arcsec,sd2_arcsec,sd3_arcsec,"
    "corr12,corr13,corr23,focal_m,sd_focal_m,converged\n";

// Reads `rows` (after kHeader) as calibration.csv; the error, or "" when read.
std::string ReadRows(const std::string& rows,
                     std::vector<CameraCalibrationRecord>* records = nullptr) {
  ScratchDir scratch("calibration_read");
  const std::string path = scratch.path() + "/calibration.csv";
  testing::WriteWholeFile(path, kHeader + rows);
  std::vector<CameraCalibrationRecord> local;
  std::string error;
  if (!ReadCalibrationCsv(path, records ? records : &local, &error))
    return error.substr(error.find("calibration.csv:"));
  return "";
}

TEST(CalibrationReadTest, AcceptsWhatCalibrateWrites) {
  std::vector<CameraCalibrationRecord> records;
  EXPECT_EQ(ReadRows("CAM1,ceres,1.5,2,3,0.5,0.5,100,0.3,-0.2,0.1,1.5,0.001,1\n"
                     "CAM1,linear,1.4,2,3,,,,,,,1.5,,1\n"
                     "CAM2,ceres,1,,-3600,0.5,,3600,,,,0.75,,0\n",
                     &records),
            "");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].line, 2);
  EXPECT_EQ(records[0].other_solvers, std::vector<std::string>{"linear"});
  EXPECT_EQ(records[1].line, 4);
  EXPECT_EQ(records[1].converged, false);
  ASSERT_TRUE(records[0].covariance_rad2.has_value());
  EXPECT_GT(records[0].covariance_rad2->determinant(), 0.0);
}

TEST(CalibrationReadTest, RefusesValuesOutsideTheirRanges) {
  EXPECT_EQ(
      ReadRows("CAM1,ceres,3600.5,2,3,0.5,0.5,100,0,0,0,1.5,,1\n"),
      "calibration.csv:2: column t1_arcsec: expected a boresight angle within +-3600 "
      "arcsec (1 deg: the model's small angles; a larger one is a q_ek mistake in "
      "camera.csv), found '3600.5'");
  EXPECT_EQ(
      ReadRows("CAM1,ceres,1,2,3,0.5,1e300,100,0,0,0,1.5,,1\n"),
      "calibration.csv:2: column sd2_arcsec: expected an sd of at most 3600 arcsec "
      "(1 deg: beyond it the angle is not determined and the small-angle model does "
      "not hold), found '1e300'");
  EXPECT_EQ(ReadRows("CAM1,ceres,1,2,3,0.5,0.5,100,0,0,0,1.5,0.2,1\n"),
            "calibration.csv:2: column sd_focal_m: expected an sd of at most 10 % of "
            "focal_m 1.5 (a focal length known worse is no calibration), found '0.2'");
  EXPECT_EQ(ReadRows("CAM1,ceres,1,2,3,0.5,0.5,100,0,0,0,1.5,,2\n"),
            "calibration.csv:2: column converged: expected 0 or 1, found '2'");
}

TEST(CalibrationReadTest, RefusesCorrelationsOfNoCovariance) {
  // Each correlation is in [-1, 1], the three together are not: eigenvalue 1 - 1.8.
  EXPECT_EQ(
      ReadRows("CAM1,ceres,1,2,3,0.5,0.5,100,0.9,0.9,-0.9,1.5,,1\n"),
      "calibration.csv:2: expected corr12, corr13, corr23 of a covariance (a positive "
      "semi-definite correlation matrix), found a correlation matrix with smallest "
      "eigenvalue -0.8");
  // A held angle's correlations do not count: the estimated pair decides.
  EXPECT_EQ(ReadRows("CAM1,ceres,1,2,,0.5,0.5,,1,0.9,-0.9,1.5,,1\n"), "");
}

TEST(CalibrationReadTest, RefusesASecondRowOfOneCameraAndSolver) {
  EXPECT_EQ(
      ReadRows("CAM1,ceres,1,2,3,0.5,0.5,100,0,0,0,1.5,,1\n"
               "CAM1,linear,1,2,3,,,,,,,1.5,,1\n"
               "CAM1,ceres,9,9,9,0.5,0.5,100,0,0,0,1.5,,1\n"),
      "calibration.csv:4: expected one row per camera and solver, found camera 'CAM1' "
      "solver 'ceres' again (first at line 2)");
}

// The good set: CAM1 (focal 1.5 m, sigma_focal_rel 0.0025, 4096 x 3072 px) and CAM2
// (0.75 m, focal known exactly).
struct Checked {
  bool ok = false;
  std::string error;
  std::vector<std::string> warnings;
};

Checked CheckAgainstGoodSet(const std::string& rows) {
  ImageSet set;
  std::string error;
  EXPECT_TRUE(ReadImageSet(testing::DataDir() + "/good", &set, &error)) << error;
  ScratchDir scratch("calibration_inputs");
  const std::string path = scratch.path() + "/calibration.csv";
  testing::WriteWholeFile(path, kHeader + rows);
  std::vector<CameraCalibrationRecord> records;
  EXPECT_TRUE(ReadCalibrationCsv(path, &records, &error)) << error;
  Checked c;
  std::vector<CameraCalibrationInput> inputs;
  c.ok = CalibrationInputsFromRecords(set, records, "cal.csv", &inputs, &c.warnings,
                                      &c.error);
  return c;
}

TEST(CalibrationInputsTest, RefusesAnotherCamerasFocalLength) {
  const Checked c = CheckAgainstGoodSet(
      "CAM1,ceres,1,2,3,,,,,,,150,,1\n"
      "CAM2,ceres,1,2,3,,,,,,,0.75,,1\n");
  EXPECT_FALSE(c.ok);
  EXPECT_EQ(
      c.error,
      "cal.csv:2: column focal_m: expected a focal length within 10 % of camera.csv's "
      "1.5 m of camera 'CAM1' (another camera's calibration?), found 150");
}

TEST(CalibrationInputsTest, WarnsOfDoubtfulRows) {
  const Checked c = CheckAgainstGoodSet(
      "CAM1,linear,1,2,3,,,,,,,1.53,,0\n"
      "CAM1,ceres,1,2,3,,,,,,,1.5,,1\n"
      "CAM2,ceres,1,2,3,,,,,,,0.75,,1\n"
      "CAM9,ceres,1,2,3,,,,,,,0.75,,1\n");
  ASSERT_TRUE(c.ok) << c.error;
  EXPECT_EQ(
      c.warnings,
      (std::vector<std::string>{
          "cal.csv:5: camera 'CAM9' is not in the dataset's camera.csv: its row is not "
          "used",
          "cal.csv:2: camera 'CAM1': focal_m 1.53 is 2 % off camera.csv's 1.5 m, beyond "
          "5 sigma of its prior (sigma_focal_rel 0.0025): is it this camera's "
          "calibration?",
          "cal.csv:2: camera 'CAM1': solver 'linear' did not converge (converged 0): its "
          "calibration is used as it stands",
          "cal.csv:2: camera 'CAM1': using the first of its rows, solver 'linear', not "
          "the later 'ceres'"}));
}

TEST(CalibrationInputsTest, CalibrateOwnRowsGiveNoWarning) {
  const Checked c = CheckAgainstGoodSet(
      "CAM1,ceres,1,2,3,,,,,,,1.5001,,1\n"
      "CAM1,linear,1,2,3,,,,,,,1.5,,1\n"
      "CAM2,ceres,1,2,3,,,,,,,0.75,,1\n");
  ASSERT_TRUE(c.ok) << c.error;
  EXPECT_TRUE(c.warnings.empty()) << c.warnings.front();
}

}  // namespace
}  // namespace boresight::io
