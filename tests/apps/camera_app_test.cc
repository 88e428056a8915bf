// `boresight camera` through the real executable: every command of
// docs/camera-import.md, run in order as the page shows them; an OpenCV file through
// camera.csv and back is boresight's byte-checked output (tests/data/opencv/README.md);
// a calibration's interior orientation is what gets exported. Refusals:
// tests/data/bad_cli/camera_*.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app_test_util.h"
#include "io/opencv_camera.h"

namespace boresight::testing {
namespace {

namespace fs = std::filesystem;
const std::string kSource = BORESIGHT_SOURCE_DIR;
const std::string kOpenCv = kSource + "/tests/data/opencv";

class CameraAppTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = MakeTempDir("camera");
    ASSERT_FALSE(dir_.empty());
  }
  void TearDown() override { fs::remove_all(dir_); }

  io::OpenCvCamera Parse(const std::string& path) {
    io::OpenCvCamera camera;
    std::string error;
    EXPECT_TRUE(io::ReadOpenCvCamera(path, &camera, &error)) << error;
    return camera;
  }

  std::string dir_;
};

// The lines of the page's ```sh blocks, in order.
std::vector<std::string> DocCommands(const std::string& page) {
  std::vector<std::string> lines;
  std::istringstream in(ReadFile(page));
  bool in_block = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("```", 0) == 0) {
      in_block = !in_block && line == "```sh";
      continue;
    }
    if (in_block && !line.empty()) lines.push_back(line);
  }
  return lines;
}

TEST_F(CameraAppTest, CommandsOfTheDocsRun) {
  const std::vector<std::string> commands =
      DocCommands(kSource + "/docs/camera-import.md");
  ASSERT_GE(commands.size(), 6u);
  // Run from a scratch "top of the tree": data/ and tests/ are the source's, the outputs
  // land here.
  fs::create_directory_symlink(kSource + "/data", dir_ + "/data");
  fs::create_directory_symlink(kSource + "/tests", dir_ + "/tests");
  std::string script = "set -e\ncd '" + dir_ + "'\n";
  int boresight_lines = 0;
  for (std::string line : commands) {
    const std::string prefix = "build/boresight ";
    if (line.rfind(prefix, 0) == 0) {
      line = std::string(BORESIGHT_BINARY) + " " + line.substr(prefix.size());
      ++boresight_lines;
    }
    script += line + "\n";
  }
  EXPECT_GE(boresight_lines, 5);
  std::ofstream(dir_ + "/docs.sh") << script;
  const std::string run =
      "sh '" + dir_ + "/docs.sh' >'" + dir_ + "/out' 2>'" + dir_ + "/err'";
  ASSERT_EQ(std::system(run.c_str()), 0) << script << ReadFile(dir_ + "/err");
  EXPECT_EQ(ReadFile(dir_ + "/err"), "");

  // The imported camera exported again is the file cv2 was checked to read.
  EXPECT_EQ(ReadFile(dir_ + "/imported.yaml"),
            ReadFile(kOpenCv + "/written_by_boresight.yaml"));
  const std::string nav = ReadFile(dir_ + "/nav-camera.csv");
  EXPECT_NE(nav.find("\nNAV,"), std::string::npos) << nav;
  EXPECT_NE(nav.find(",1e-04,"), std::string::npos) << nav;  // sigma_focal_rel
  // The calibrated export: fx from calibration.csv's focal_m and the set's pitch.
  const io::OpenCvCamera calibrated = Parse(dir_ + "/campaign-calibrated.json");
  const std::string cal = ReadFile(dir_ + "/cal/calibration.csv");
  const size_t row = cal.find("\nCAM1,ceres,");
  ASSERT_NE(row, std::string::npos) << cal;
  std::vector<std::string> fields;
  std::istringstream line(cal.substr(row + 1, cal.find('\n', row + 1) - row - 1));
  for (std::string f; std::getline(line, f, ',');) fields.push_back(f);
  ASSERT_GT(fields.size(), 11u);
  // focal_m, to the ulp or so: a focal length not made as fx * pixel_m may have no fx
  // that gives it back exactly (docs/camera-import.md, "Round trips").
  EXPECT_DOUBLE_EQ(calibrated.f_px * 7e-06, std::stod(fields[11])) << fields[11];
  EXPECT_EQ(calibrated.image_width, 2109);
  EXPECT_EQ(calibrated.cx_px, 1054.0);
}

TEST_F(CameraAppTest, JsonThroughCameraCsvAndBackWithTheDashedSpelling) {
  fs::create_directory(dir_ + "/set");
  const CommandResult from = RunBoresight(
      "camera --from-opencv=" + kOpenCv +
      "/calibration.json --pixel_m=3.45e-6 --out=" + dir_ + "/set/camera.csv");
  ASSERT_EQ(from.exit_code, 0) << from.err;
  EXPECT_EQ(from.err, "");
  EXPECT_NE(from.out.find("camera CAM1"), std::string::npos) << from.out;
  const CommandResult to = RunBoresight("camera --to-opencv=" + dir_ +
                                        "/back.json --dataset=" + dir_ + "/set");
  ASSERT_EQ(to.exit_code, 0) << to.err;
  EXPECT_EQ(ReadFile(dir_ + "/back.json"),
            ReadFile(kOpenCv + "/written_by_boresight.json"));
}

TEST_F(CameraAppTest, ExportsTheCalibratedInteriorOrientation) {
  fs::create_directory(dir_ + "/set");
  ASSERT_EQ(
      RunBoresight("camera --from_opencv=" + kOpenCv +
                   "/calibration.yaml --pixel_m=3.45e-6 --sigma_cx_px=2 --sigma_k1=0.01 "
                   "--out=" +
                   dir_ + "/set/camera.csv")
          .exit_code,
      0);
  // calibration.csv as calibrate writes it for a set with interior orientation (the
  // columns ReadCalibrationCsv needs, and cx_px .. p2 with their sds).
  std::ofstream(dir_ + "/calibration.csv")
      << "camera_id,solver,t1_arcsec,t2_arcsec,t3_arcsec,focal_m,sd_focal_m,cx_px,cy_px,"
         "k1,"
         "k2,k3,p1,p2,sd_cx_px,sd_cy_px,sd_k1,sd_k2,sd_k3,sd_p1,sd_p2\n"
         "CAM1,ceres,1.5,-2.5,30,0.0084761,1e-06,1024.125,767.5,-0.0805,0.0157,-0.00123,"
         "0.000234,-0.000123,0.3,,0.001,,,,\n";
  const CommandResult r =
      RunBoresight("camera --to_opencv=" + dir_ + "/cal.yaml --dataset=" + dir_ +
                   "/set --calibration=" + dir_ + "/calibration.csv --camera_id=CAM1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::OpenCvCamera c = Parse(dir_ + "/cal.yaml");
  EXPECT_DOUBLE_EQ(c.f_px * 3.45e-6, 0.0084761);  // the calibration's focal_m
  EXPECT_EQ(c.cx_px, 1024.125);
  EXPECT_EQ(c.cy_px, 767.5);
  EXPECT_EQ(c.distortion.k1, -0.0805);
  EXPECT_EQ(c.distortion.k2, 0.0157);
  EXPECT_EQ(c.distortion.k3, -0.00123);
  EXPECT_EQ(c.distortion.p1, 0.000234);
  EXPECT_EQ(c.distortion.p2, -0.000123);
  EXPECT_EQ(c.image_width, 2048);
  EXPECT_EQ(c.image_height, 1536);
  EXPECT_NE(r.out.find("calibrated"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace boresight::testing
